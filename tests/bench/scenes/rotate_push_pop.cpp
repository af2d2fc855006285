// rotate_push_pop.cpp - benchmark scene: 12 overlapping box(200), each turned a little more,
// grey from black to white, under lights(). The shape of Processing's example
// Basics/Transform/RotatePushPop; the angle is a function of frameCount. Twin: rotate_push_pop.pde.
#include "processing.h"

const int kBoxes = 12;
const float kStep = PI / 24;  // the turn from one box to the next

void setup() {
  size(640, 360, P3D);
  noStroke();
}

void draw() {
  lights();
  background(0, 0, 26);
  translate(width / 2, height / 2);
  const float a = 0.01f * frameCount;
  for (int i = 0; i < kBoxes; i++) {
    pushMatrix();
    fill(map(i, 0, kBoxes - 1, 0, 255));
    rotateY(a + kStep * i);
    rotateX(a / 2 + kStep * i);
    box(200);
    popMatrix();
  }
}
