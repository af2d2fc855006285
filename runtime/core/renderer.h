// renderer.h - the one interface between the Processing API layer and whatever draws.
//
// The API layer (runtime/api) turns calls such as sphere() into DrawCalls that carry a full
// snapshot of what P3D would have captured at that moment: transform, material, lights.
// A Renderer only draws them; it keeps no Processing state, and it never presents (the
// platform side shows frameView()). The renderers live in runtime/render (GL) and
// runtime/render/cpu; tests use a recording renderer that just stores the calls.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "immediate.h"
#include "mesh.h"
#include "state.h"

namespace p3d {

struct DrawCall {
  const Mesh* mesh = nullptr;        // the fill geometry (the flat-shading copy under flatShading)
  const Mesh* strokeMesh = nullptr;  // the edges, from the shape's own mesh
  glm::mat4 modelview{1};   // object -> eye, including the shape's own scale (radius, box size)
  glm::mat3 normalMatrix{1};
  glm::mat4 projection{1};
  Material material;
  LightSet lights;          // lights.enabled == false: unlit (fill colour as is)
  bool cullBackFaces = false;  // safe only when the eye cannot see the inside (see shapes.cpp)
  // hint(DISABLE_DEPTH_TEST) / hint(DISABLE_DEPTH_MASK) (contract C4): test against the depth
  // buffer (GL_LEQUAL, P3D's) and write it. Both true unless the sketch said otherwise.
  bool depthTest = true, depthWrite = true;
  // beginShape()/line()/point(): geometry for this draw only (mesh, if set, points into its
  // `fill`; strokeMesh is null). Shared so that a recorded DrawCall keeps it alive.
  std::shared_ptr<const ImmediateGeometry> immediate;
};

// RGBA8, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

// RGB as floats (1.0 = level 255), rows top to bottom: the picture before 8-bit rounding,
// where the colour buffers are float (P3D_FLOAT_TARGETS=1, for tests).
struct FloatImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};

// text(): one 8-bit coverage texture holding every rasterised glyph (core/text_layout.cpp).
// `version` changes whenever its texels change, so a renderer knows when to upload it.
struct GlyphAtlas {
  int width = 0, height = 0;
  std::vector<uint8_t> alpha;  // row 0 first (v = 0)
  uint64_t version = 0;
};

// One text() call: a quad per glyph, two triangles each, as x, y, z, u, v per vertex in object
// space. Drawn unlit, in `color` times the atlas coverage, with no depth test (on top).
struct GlyphBatch {
  const GlyphAtlas* atlas = nullptr;
  std::vector<float> vertices;  // 5 floats per vertex, 6 vertices per glyph
  glm::mat4 modelview{1};
  glm::mat4 projection{1};
  glm::vec4 color{1};
};

struct FrameCounters {
  long triangles = 0, drawCalls = 0;
  // Stage times of the frame in ms (the CPU renderer's; 0 from GL), contract C5: the vertex
  // stage (transform, lighting, clipping, binning: in draw()), the raster stage and the
  // resolve (at the flush: wall time on two threads, shared as the threads spent it).
  double vertexMs = 0, rasterMs = 0, resolveMs = 0;
};

// What a window shows at the end of a frame (contract C3). A renderer never presents or
// swaps: the platform side (runtime/main/present.cpp) shows this picture, letterboxed, in
// the window's GL context. Either `rgba` (the CPU renderer) or `framebuffer` (the GL
// renderer) is set; valid until the next call on the renderer.
struct FrameView {
  int width = 0, height = 0;
  const uint8_t* rgba = nullptr;  // the resolved picture, RGBA8, width * 4 bytes a row
  bool topRowFirst = true;        // rgba's row order (false: GL's, the bottom row first)
  unsigned framebuffer = 0;       // a framebuffer of the current GL context holding it
};

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Start of a frame: depth (and stencil) cleared; colour cleared only when `clearColor`.
  virtual void beginFrame(bool clearColor, glm::vec4 color) = 0;
  // background(): clears colour and depth now.
  virtual void clear(glm::vec4 color) = 0;
  virtual void draw(const DrawCall& call) = 0;
  // text(): textured glyph quads (see GlyphBatch).
  virtual void drawGlyphs(const GlyphBatch& batch) = 0;
  // The picture so far, resolved from multisampling.
  virtual bool readPixels(Image& out) = 0;
  // updatePixels() (contract C4): the picture replaced by `image` (w x h, rows top to bottom,
  // alpha 255), each pixel into all its samples; depth untouched. Mid-frame, later draws go
  // on top of it. False where unsupported (the API then says so once).
  virtual bool writePixels(const Image& image) {
    (void)image;
    return false;
  }
  // The same as floats (exact only with float colour buffers); false where unsupported.
  virtual bool readPixelsFloat(FloatImage& out) {
    (void)out;
    return false;
  }
  // End of a frame: the picture resolved and complete (frameView() and readPixels() see it).
  virtual void endFrame() = 0;
  // The picture of the last endFrame(), for the platform side to show (see FrameView).
  virtual FrameView frameView() { return {}; }
  virtual int samples() const = 0;
  virtual std::string description() const = 0;
  FrameCounters counters;  // reset by the runtime at each frame start
};

}  // namespace p3d
