// environment.cpp - size(), frame control, time, saveFrame, println (PApplet "Environment").
#include <cmath>
#include <cstdio>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

int width = 100, height = 100, frameCount = 0;
float frameRate = 60;  // PApplet's initial value; the runner's moving average afterwards
bool focused = true;
int pixelDensity = 1, pixelWidth = 100, pixelHeight = 100;

namespace {
constexpr int kMaxSize = 16384;  // larger than any GL_MAX_RENDERBUFFER_SIZE we can rely on
}

void size(int w, int h) { size(w, h, JAVA2D); }

void size(int w, int h, int renderer) {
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
  c.state.renderer = renderer == JAVA2D || renderer == P2D ? renderer : P3D;
  c.state.resize(w, h);
  ::width = ::pixelWidth = w;
  ::height = ::pixelHeight = h;
  // The surface opens at the first drawing call (or after setup()), so smooth() and
  // noSmooth() may still follow size(), as in Processing.
}

void p3d_frameRate(float fps) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    p3d::warnOnce("frameRate:range", "frameRate(" + std::to_string(fps) +
                                         "): the rate must be a positive number; keeping " +
                                         std::to_string(ctx().targetFps));
    return;
  }
  ctx().targetFps = fps;
}

float p3d_frameRate() { return ::frameRate; }

// Processing draws pixelDensity(2) at twice the resolution on high-DPI screens. Here the canvas
// is always width x height pixels and the window scales it to the screen (docs: the live window).
void p3d_pixelDensity(int density) {
  if (density == 1) return;
  p3d::warnOnce("pixelDensity:value", "pixelDensity(" + std::to_string(density) +
                                          "): this runtime draws at density 1 (a high-DPI window scales the "
                                          "picture); pixelDensity stays 1");
}

int displayDensity() { return 1; }

int millis() { return ctx().millisSource ? ctx().millisSource() : 0; }

void noLoop() { ctx().looping = false; }
void loop() { ctx().looping = true; }
void redraw() { ctx().redrawRequested = true; }
void exit() { ctx().exitRequested = true; }

void smooth() { smooth(2); }  // P3D: smooth() is smooth(2), its default

// Processing's P3D asks the GPU for `level` samples a pixel; the renderer gives the nearest
// count it has (llvmpipe: 1 or 4; the CPU renderer 1, 2, 4 or 8), and --counters says which.
void smooth(int level) {
  if (ctx().hasSurface()) {
    p3d::warnOnce("smooth:late", "smooth() must be called in setup() before drawing; ignored");
    return;
  }
  int use = level < 1 ? 1 : (level > 8 ? 8 : level);
  if (use != level)
    p3d::warnOnce("smooth:range", "smooth(" + std::to_string(level) + "): the level must be 1 (no smoothing), 2, 4 or 8; using " +
                                      std::to_string(use));
  ctx().requestedSamples = use;
}

void noSmooth() {
  if (ctx().hasSurface()) {
    p3d::warnOnce("smooth:late", "noSmooth() must be called in setup() before drawing; ignored");
    return;
  }
  ctx().requestedSamples = 1;
}

void saveFrame() { saveFrame("screen-####.png"); }
void saveFrame(const std::string& name) {
  std::string error;
  // As Processing: a message and the sketch goes on; the run then exits 1 (output was lost).
  if (!ctx().save(name, error)) {
    p3d::warnOnce("saveFrame:" + name, "saveFrame(): " + error);
    ctx().outputLost = true;
  }
}

