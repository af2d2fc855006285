#include "context.h"

#include <cstdlib>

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
  renderer->endFrame();
  frameBegun = false;
}

bool Context::save(const std::string& pattern, std::string& error) {
  Image img;
  openIfNeeded();  // reading back needs no frame in progress
  const std::string path = insertFrame(pattern, ::frameCount);
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".pfm") == 0) {  // floats (tests)
    FloatImage f;
    if (!renderer->readPixelsFloat(f)) {
      error = "cannot read the frame back as floats";
      return false;
    }
    return writePfm(path, f, error);
  }
  if (!renderer->readPixels(img)) {
    error = "cannot read the frame back";
    return false;
  }
  return writePng(path, img, error);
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
  size_t first = pattern.find('#');
  if (first == std::string::npos) return pattern;
  size_t last = pattern.find_first_not_of('#', first);
  if (last == std::string::npos) last = pattern.size();
  std::string num = std::to_string(frame);
  size_t digits = last - first;
  if (num.size() < digits) num.insert(0, digits - num.size(), '0');
  return pattern.substr(0, first) + num + pattern.substr(last);
}

}  // namespace p3d
