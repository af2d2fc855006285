// A library the port does not have.
import processing.video.*;  // ERROR: not available in the C++ port
void setup() {}
