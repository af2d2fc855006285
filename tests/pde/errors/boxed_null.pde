// A map of numbers and null.
HashMap<String, Integer> counts = new HashMap<String, Integer>();
void setup() {
  if (counts.get("cat") == null) {  // ERROR: test map.containsKey(key) first
    println("none");
  }
}
