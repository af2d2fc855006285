// StaticScene_port.cpp - a hand port of tests/pde/pixels/StaticScene.
#include "processing.h"

void setup() {
  size(200, 150, P3D);
  background(40);
  lights();
  noStroke();
  for (int i = 0; i < 3; i++) {
    pushMatrix();
    translate(40 + i * 60, 75, 0);
    rotateY(0.5f * i);
    rotateX(0.3f);
    fill(80 + i * 60, 120, 200 - i * 50);
    if (i % 2 == 0) box(36);
    else sphere(22);
    popMatrix();
  }
  stroke(255);
  line(10, 140, 190, 140);
  noLoop();
}

void draw() {}
