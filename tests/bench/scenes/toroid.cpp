// toroid.cpp - benchmark scene: a torus lathed from a circle, 61 beginShape(QUAD_STRIP) strips
// of 4,838 triangles in all, spinning under lights(). The shape of Processing's example
// Topics/Geometry/Toroid (its default: 40 points a ring, 60 segments). Twin: toroid.pde.
#include "processing.h"

const int kPoints = 40, kSegments = 60;
const float kRingRadius = 60, kLatheRadius = 100;
float ringX[kPoints + 1], ringZ[kPoints + 1];        // the circle being lathed (x, z)
float lastX[kPoints + 1], lastY[kPoints + 1], lastZ[kPoints + 1];  // the previous segment's ring

void setup() {
  size(640, 360, P3D);
  float angle = 0;
  for (int i = 0; i <= kPoints; i++) {
    ringX[i] = kLatheRadius + sin(radians(angle)) * kRingRadius;
    ringZ[i] = cos(radians(angle)) * kRingRadius;
    angle += 360.0f / kPoints;
  }
}

void draw() {
  background(50, 64, 42);
  lights();
  noStroke();
  fill(150, 195, 125);
  translate(width / 2, height / 2, -100);
  rotateX(frameCount * PI / 150);
  rotateY(frameCount * PI / 170);
  rotateZ(frameCount * PI / 90);
  // Each strip joins the previous segment's ring to this one's (the first strip has only
  // the first ring, as in the example: a strip of 41 vertices).
  float lathe = 0;
  for (int s = 0; s <= kSegments; s++) {
    beginShape(QUAD_STRIP);
    for (int i = 0; i <= kPoints; i++) {
      if (s > 0) vertex(lastX[i], lastY[i], lastZ[i]);
      lastX[i] = cos(radians(lathe)) * ringX[i];
      lastY[i] = sin(radians(lathe)) * ringX[i];
      lastZ[i] = ringZ[i];
      vertex(lastX[i], lastY[i], lastZ[i]);
    }
    endShape();
    lathe += 360.0f / kSegments;
  }
}
