// A variable that was never declared.
void setup() {
  speed = 5;  // ERROR: unknown name speed
}
