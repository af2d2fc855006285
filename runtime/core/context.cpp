#include "context.h"

#include <cstdlib>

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
  pixelBuffer.assign(n, 0xFF000000u);
  if (!renderer->readPixels(img) || img.rgba.size() != n * 4) {
    notice("loadPixels(): cannot read the picture back; pixels[] is black");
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
  renderer->endFrame();
  frameBegun = false;
}

bool Context::save(const std::string& pattern, std::string& error) {
  Image img;
  openIfNeeded();  // reading back needs no frame in progress
  if (frameBegun) flushSorted(), writeModifiedPixels();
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
