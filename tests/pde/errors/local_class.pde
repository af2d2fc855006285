// A class inside a function.
void setup() {
  class Local {}  // ERROR: a class declared inside a function
}
