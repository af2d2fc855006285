// try/catch.
void setup() {
  try {  // ERROR: try/catch
    int n = Integer.parseInt("x");
  } catch (Exception e) {
    println("bad");
  }
}
