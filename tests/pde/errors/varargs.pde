// Varargs.
int sum(int... xs) {  // ERROR: a variable number of parameters
  return 0;
}
void setup() {}
