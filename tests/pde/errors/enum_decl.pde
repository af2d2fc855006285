// An enum.
enum Mode { DRAW, ERASE }  // ERROR: an enum
void setup() {}
