/**
 * Text switch.
 *
 * A switch on a String, as Java runs it: cases that share a body, a case
 * that runs on into the next, a break from inside an if, a default in
 * the middle, and a break inside a loop inside a case.
 */

String describe(String word) {
  String out = "";
  switch (word) {
    case "cat":
    case "dog":
      out += "pet";
      break;
    case "oak":
      out += "tree ";
    case "moss":
      out += "plant";
      break;
    default:
      out += "thing";
    case "rock":
      out += "!";
      break;
  }
  return out;
}

void setup() {
  String[] words = {"cat", "dog", "oak", "moss", "rock", "sky"};
  for (String w : words) {
    println(w + ": " + describe(w));
  }
  for (int i = 0; i < 3; i++) {
    String mode = i == 1 ? "skip" : "count";
    switch (mode) {
      case "skip":
        if (i > 0) break;
        println("not reached");
        break;
      case "count":
        for (int k = 0; k < 5; k++) {
          if (k == 2) break;
          print(k + " ");
        }
        println("counted " + i);
        break;
    }
  }
  switch (words[5]) {
    case "sky":
      println("blue");
      break;
    default:
      println("?");
  }
}
