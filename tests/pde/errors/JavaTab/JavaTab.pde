// A sketch with a .java tab.
void setup() {}
