// rect_grid.cpp - a grid of rectangles in 3D, a wave running through it.
//
// What it teaches
//   rect() is a 2D primitive, but in P3D it is drawn in the current transform like any shape:
//   after rotateX() the grid lies on a tilted plane, and translate(0, 0, z) lifts each
//   rectangle off it. rectMode(CENTER) places each one by its centre. The rectangles face the
//   camera's side of the plane (their normal is normal()'s default, +z), so lights() shades
//   them all alike; the wave's height sets each one's hue in colorMode(HSB).
//
// Controls
//   mouse y   tilts the plane
#include "processing.h"

const int kCols = 14, kRows = 9;
const float kStep = 34;

void setup() {
  size(640, 360, P3D);
  rectMode(CENTER);
  colorMode(HSB, 360, 100, 100);
  stroke(0, 0, 15);
}

void draw() {
  background(0, 0, 95);
  lights();
  translate(width / 2, height / 2 - 10, -80);
  rotateX(map(mouseY, 0, height, 0.2f, 1.3f));
  float t = frameCount * 0.05f;
  for (int row = 0; row < kRows; row++) {
    for (int col = 0; col < kCols; col++) {
      float x = (col - (kCols - 1) / 2.0f) * kStep;
      float y = (row - (kRows - 1) / 2.0f) * kStep;
      float wave = sin(dist(x, y, 0, 0) / 40 - t);  // -1 .. 1
      pushMatrix();
      translate(x, y, 30 * wave);
      fill(map(wave, -1, 1, 200, 20), 70, 95);
      rect(0, 0, kStep * 0.8f, kStep * 0.8f);
      popMatrix();
    }
  }
}
