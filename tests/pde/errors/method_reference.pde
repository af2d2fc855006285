// A method reference.
ArrayList<String> names = new ArrayList<String>();
void setup() {
  names.forEach(System.out::println);  // ERROR: a method reference
}
