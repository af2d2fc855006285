// An ArrayList without its element type.
ArrayList list = new ArrayList();  // ERROR: a raw ArrayList
void setup() {}
