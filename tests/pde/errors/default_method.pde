// A default method in an interface.
interface Shape {
  default float area() { return 0; }  // ERROR: a default method in an interface
}
void setup() {}
