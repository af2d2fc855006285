#include "context.h"

#include <cstdlib>
#include <new>

#include "message.h"
#include "png_io.h"

extern int width, height, frameCount;  // processing.h globals (defined in api/environment.cpp)

namespace p3d {

Context& ctx() {
  static Context c;
  return c;
}

void Context::openIfNeeded() {
  if (renderer) return;
  if (!openSurface) {
    notice("p3d: no drawing surface is available");
    std::exit(1);
  }
  renderer = openSurface(state.width, state.height, requestedSamples);
  if (!renderer) std::exit(1);  // openSurface printed why
  ::width = state.width;
  ::height = state.height;
}

Renderer& Context::gfx() {
  openIfNeeded();
  if (!frameBegun) beginFrame();
  return *renderer;
}

void Context::beginFrame() {
  openIfNeeded();
  state.beginFrame();
  renderer->counters = {};
  renderer->beginFrame(firstFrame, state.backgroundColor);
  firstFrame = false;
  frameBegun = true;
}

void Context::endFrame() {
  if (!frameBegun) beginFrame();  // a frame that drew nothing still exists
  if (state.shape.open)  // State::beginFrame drops it; say so once, not every frame
    warnOnce("beginShape:unended", "beginShape(): no endShape() before the end of the frame; the shape is not drawn");
  renderer->endFrame();
  frameBegun = false;
}

bool Context::save(const std::string& pattern, std::string& error) {
  openIfNeeded();  // reading back needs no frame in progress
  const std::string path = insertFrame(pattern, ::frameCount);
  // A read-back the memory cannot hold (size(16384, 16384) is 1 GB of RGBA) is a message:
  // renderers return false for it (CONTRACTS.md), and a bad_alloc that escapes one anyway
  // is caught here.
  const std::string frame = std::to_string(state.width) + "x" + std::to_string(state.height);
  try {
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".pfm") == 0) {  // floats (tests)
      FloatImage f;
      if (!renderer->readPixelsFloat(f)) {
        error = "cannot write " + path + ": the " + frame + " frame could not be read back as floats";
        return false;
      }
      return writePfm(path, f, error);
    }
    Image img;
    if (!renderer->readPixels(img)) {
      error = "cannot write " + path + ": the " + frame + " frame could not be read back (out of memory?)";
      return false;
    }
    return writePng(path, img, error);
  } catch (const std::bad_alloc&) {
    error = "cannot write " + path + ": out of memory reading the " + frame + " frame back";
    return false;
  }
}

void Context::reset() {
  auto open = openSurface;
  auto millis = millisSource;
  auto name = sketchName;
  *this = Context();
  openSurface = open;
  millisSource = millis;
  sketchName = name;
}

std::string insertFrame(const std::string& pattern, int frame) {
  // PApplet.insertFrame: the span from the first '#' to the last becomes the frame number,
  // zero-padded to the span's length (nf); a lone '#' is left alone ("probably not intended
  // to be the frame number").
  size_t first = pattern.find('#'), last = pattern.rfind('#');
  if (first == std::string::npos || last == first) return pattern;
  std::string num = std::to_string(frame < 0 ? -long(frame) : long(frame));
  size_t digits = last - first + 1;
  if (num.size() < digits) num.insert(0, digits - num.size(), '0');
  if (frame < 0) num.insert(0, "-");
  return pattern.substr(0, first) + num + pattern.substr(last + 1);
}

bool isFramePattern(const std::string& pattern) { return insertFrame(pattern, 0) != pattern; }

}  // namespace p3d
