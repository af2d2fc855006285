// mixture_grid.cpp - benchmark scene: a grid of 77 boxes under a point, a directional and a
// spot light, turned by the mouse. The shape of Processing's example Basics/Lights/MixtureGrid
// (Processing Java twin: mixture_grid.pde, for processing.js).
#include "processing.h"

void setup() {
  size(640, 360, P3D);
  noStroke();
}

void threeLights() {
  pointLight(150, 100, 0, 200, -150, 0);                            // orange, above on the right
  directionalLight(0, 102, 255, 1, 0, 0);                           // blue, shining rightwards
  spotLight(255, 255, 109, 0, 40, 200, 0, -0.5, -0.5, PI / 2, 2);  // yellow, from the front
}

void draw() {
  threeLights();
  background(0);
  const float turnY = map(mouseX, 0, width, 0, PI), turnX = map(mouseY, 0, height, 0, PI);
  for (int column = 0; column <= 10; column++) {    // x = 0, 60, ..., 600
    for (int row = 0; row <= 6; row++) {            // y = 0, 60, ..., 360
      pushMatrix();
      translate(column * 60, row * 60);
      rotateY(turnY);
      rotateX(turnX);
      box(90);
      popMatrix();
    }
  }
}
