// A lambda: not in the port.
void setup() {
  Runnable r = () -> println("hi");  // ERROR: a lambda expression
}
