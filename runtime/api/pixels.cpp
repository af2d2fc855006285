// pixels.cpp - loadPixels(), pixels[], updatePixels(), get(), set() (Processing's "Image:
// Pixels" on the main canvas), over Context's pixel buffer (core/context.h).
//
// As PGraphicsOpenGL: loadPixels() reads the picture (once until something is drawn);
// updatePixels() puts pixels[] back; get() and set() load the pixels themselves, and what
// set() changes reaches the canvas before the next drawing (or the end of the frame).
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

static_assert(sizeof(color) == sizeof(uint32_t), "pixels[] views the buffer of 32-bit ARGB values as colors");

PixelArray pixels;

color& PixelArray::outside(int i) {
  if (!data_)
    p3d::warnOnce("pixels:unloaded", "pixels[" + std::to_string(i) +
                                         "]: call loadPixels() before using pixels[]; this access reads 0 and writes nothing");
  else
    p3d::warnOnce("pixels:range", "pixels[" + std::to_string(i) + "]: the index must be 0.." + std::to_string(length - 1) +
                                      " (pixels.length is width * height); this access reads 0 and writes nothing");
  spare_ = color();
  return spare_;
}

namespace {
void attach() {
  auto& buf = ctx().pixelBuffer;
  pixels.attach(reinterpret_cast<color*>(buf.data()), int(buf.size()));
}
bool inside(int x, int y) { return x >= 0 && y >= 0 && x < ctx().state.width && y < ctx().state.height; }
}  // namespace

void loadPixels() {
  ctx().loadPixels();
  attach();
}

void updatePixels() {
  auto& c = ctx();
  if (!pixels.data() || c.pixelBuffer.empty()) {
    p3d::warnOnce("updatePixels:unloaded", "updatePixels(): call loadPixels() first; nothing changed");
    return;
  }
  c.gfx();  // a frame to write into
  c.pixelsModified = true;
  c.writeModifiedPixels();
  c.pixelsLoaded = true;  // the canvas now holds exactly pixels[]
}

color get(int x, int y) {
  if (!inside(x, y)) return color();  // PImage.get: 0 outside
  loadPixels();
  return color(ctx().pixelBuffer[size_t(y) * size_t(ctx().state.width) + size_t(x)]);
}

void set(int x, int y, color c) {
  if (!inside(x, y)) return;  // PImage.set: ignored outside
  loadPixels();
  // The main canvas is opaque (its format is RGB): PImage.set stores 0xFF000000 | c.
  ctx().pixelBuffer[size_t(y) * size_t(ctx().state.width) + size_t(x)] = 0xFF000000u | c.value;
  ctx().pixelsModified = true;
}
