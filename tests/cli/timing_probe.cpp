// timing_probe.cpp - a test sketch that prints what each draw() and handler sees, so the
// command-line tests can check event timing, pmouse and millis() from the outside.
#include <cstdio>

#include "processing.h"

void setup() {
  size(64, 48, P3D);
  std::printf("setup frameCount=%d millis=%d mouseX=%d\n", frameCount, millis(), mouseX);
}

void draw() {
  background(frameCount * 10 % 256);
  std::printf("draw frameCount=%d millis=%d mouseX=%d mouseY=%d pmouseX=%d pressed=%d key=%d\n", frameCount,
              millis(), mouseX, mouseY, pmouseX, int(mouseIsPressed), key);
  if (frameCount == 2) saveFrame("probe-##.png");
  if (frameCount == 3) frameRate(30);
}

void keyPressed() {
  if (key == 'n') noLoop();
  if (key == 'r') redraw();
  if (key == 'g') loop();
  std::printf("keyPressed key=%d keyCode=%d frameCount=%d\n", key, keyCode, frameCount);
}
void mousePressed() { std::printf("mousePressed button=%d x=%d frameCount=%d\n", mouseButton, mouseX, frameCount); }
