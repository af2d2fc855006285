// A path without a return.
int sign(int x) {
  if (x > 0) return 1;
  else if (x < 0) return -1;
}  // ERROR: on every path: add a return at the end
void setup() {}
