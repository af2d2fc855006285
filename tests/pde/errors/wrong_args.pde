// A call with the wrong arguments.
void setup() {
  sphereDetail(map(mouseX, 0, width, 3, 200));  // ERROR: int(...) drops the fraction
}
