// press_to_light.cpp - a box that is lit only while the mouse is pressed.
//
// What it teaches
//   Without lights() P3D draws a shape in its fill colour, flat: no side is darker than
//   another, and a box looks like a hexagon. While the mouse is pressed, lights() switches on
//   an ambient and a directional light, and the faces get their own shades.
//   `mousePressed` is both a variable (true while a button is down) and a function the sketch
//   may define (called once for each press), exactly as in Processing: this sketch uses both.
//
// Controls
//   mouse button   hold: lights on; each press also turns the box's colour one step round the
//                  colour wheel (colorMode(HSB, 8, 1, 1): 8 hues)
#include "processing.h"

float spin = 0.0;
int presses = 0;

void setup() {
  size(640, 360, P3D);
  noStroke();
  colorMode(HSB, 8, 1, 1);  // from here on every colour is hue 0..8, saturation and brightness 0..1
}

void draw() {
  background(0, 0, 0.2);  // dark grey (background(51) would now be read as a packed colour)
  if (mousePressed) {
    lights();
  }
  spin += 0.01;
  fill(presses % 8, 0.6, 1);
  pushMatrix();
  translate(width / 2, height / 2, 0);
  rotateX(PI / 9);
  rotateY(PI / 5 + spin);
  box(150);
  popMatrix();
}

void mousePressed() {
  presses++;
}
