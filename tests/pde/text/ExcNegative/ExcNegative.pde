// An array of a negative size: NegativeArraySizeException.
void setup() {
  int n = 3 - 5;
  println("size " + n);
  float[] f = new float[n];
  println(f.length);
}
