// spin.cpp - a C++ sketch of a student's project.
#include "processing.h"

void setup() { size(120, 90, P3D); }

void draw() {
  background(20);
  lights();
  translate(width / 2, height / 2, 0);
  rotateY(frameCount * 0.05f);
  box(40);
}
