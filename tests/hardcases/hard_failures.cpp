// hard_failures.cpp - the sketch test_failures.sh drives through the runtime's failure paths
// (docs/failures.md). HARD_CASE picks what it does:
//   throw_H    the function H (setup, draw, keyPressed, keyReleased, keyTyped, mousePressed,
//              mouseReleased, mouseMoved, mouseDragged) throws std::runtime_error("thrown in H")
//   millis     frameRate(0.001): prints millis() at frames 2147, 2148 and 3000 (past 2^31 ms)
//   println    println() every frame (the sketch's own output: a failed print is dropped)
//   saveframe  saveFrame(HARD_ARG) every frame (Processing: a message, and the sketch goes on)
//   keys       prints key and keyCode in keyPressed() and keyTyped()
//   big        size(16384, 16384), background only (the read-back is 1 GB)
//   slow       size(2400, 2400), a lit sphere (its PNG takes a while to write: signal tests)
// otherwise a 64x48 sketch whose background changes with frameCount.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "processing.h"

static std::string gCase;

static void maybeThrow(const char* fn) {
  if (gCase == std::string("throw_") + fn) throw std::runtime_error(std::string("thrown in ") + fn);
}

void setup() {
  const char* c = std::getenv("HARD_CASE");
  gCase = c ? c : "";
  if (gCase == "big") size(16384, 16384);
  else if (gCase == "slow") size(2400, 2400);
  else size(64, 48);
  if (gCase == "millis") frameRate(0.001f);
  maybeThrow("setup");
}

void draw() {
  maybeThrow("draw");
  background(frameCount * 10 % 256);
  if (gCase == "slow") {
    lights();
    translate(width / 2.0f, height / 2.0f, 0);
    sphere(900);
  }
  if (gCase == "millis" && (frameCount == 2147 || frameCount == 2148 || frameCount == 3000))
    std::printf("frame=%d millis=%d\n", frameCount, millis());
  if (gCase == "println") println("frame " + std::to_string(frameCount));
  if (gCase == "saveframe") saveFrame(std::getenv("HARD_ARG") ? std::getenv("HARD_ARG") : "sf-####.png");
}

void keyPressed() {
  if (gCase == "keys") std::printf("keyPressed key=%d keyCode=%d\n", key, keyCode);
  maybeThrow("keyPressed");
}
void keyTyped() {
  if (gCase == "keys") std::printf("keyTyped key=%d\n", key);
  maybeThrow("keyTyped");
}
void keyReleased() { maybeThrow("keyReleased"); }
void mousePressed() { maybeThrow("mousePressed"); }
void mouseReleased() { maybeThrow("mouseReleased"); }
void mouseMoved() { maybeThrow("mouseMoved"); }
void mouseDragged() { maybeThrow("mouseDragged"); }
