// break outside a loop.
void setup() {
  break;  // ERROR: break outside a loop
}
