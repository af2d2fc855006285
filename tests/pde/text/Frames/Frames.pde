/**
 * Frames.
 *
 * settings() with size(), fields set before setup() runs, draw() called
 * once per frame until noLoop().
 */
// frames: 10

float start = 0.5;
int[] history = new int[5];
String label = "frame";

void settings() {
  size(320, 240);
}

void setup() {
  randomSeed(1);
  println(width + " " + height + " " + history.length + " " + label);
}

void draw() {
  history[frameCount % history.length] = frameCount;
  println(label + " " + frameCount + " " + history[frameCount % 5]);
  if (frameCount == 4) {
    println("stopping");
    noLoop();
  }
}
