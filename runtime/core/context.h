// context.h - the running sketch: state, renderer, frame flags, callbacks.
//
// One global Context (ctx()) backs the free functions of processing.h, as PApplet backs a
// Java sketch. The runner (runtime/main) fills in how to open a surface; tests fill in a
// recording renderer instead.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "renderer.h"
#include "state.h"

namespace p3d {

using Callback = void (*)();
struct Callbacks {
  Callback setup = nullptr, draw = nullptr;
  Callback keyPressed = nullptr, keyReleased = nullptr, keyTyped = nullptr;
  Callback mousePressed = nullptr, mouseReleased = nullptr, mouseMoved = nullptr,
           mouseDragged = nullptr;
};

class Context {
 public:
  State state;
  Callbacks callbacks;
  std::string sketchName = "sketch";

  // Opens the drawing surface at w x h with the given MSAA samples (set by the runner).
  std::function<std::unique_ptr<Renderer>(int w, int h, int samples)> openSurface;
  std::unique_ptr<Renderer> renderer;

  bool sizeCalled = false;
  bool frameBegun = false;
  bool firstFrame = true;  // the setup() frame clears to the background colour
  bool looping = true, redrawRequested = false, exitRequested = false;
  bool outputLost = false;  // a saveFrame() failed (its message printed): the run exits 1
  int requestedSamples = 2;  // Processing's smooth(): 2x MSAA

  float targetFps = 60;
  double frameTimeAvg = 1.0 / 60;      // EMA of frame time (frameRate() = 1 / this)
  std::function<int()> millisSource;  // virtual clock headless, wall clock in a window

  // The renderer, opening the surface (default 100x100) and beginning the frame if needed.
  Renderer& gfx();
  bool hasSurface() const { return renderer != nullptr; }
  void openIfNeeded();
  void beginFrame();  // Processing's beginDraw
  void endFrame();    // Processing's endDraw
  // Writes the current picture to a PNG (#### replaced by frameCount). On failure returns
  // false and sets `error` (it prints nothing), also when the memory for the read-back runs
  // out.
  bool save(const std::string& pattern, std::string& error);

  void reset();  // back to a fresh sketch (tests)
};

Context& ctx();

// Processing's insertFrame: "dir/f-####.png" with frame 7 -> "dir/f-0007.png"; the span
// from the first to the last '#' is replaced ("a#b#c" -> "a007c"); a lone '#' is kept.
std::string insertFrame(const std::string& pattern, int frame);
// Whether insertFrame changes the name (--out then saves every frame).
bool isFramePattern(const std::string& pattern);

}  // namespace p3d
