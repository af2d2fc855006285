// Integer division by zero: ArithmeticException (a float division would give Infinity).
void setup() {
  int total = 10, count = 0;
  println(10.0 / count);
  println("average " + total / count);
}
