#include "context.h"

#include <cstdlib>
#include <new>

#include "depth_sort.h"
#include "message.h"
#include "png_io.h"

extern int width, height, frameCount;  // processing.h globals (defined in api/environment.cpp)
extern float frameRate;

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
  flushSorted();
  writeModifiedPixels();  // set() before this drawing comes first
  pixelsLoaded = false;   // the drawing changes the picture
  return *renderer;
}

void Context::draw(const DrawCall& dc) {
  if (!state.depthSort) {
    gfx().draw(dc);
    return;
  }
  openIfNeeded();
  if (!frameBegun) beginFrame();
  writeModifiedPixels();
  pixelsLoaded = false;
  // A draw whose uniforms differ (another material, lights, projection) closes the batch, as
  // P3D flushes on such changes.
  if (sortBatch && !sameUniforms(sortCall, dc)) flushSorted();
  if (!sortBatch) {
    sortBatch = std::make_shared<ImmediateGeometry>();
    sortCall = dc;
    sortCall.modelview = glm::mat4(1);
    sortCall.normalMatrix = glm::mat3(1);
    sortCall.cullBackFaces = false;  // the batch holds open shapes too
    sortCall.strokeMesh = nullptr;
    sortCall.material.fill = glm::vec4(0);
    sortCall.material.ambient = glm::vec3(0);
  }
  if (dc.immediate) appendEyeSpace(*sortBatch, *dc.immediate, dc.material.hasFill && dc.mesh, dc.modelview, dc.normalMatrix);
  else appendMeshEyeSpace(*sortBatch, dc);
  // The largest fill and ambient: what the shader's light terms are chosen by (vertex_shapes.cpp).
  sortCall.material.fill = glm::max(sortCall.material.fill, dc.material.hasFill ? dc.material.fill : glm::vec4(0));
  sortCall.material.ambient = glm::max(sortCall.material.ambient, dc.material.hasFill ? dc.material.ambient : glm::vec3(0));
}

void Context::flushSorted() {
  if (!sortBatch) return;
  std::shared_ptr<ImmediateGeometry> g = std::move(sortBatch);
  sortBatch.reset();
  depthSortTriangles(g->fill, sortCall.projection);
  DrawCall dc = sortCall;
  dc.material.hasFill = !g->fill.triangles.empty();
  dc.material.hasStroke = g->segmentCount() > 0 || g->pointCount() > 0;
  dc.mesh = dc.material.hasFill ? &g->fill : nullptr;
  dc.immediate = std::move(g);
  if (dc.material.hasFill || dc.material.hasStroke) renderer->draw(dc);
}

void Context::loadPixels() {
  openIfNeeded();
  if (!frameBegun) beginFrame();
  flushSorted();
  if (pixelsLoaded) return;
  Image img;
  const size_t n = size_t(state.width) * size_t(state.height);
  bool read = false;
  try {  // (a huge canvas may not fit twice in memory: a message, as Context::save gives)
    pixelBuffer.assign(n, 0xFF000000u);
    read = renderer->readPixels(img) && img.rgba.size() == n * 4;
  } catch (const std::bad_alloc&) {
    pixelBuffer.clear();
  }
  if (!read) {
    warnOnce("loadPixels:read", "loadPixels(): the " + std::to_string(state.width) + "x" + std::to_string(state.height) +
                                    " picture could not be read back (out of memory?); pixels[] is " +
                                    (pixelBuffer.empty() ? "empty" : "black"));
  } else {
    for (size_t i = 0; i < n; i++) {
      const uint8_t* p = &img.rgba[4 * i];
      pixelBuffer[i] = (uint32_t(p[3]) << 24) | (uint32_t(p[0]) << 16) | (uint32_t(p[1]) << 8) | p[2];
    }
  }
  pixelsLoaded = true;
}

void Context::writeModifiedPixels() {
  if (!pixelsModified) return;
  pixelsModified = false;
  Image img;
  img.width = state.width;
  img.height = state.height;
  const size_t n = size_t(img.width) * size_t(img.height);
  if (pixelBuffer.size() != n) return;
  img.rgba.resize(n * 4);
  for (size_t i = 0; i < n; i++) {
    const uint32_t c = pixelBuffer[i];
    uint8_t* p = &img.rgba[4 * i];
    // The main canvas is opaque (PImage.set and PGraphics's RGB format): alpha is 255.
    p[0] = uint8_t(c >> 16), p[1] = uint8_t(c >> 8), p[2] = uint8_t(c), p[3] = 255;
  }
  if (!renderer->writePixels(img))
    warnOnce("updatePixels:renderer", "updatePixels(): " + renderer->description() +
                                          " cannot take pixels; the picture is unchanged");
}

void Context::beginFrame() {
  openIfNeeded();
  ::frameRate = float(1.0 / frameTimeAvg);
  pixelsLoaded = false;
  state.beginFrame();
  renderer->counters = {};
  renderer->beginFrame(firstFrame, state.backgroundColor);
  firstFrame = false;
  frameBegun = true;
}

void Context::endFrame() {
  if (!frameBegun) beginFrame();  // a frame that drew nothing still exists
  flushSorted();
  writeModifiedPixels();
  if (state.shape.open)  // State::beginFrame drops it; say so once, not every frame
    warnOnce("beginShape:unended", "beginShape(): no endShape() before the end of the frame; the shape is not drawn");
  renderer->endFrame();
  frameBegun = false;
}

bool Context::save(const std::string& pattern, std::string& error) {
  openIfNeeded();  // reading back needs no frame in progress
  if (frameBegun) flushSorted(), writeModifiedPixels();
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
