// instanceof with a pattern.
class A {}
void setup() {
  Object o = new A();
  if (o instanceof A a) {  // ERROR: a pattern
    println(a);
  }
}
