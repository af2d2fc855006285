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

  // loadPixels()/updatePixels()/get()/set() (api/pixels.cpp): the canvas as Processing's int[]
  // pixels, 0xAARRGGBB, rows top to bottom. `pixelsLoaded`: the buffer is the picture as it is
  // now (drawing anything clears it); `pixelsModified`: set() changed it, and it goes back onto
  // the canvas before the next drawing, read-back or the end of the frame.
  std::vector<uint32_t> pixelBuffer;
  bool pixelsLoaded = false, pixelsModified = false;
  void loadPixels();         // the picture into pixelBuffer (if not loaded)
  // The depth-sort batch: its uniforms (modelview identity) and its geometry.
  DrawCall sortCall;
  std::shared_ptr<ImmediateGeometry> sortBatch;
  void writeModifiedPixels();  // pixelBuffer onto the canvas (if modified)

  float targetFps = 60;
  double frameTimeAvg = 1.0 / 60;      // EMA of frame time (frameRate() = 1 / this)
  std::function<int()> millisSource;  // virtual clock headless, wall clock in a window

  // The renderer, opening the surface (default 100x100) and beginning the frame if needed;
  // what set() changed and the shapes held for depth sorting go to it first.
  Renderer& gfx();
  // Every shape's DrawCall: to the renderer now, or, under hint(ENABLE_DEPTH_SORT), into one
  // batch in eye space that flushSorted() sorts back to front and draws (core/depth_sort.h)
  // before anything else reaches the renderer, as P3D's flush does.
  void draw(const DrawCall& dc);
  void flushSorted();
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
