// pixels is an array in Java; the port has pixels[i] and pixels.length.
void setup() {
  size(100, 100, P3D);
  loadPixels();
  int n = pixels.length;
  pixels[n - 1] = color(255);
  int[] copy = pixels;  // ERROR: pixels as a whole array
}
