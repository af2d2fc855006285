// A switch with ->.
void setup() {
  int k = 2;
  switch (k) {
    case 1 -> println("one");  // ERROR: a switch with -> cases
  }
}
