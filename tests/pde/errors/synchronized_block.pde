// synchronized.
void setup() {
  synchronized (this) {  // ERROR: synchronized: not supported
  }
}
