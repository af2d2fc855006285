// sketch_2d.cpp - a 2D sketch (Processing's default renderer: size(w, h)) for test_api_pixels:
// built twice, as is and with -DAS_P3D (size(w, h, P3D)); both must give the same pixels, and
// only the 2D one says (once) that its thick strokes would be joined in Processing.
#include "processing.h"

void setup() {
#ifdef AS_P3D
  size(200, 150, P3D);
#else
  size(200, 150);
#endif
  noSmooth();
}

void draw() {
  background(240);
  fill(40, 120, 200);
  stroke(0);
  strokeWeight(1);
  rect(20, 20, 60, 50);
  fill(200, 80, 40);
  ellipse(140, 60, 70, 50);
  triangle(30, 140, 90, 90, 150, 140);
  strokeWeight(6);
  noFill();
  beginShape();
  vertex(110, 100);
  vertex(180, 110);
  vertex(150, 140);
  endShape(CLOSE);
}
