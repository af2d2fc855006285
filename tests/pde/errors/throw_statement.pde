// throw.
void setup() {
  throw new RuntimeException("stop");  // ERROR: throw: not supported
}
