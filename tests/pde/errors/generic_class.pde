// A generic class.
class Box<T> {  // ERROR: a generic class
  T item;
}
void setup() {}
