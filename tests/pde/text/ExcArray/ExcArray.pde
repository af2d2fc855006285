// An index one past the end: Java stops the sketch with ArrayIndexOutOfBoundsException.
int[] values = new int[4];

void setup() {
  fillValues();
  println("done?");
}
