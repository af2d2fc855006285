// rgb_cube.cpp - the RGB colour space as a cube, in colorMode(RGB, 1).
//
// What it teaches
//   colorMode(RGB, 1) makes every colour value run from 0 to 1 instead of 0 to 255, so a point
//   (x, y, z) of the unit cube can be its own colour: fill(x, y, z). The eight corners are
//   black, the three primaries, the three secondaries and white; P3D blends the vertex colours
//   across each face (the fill of every vertex() is kept with it).
//
// Controls
//   mouse   turns the cube (x: about the vertical axis, y: about the horizontal one)
#include "processing.h"

// One corner of the cube: its colour is its position in the unit cube.
void corner(float r, float g, float b) {
  fill(r, g, b);
  vertex(2 * r - 1, 2 * g - 1, 2 * b - 1);
}

void setup() {
  size(640, 360, P3D);
  noStroke();
  colorMode(RGB, 1);
}

void draw() {
  background(0.5);
  translate(width / 2, height / 2, 0);
  rotateX(map(mouseY, 0, height, HALF_PI, -HALF_PI));
  rotateY(map(mouseX, 0, width, -PI, PI));
  scale(90);
  beginShape(QUADS);
  corner(0, 1, 1); corner(1, 1, 1); corner(1, 0, 1); corner(0, 0, 1);  // z = 1
  corner(1, 1, 1); corner(1, 1, 0); corner(1, 0, 0); corner(1, 0, 1);  // x = 1
  corner(1, 1, 0); corner(0, 1, 0); corner(0, 0, 0); corner(1, 0, 0);  // z = 0
  corner(0, 1, 0); corner(0, 1, 1); corner(0, 0, 1); corner(0, 0, 0);  // x = 0
  corner(0, 1, 0); corner(1, 1, 0); corner(1, 1, 1); corner(0, 1, 1);  // y = 1
  corner(0, 0, 0); corner(0, 0, 1); corner(1, 0, 1); corner(1, 0, 0);  // y = 0
  endShape();
}
