// input_probe.cpp - a test sketch that logs every frame and every input callback to stdout.
//
// tests/window/test_window.sh drives it with xdotool in a real (Xvfb) window and reads the
// log back. One line per draw() and per callback, each flushed at once so the test can wait
// on the log while the sketch runs. Numbers only (key and keyCode as ints), key=value pairs:
//
//   setup width=400 height=300
//   draw frame=N mouseX=.. mouseY=.. pmouseX=.. pmouseY=.. mouseIsPressed=0|1 keyIsPressed=0|1 key=.. keyCode=..
//   keyPressed key=.. keyCode=..      (likewise keyReleased, keyTyped)
//   mousePressed mouseButton=.. mouseX=.. mouseY=..      (likewise mouseReleased)
//   mouseMoved mouseX=.. mouseY=.. pmouseX=.. pmouseY=..  (likewise mouseDragged)
//
// The picture: a sphere lit by a point light that follows the mouse.
#include <cstdarg>
#include <cstdio>

#include "processing.h"

namespace {

void logLine(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
void logLine(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  std::vprintf(fmt, args);
  va_end(args);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void logKey(const char* what) { logLine("%s key=%d keyCode=%d", what, key, keyCode); }
void logButton(const char* what) {
  logLine("%s mouseButton=%d mouseX=%d mouseY=%d", what, mouseButton, mouseX, mouseY);
}
void logMotion(const char* what) {
  logLine("%s mouseX=%d mouseY=%d pmouseX=%d pmouseY=%d", what, mouseX, mouseY, pmouseX, pmouseY);
}

}  // namespace

void setup() {
  size(400, 300, P3D);
  noStroke();
  logLine("setup width=%d height=%d", width, height);
}

void draw() {
  logLine("draw frame=%d mouseX=%d mouseY=%d pmouseX=%d pmouseY=%d mouseIsPressed=%d keyIsPressed=%d key=%d keyCode=%d",
          frameCount, mouseX, mouseY, pmouseX, pmouseY, mouseIsPressed ? 1 : 0, keyIsPressed ? 1 : 0, key,
          keyCode);
  background(24);
  ambientLight(40, 40, 40);
  pointLight(255, 255, 255, mouseX, mouseY, 200);
  fill(mouseIsPressed ? 255 : 200, 160, keyIsPressed ? 255 : 80);
  translate(width / 2, height / 2, 0);
  sphere(90);
}

void keyPressed() { logKey("keyPressed"); }
void keyReleased() { logKey("keyReleased"); }
void keyTyped() { logKey("keyTyped"); }
void mousePressed() { logButton("mousePressed"); }
void mouseReleased() { logButton("mouseReleased"); }
void mouseMoved() { logMotion("mouseMoved"); }
void mouseDragged() { logMotion("mouseDragged"); }
