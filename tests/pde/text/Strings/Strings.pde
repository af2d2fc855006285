/**
 * Strings.
 *
 * Text as Java makes it: + joins text with numbers, chars and booleans,
 * String's methods, and Processing's str(), int(), float(), join(),
 * split() and splitTokens().
 */

void setup() {
  String name = "Processing";
  int count = 3;
  float ratio = 0.75;
  println("count = " + count);
  println("ratio = " + ratio + ", half = " + ratio / 2);
  println(count + count + " apples");
  println("apples: " + count + count);
  println('a' + 'b');
  println("" + 'a' + 'b');
  println('a' + "b" + 1 + 2);
  println(name + true + null);
  String nothing = null;
  println("nothing: " + nothing);
  println(name.length() + " " + name.charAt(0) + " " + name.substring(3) + " " + name.substring(0, 3));
  println(name.indexOf("ss") + " " + name.indexOf('z') + " " + name.lastIndexOf("s"));
  println(name.toUpperCase() + " " + name.toLowerCase());
  println(name.equals("Processing") + " " + name.equals("processing") + " " + name.equalsIgnoreCase("PROCESSING"));
  println("apple".compareTo("banana") + " " + "b".compareTo("a") + " " + "abc".compareTo("ab"));
  println("  spaced out  ".trim() + "|");
  println("a,b,,c".replace(',', ';') + " " + "one two".replace("two", "three"));
  println(name.contains("cess") + " " + name.startsWith("Pro") + " " + name.endsWith("ing"));
  println(str(42) + str(1.5) + str(true) + str('x'));
  println(int("42") + int("-17") + int("3.9"));
  println(int("abc") + " " + float("2.5") + " " + float("zz"));
  String[] words = split("the quick brown fox", ' ');
  println(words.length + " " + words[2]);
  String[] parts = splitTokens("a, b;c", ", ;");
  println(join(parts, "-"));
  String[] csv = "x,y,,z".split(",");
  println(csv.length + " " + join(csv, "|"));
  char[] letters = name.toCharArray();
  println(letters.length + " " + letters[1]);
  String built = "";
  for (int i = 0; i < 5; i++) {
    built += i;
    built += ',';
  }
  println(built);
  String jp = "こんにちは";
  println(jp.length() + " " + jp.charAt(1) + " " + jp.substring(2, 4));
  println(hex(255) + " " + hex(255, 2) + " " + binary(10) + " " + unhex("FF"));
  println("tab\there" + " quote\" backslash\\");
  println(String.valueOf(3.5) + Integer.parseInt("12") + Float.parseFloat("0.5"));
  println("hash " + "Processing".hashCode());
  println(1 + 2 + "3" + 4 + 5);
}
