// A statement after return.
void setup() {
  return;
  println("never");  // ERROR: can never run
}
