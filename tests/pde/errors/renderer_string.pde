// Java's renderer names are Strings; the port has them only inside size().
void setup() {
  size(200, 200, P3D);
  println("drawn by " + P3D);  // ERROR: names a renderer
}
