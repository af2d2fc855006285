// A character past the end of a String: StringIndexOutOfBoundsException.
String word = "cat";

void setup() {
  for (int i = 0; i < 5; i++) {
    println(word.charAt(i));
  }
}
