// A value computed and dropped.
void setup() {
  int x = 1;
  x + 1;  // ERROR: not a statement
}
