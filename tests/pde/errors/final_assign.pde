// Assigning a final variable.
final int LIMIT = 10;
void setup() {
  LIMIT = 20;  // ERROR: is final
}
