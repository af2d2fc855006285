// An interface method implemented without public (javac: weaker access privileges).
interface Shape { float area(); }
class Dot implements Shape {
  float area() {  // ERROR: write public float area
    return 0;
  }
}
void setup() {}
