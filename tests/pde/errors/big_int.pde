// An int literal that does not fit.
void setup() {
  int big = 3000000000;  // ERROR: too large for an int
}
