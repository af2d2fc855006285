// == on Strings.
void setup() {
  String answer = "y" + "es";
  if (answer == "yes") {  // ERROR: compares which objects they are
    println("ok");
  }
}
