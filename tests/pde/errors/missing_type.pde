// A Processing type not in this runtime.
PImage img;  // ERROR: not in this runtime yet
void setup() {}
