// ColorGrid_port.cpp - a hand port of tests/pde/pixels/ColorGrid (processing.h's color class).
#include "processing.h"

color palette[] = {0xFFE63946, 0xFFF1FAEE, 0xFFA8DADC, 0xFF457B9D, 0xFF1D3557};
color warm = 0xFFFF8800;
color cool;

void setup() {
  size(200, 200, P3D);
  noStroke();
  cool = color(0, 128, 255);
}

void draw() {
  background(0xFF202020);
  for (int i = 0; i < 5; i++) {
    fill(palette[i]);
    rect(10 + i * 36, 10, 32, 32);
  }
  for (int i = 0; i < 5; i++) {
    fill(lerpColor(warm, cool, i / 4.0f));
    rect(10 + i * 36, 50, 32, 32);
  }
  colorMode(HSB, 360, 100, 100);
  for (int i = 0; i < 5; i++) {
    fill(i * 72, 80, 90);
    rect(10 + i * 36, 90, 32, 32);
  }
  colorMode(RGB, 255);
  fill(red(warm), 0, blue(cool));
  rect(10, 130, 180, 20);
  fill(128);
  rect(10, 160, 50, 30);
  fill(0xFF00FF00);
  rect(70, 160, 50, 30);
}
