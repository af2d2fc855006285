// this in a sketch function.
void setup() {
  println(this);  // ERROR: this outside a class
}
