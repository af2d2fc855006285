/**
 * A switch on a null String stops the sketch with NullPointerException,
 * at the switch's line; the null comes from cond ? "text" : null.
 */

String pick(int i) {
  return i > 0 ? "a" : null;
}

void setup() {
  for (int i = 1; i >= 0; i--) {
    String s = pick(i);
    println(s == null ? "null" : s);
    switch (s) {
      case "a":
        println("A");
        break;
      default:
        println("other");
    }
  }
}
