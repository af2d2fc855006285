// InputBox_port.cpp - a hand port of tests/pde/pixels/InputBox (the reference its pixels are
// checked against).
#include "processing.h"

float x = 0, y = 0;
int presses = 0;
boolean big = false;

void setup() {
  size(200, 160, P3D);
  noStroke();
}

void mousePressed() { presses++; }

void keyPressed() {
  if (key == CODED) {
    if (keyCode == LEFT) x -= 10;
    else if (keyCode == RIGHT) x += 10;
    else if (keyCode == UP) y -= 10;
    else if (keyCode == DOWN) y += 10;
  } else if (key == 'b') {
    big = !big;
  }
}

void draw() {
  background(keyPressed ? 60 : 20);
  lights();
  if (mousePressed) {
    if (mouseButton == LEFT) fill(255, 60, 60);
    else fill(60, 60, 255);
  } else {
    fill(200);
  }
  translate(width / 2 + x, height / 2 + y, 0);
  rotateY(presses * 0.3f);
  rotateX(0.4f);
  box(big ? 70 : 40);
}
