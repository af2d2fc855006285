// environment.cpp - size(), frame control, time, saveFrame, println (PApplet "Environment").
#include <cmath>
#include <cstdio>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

int width = 100, height = 100, frameCount = 0;

namespace {
constexpr int kMaxSize = 16384;  // larger than any GL_MAX_RENDERBUFFER_SIZE we can rely on
}

void size(int w, int h, int /*renderer: always P3D here*/) {
  auto& c = ctx();
  if (c.sizeCalled || c.hasSurface()) {
    if (w != c.state.width || h != c.state.height)
      p3d::warnOnce("size:twice", "size(" + std::to_string(w) + ", " + std::to_string(h) +
                                      ") ignored: the sketch is already " + std::to_string(c.state.width) +
                                      "x" + std::to_string(c.state.height) +
                                      " (call size() once, first thing in setup())");
    return;
  }
  if (w < 1 || h < 1 || w > kMaxSize || h > kMaxSize) {
    int cw = w < 1 ? 100 : (w > kMaxSize ? kMaxSize : w);
    int ch = h < 1 ? 100 : (h > kMaxSize ? kMaxSize : h);
    p3d::warnOnce("size:range", "size(" + std::to_string(w) + ", " + std::to_string(h) +
                                    "): width and height must be 1.." + std::to_string(kMaxSize) +
                                    "; using " + std::to_string(cw) + "x" + std::to_string(ch));
    w = cw;
    h = ch;
  }
  c.sizeCalled = true;
  c.state.resize(w, h);
  ::width = w;
  ::height = h;
  // The surface opens at the first drawing call (or after setup()), so smooth() and
  // noSmooth() may still follow size(), as in Processing.
}

void frameRate(float fps) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    p3d::warnOnce("frameRate:range", "frameRate(" + std::to_string(fps) +
                                         "): the rate must be a positive number; keeping " +
                                         std::to_string(ctx().targetFps));
    return;
  }
  ctx().targetFps = fps;
}

float frameRate() { return float(1.0 / ctx().frameTimeAvg); }

int millis() { return ctx().millisSource ? ctx().millisSource() : 0; }

void noLoop() { ctx().looping = false; }
void loop() { ctx().looping = true; }
void redraw() { ctx().redrawRequested = true; }
void exit() { ctx().exitRequested = true; }

void smooth(int level) {
  if (ctx().hasSurface()) {
    p3d::warnOnce("smooth:late", "smooth() must be called in setup() before drawing; ignored");
    return;
  }
  ctx().requestedSamples = level < 1 ? 1 : level;
}

void noSmooth() { smooth(1); }

void saveFrame() { saveFrame("screen-####.png"); }
void saveFrame(const std::string& name) {
  std::string error;
  // As Processing: a message and the sketch goes on; the run then exits 1 (output was lost).
  if (!ctx().save(name, error)) {
    p3d::warnOnce("saveFrame:" + name, "saveFrame(): " + error);
    ctx().outputLost = true;
  }
}

void println(const std::string& s) { std::printf("%s\n", s.c_str()); std::fflush(stdout); }
void println(const char* s) { println(std::string(s)); }
void println(int v) { println(std::to_string(v)); }
void println(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  println(std::string(buf));
}
void print(const std::string& s) { std::printf("%s", s.c_str()); std::fflush(stdout); }
