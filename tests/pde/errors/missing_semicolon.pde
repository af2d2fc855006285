// A missing semicolon.
void setup() {
  size(200, 200)  // ERROR: expected
  background(0);
}
