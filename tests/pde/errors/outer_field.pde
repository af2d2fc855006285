// A class inside a class that uses the outer object.
class Outer {
  int count = 3;
  class Inner {
    int twice() {
      return count * 2;  // ERROR: a field of the enclosing class Outer
    }
  }
}
void setup() {}
