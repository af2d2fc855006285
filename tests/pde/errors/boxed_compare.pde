// == on two Integer objects.
void setup() {
  Integer a = 1000, b = 1000;
  println(a == b);  // ERROR: compares identities
}
