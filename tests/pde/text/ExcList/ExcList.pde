// get() past the end of an ArrayList: IndexOutOfBoundsException.
ArrayList<String> items = new ArrayList<String>();

void setup() {
  items.add("a");
  items.add("b");
  println(items.get(1));
  println(items.get(items.size()));
}
