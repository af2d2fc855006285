// SpaceCubes_port.cpp - a hand port of tests/pde/pixels/SpaceCubes. The cubes' six random
// numbers are drawn one statement at a time, in Java's order (C++ would not say in which order
// it evaluates a call's arguments).
#include "processing.h"

#include <vector>

struct Cube {
  int w, h, d, shiftX, shiftY, shiftZ;
  void drawCube() const {
    beginShape(QUADS);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(w + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, -h / 2 + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, h + shiftY, -d / 2 + shiftZ);
    vertex(w + shiftX, h + shiftY, d + shiftZ);
    vertex(-w / 2 + shiftX, h + shiftY, d + shiftZ);
    endShape();
    rotateY(radians(1));
    rotateX(radians(1));
    rotateZ(radians(1));
  }
};

float angle;
std::vector<Cube> cubes;

int randomInt(float low, float high) { return int(random(low, high)); }  // values stay in int range

void setup() {
  size(240, 180, P3D);
  noStroke();
  randomSeed(7);
  for (int i = 0; i < 60; i++) {
    int w = randomInt(-10, 10);
    int h = randomInt(-10, 10);
    int d = randomInt(-10, 10);
    int sx = randomInt(-90, 90);
    int sy = randomInt(-90, 90);
    int sz = randomInt(-90, 90);
    cubes.push_back({w, h, d, sx, sy, sz});
  }
}

void draw() {
  background(0);
  fill(200);
  pointLight(51, 102, 255, 65, 60, 100);
  pointLight(200, 40, 60, -65, -60, -150);
  ambientLight(70, 70, 10);
  translate(width / 2, height / 2, -100 + mouseX * 0.5f);
  rotateY(radians(angle));
  rotateX(radians(angle));
  for (const Cube& c : cubes) c.drawCube();
  angle += 5;
}
