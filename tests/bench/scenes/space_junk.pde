// space_junk.pde - benchmark scene (Processing Java, for processing.js): 500 small boxes in ONE
// beginShape(QUADS), two point lights and an ambient light. The same sketch as space_junk.cpp.

int kBoxes = 500;
float[] boxW = new float[kBoxes], boxH = new float[kBoxes], boxD = new float[kBoxes];
float[] boxX = new float[kBoxes], boxY = new float[kBoxes], boxZ = new float[kBoxes];

void setup() {
  size(640, 360, P3D);
  noStroke();
  randomSeed(0);
  for (int i = 0; i < kBoxes; i++) {
    boxW[i] = int(random(-10, 10)); boxH[i] = int(random(-10, 10)); boxD[i] = int(random(-10, 10));
    boxX[i] = int(random(-140, 140)); boxY[i] = int(random(-140, 140)); boxZ[i] = int(random(-140, 140));
  }
}

void boxQuads(float w, float h, float d, float x, float y, float z) {
  float x0 = -w / 2 + x, x1 = w + x, y0 = -h / 2 + y, y1 = h + y, z0 = -d / 2 + z, z1 = d + z;
  vertex(x0, y0, z0); vertex(x1, y0, z0); vertex(x1, y1, z0); vertex(x0, y1, z0);
  vertex(x0, y0, z1); vertex(x1, y0, z1); vertex(x1, y1, z1); vertex(x0, y1, z1);
  vertex(x0, y0, z0); vertex(x0, y0, z1); vertex(x0, y1, z1); vertex(x0, y1, z0);
  vertex(x1, y0, z0); vertex(x1, y0, z1); vertex(x1, y1, z1); vertex(x1, y1, z0);
  vertex(x0, y0, z0); vertex(x1, y0, z0); vertex(x1, y0, z1); vertex(x0, y0, z1);
  vertex(x0, y1, z0); vertex(x1, y1, z0); vertex(x1, y1, z1); vertex(x0, y1, z1);
}

void draw() {
  background(0);
  fill(200);
  pointLight(51, 102, 255, 65, 60, 100);
  pointLight(200, 40, 60, -65, -60, -150);
  ambientLight(70, 70, 10);
  translate(width / 2, height / 2, -200 + mouseX * 0.65);
  float angle = 0.2 * frameCount;
  rotateY(radians(angle));
  rotateX(radians(angle));
  beginShape(QUADS);
  for (int i = 0; i < kBoxes; i++) boxQuads(boxW[i], boxH[i], boxD[i], boxX[i], boxY[i], boxZ[i]);
  endShape();
}
