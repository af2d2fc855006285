// A float where an int is needed.
void setup() {
  int x = random(10);  // ERROR: write int(...) to drop the fraction
}
