// A misspelled function.
void setup() {
  size(200, 200);
  elipse(10, 10, 5, 5);  // ERROR: unknown function elipse
}
