// noise_sphere.cpp - a sphere whose surface is pushed in and out by Perlin noise.
//
// What it teaches
//   noise(x, y, z) is smooth random: nearby arguments give nearby values between 0 and 1.
//   Each point of a sphere, direction d, is moved to radius r = 100 + 60 noise(1.8 d + t): a
//   lumpy ball that slowly changes as t grows. The surface normal at each vertex comes from
//   two tangents (the neighbours in longitude and latitude) and their cross product, written
//   with PVector; a light from the upper left then shades it like any P3D surface, vertex by
//   vertex (Gouraud), so every bump has a lit and a dark side.
//   noiseSeed(7) makes the shape the same every run, as in Processing.
//
// Controls
//   mouse x   turns the ball; the shape itself changes with time
#include "processing.h"

const int kLat = 80, kLon = 160;

// The displaced point of the sphere at latitude index i, longitude index j, time t.
PVector surface(int i, int j, float t) {
  float theta = PI * i / kLat;           // 0 at the top, PI at the bottom
  float phi = TWO_PI * j / kLon;
  PVector d(sin(theta) * cos(phi), -cos(theta), sin(theta) * sin(phi));
  float r = 100 + 60 * noise(1.8f * d.x + 2, 1.8f * d.y + 2, 1.8f * d.z + t);
  return PVector::mult(d, r);
}

void setup() {
  size(640, 360, P3D);
  noStroke();
  noiseSeed(7);
}

// normal() and vertex() for point (i, j): the normal from the two tangents through it.
void lumpyVertex(int i, int j, float t) {
  PVector p = surface(i, j, t);
  PVector east = PVector::sub(surface(i, j + 1, t), surface(i, j - 1, t));
  PVector south = PVector::sub(surface(std::min(i + 1, kLat), j, t), surface(std::max(i - 1, 0), j, t));
  PVector n = south.cross(east);
  if (n.magSq() == 0) n = p.copy();  // at the poles: straight out
  normal(n.x, n.y, n.z);
  vertex(p.x, p.y, p.z);
}

void draw() {
  background(20);
  ambientLight(50, 50, 60);
  directionalLight(220, 210, 190, 1, 0.7f, -0.6f);
  translate(width / 2, height / 2, 0);
  rotateY(map(mouseX, 0, width, -PI, PI));
  fill(230, 170, 90);
  float t = frameCount * 0.01f;
  for (int i = 0; i < kLat; i++) {
    beginShape(TRIANGLE_STRIP);
    for (int j = 0; j <= kLon; j++) {
      lumpyVertex(i, j, t);
      lumpyVertex(i + 1, j, t);
    }
    endShape();
  }
}
