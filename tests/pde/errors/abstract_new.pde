// Creating an abstract class.
abstract class Shape { abstract float area(); }
void setup() {
  Shape s = new Shape();  // ERROR: is abstract
}
