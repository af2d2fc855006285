// space_junk.cpp - benchmark scene: 500 small boxes of random size and place, all in ONE
// beginShape(QUADS) (3,000 quads), turning, under two point lights and an ambient light; the
// mouse's x moves the cloud nearer. After Processing's demo Topics/Geometry/SpaceJunk (there
// every cube is its own shape). randomSeed(0): the same boxes every run. Twin: space_junk.pde.
#include "processing.h"

const int kBoxes = 500;
float boxW[kBoxes], boxH[kBoxes], boxD[kBoxes], boxX[kBoxes], boxY[kBoxes], boxZ[kBoxes];

void setup() {
  size(640, 360, P3D);
  noStroke();
  randomSeed(0);
  for (int i = 0; i < kBoxes; i++) {
    boxW[i] = int(random(-10, 10)), boxH[i] = int(random(-10, 10)), boxD[i] = int(random(-10, 10));
    boxX[i] = int(random(-140, 140)), boxY[i] = int(random(-140, 140)), boxZ[i] = int(random(-140, 140));
  }
}

// One box's six faces as quads: from (-w/2, -h/2, -d/2) to (w, h, d), shifted, as the demo's cubes.
void boxQuads(float w, float h, float d, float x, float y, float z) {
  const float x0 = -w / 2 + x, x1 = w + x, y0 = -h / 2 + y, y1 = h + y, z0 = -d / 2 + z, z1 = d + z;
  vertex(x0, y0, z0), vertex(x1, y0, z0), vertex(x1, y1, z0), vertex(x0, y1, z0);  // front
  vertex(x0, y0, z1), vertex(x1, y0, z1), vertex(x1, y1, z1), vertex(x0, y1, z1);  // back
  vertex(x0, y0, z0), vertex(x0, y0, z1), vertex(x0, y1, z1), vertex(x0, y1, z0);  // left
  vertex(x1, y0, z0), vertex(x1, y0, z1), vertex(x1, y1, z1), vertex(x1, y1, z0);  // right
  vertex(x0, y0, z0), vertex(x1, y0, z0), vertex(x1, y0, z1), vertex(x0, y0, z1);  // top
  vertex(x0, y1, z0), vertex(x1, y1, z0), vertex(x1, y1, z1), vertex(x0, y1, z1);  // bottom
}

void draw() {
  background(0);
  fill(200);
  pointLight(51, 102, 255, 65, 60, 100);
  pointLight(200, 40, 60, -65, -60, -150);
  ambientLight(70, 70, 10);
  translate(width / 2, height / 2, -200 + mouseX * 0.65f);
  const float angle = 0.2f * frameCount;
  rotateY(radians(angle));
  rotateX(radians(angle));
  beginShape(QUADS);
  for (int i = 0; i < kBoxes; i++) boxQuads(boxW[i], boxH[i], boxD[i], boxX[i], boxY[i], boxZ[i]);
  endShape();
}
