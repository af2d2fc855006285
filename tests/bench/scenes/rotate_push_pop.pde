// rotate_push_pop.pde - benchmark scene (Processing Java, for processing.js): 12 overlapping
// box(200) under lights(). The same sketch as rotate_push_pop.cpp.

int kBoxes = 12;
float kStep = PI / 24;

void setup() {
  size(640, 360, P3D);
  noStroke();
}

void draw() {
  lights();
  background(0, 0, 26);
  translate(width / 2, height / 2);
  float a = 0.01 * frameCount;
  for (int i = 0; i < kBoxes; i++) {
    pushMatrix();
    fill(map(i, 0, kBoxes - 1, 0, 255));
    rotateY(a + kStep * i);
    rotateX(a / 2 + kStep * i);
    box(200);
    popMatrix();
  }
}
