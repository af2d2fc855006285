// gl_immediate.h - draws the DrawCalls of beginShape()/endShape(), line() and point().
//
// Their geometry exists for one draw only, so it is not cached by key like sphere() meshes.
// As P3D does (its FLUSH_WHEN_FULL mode), consecutive shapes are batched: their vertices are
// moved to eye space on the CPU and collected while the shader and its uniforms (material,
// lights, projection) stay the same, then drawn in one go (fills, then lines, then points, as
// PGraphicsOpenGL.flush) when something else needs the framebuffer. One draw call per shape
// costs llvmpipe ~40 us of setup, which 1,000 quads a frame would spend 20 times over.
// Each flush gets buffers of its own from a pool (llvmpipe runs fragment work late, at flush,
// so a buffer rewritten between two draws of one frame would feed both its last contents);
// the pool is reused from the next frame on.
#pragma once
#include <glad/gl.h>

#include <memory>
#include <string>
#include <vector>

#include "../core/renderer.h"
#include "shader_cache.h"

namespace p3d {

// hint(DISABLE_DEPTH_TEST) / hint(DISABLE_DEPTH_MASK): a draw's depth test and depth writes
// (DrawCall::depthTest, depthWrite), put back to P3D's defaults (test on, writes on) when it
// is done, so that clears and the next draw start from them.
class DepthState {
 public:
  explicit DepthState(const DrawCall& dc) : changed_(!dc.depthTest || !dc.depthWrite) {
    if (!dc.depthTest) glDisable(GL_DEPTH_TEST);
    if (!dc.depthWrite) glDepthMask(GL_FALSE);
  }
  ~DepthState() {
    if (!changed_) return;
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
  }
  DepthState(const DepthState&) = delete;
  DepthState& operator=(const DepthState&) = delete;

 private:
  bool changed_;
};

class ImmediateDrawer {
 public:
  ~ImmediateDrawer();
  void init(ShaderCache& shaders, FrameCounters& counters, int width, int height);
  // Adds a shape to the batch (drawing the batch first if the shape cannot join it).
  void add(const DrawCall& dc);
  // Draws what is batched. Called before anything else touches the framebuffer.
  void flush();
  // Start of a frame: the pool's buffers are free again.
  void beginFrame() {
    flush();
    next_ = 0;
  }

 private:
  struct Slot {
    GLuint vao = 0, vbo = 0, ibo = 0;
  };
  Slot& take();
  bool joins(const DrawCall& dc, const std::string& key) const;
  void drawNow(const DrawCall& dc);  // with dc's own modelview and geometry
  void drawFill(const DrawCall& dc);
  void drawLines(const DrawCall& dc);
  void drawPoints(const DrawCall& dc);

  ShaderCache* shaders_ = nullptr;
  FrameCounters* counters_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<Slot> pool_;
  size_t next_ = 0;
  // The batch: geometry in eye space, drawn with the first shape's state and identity matrices.
  std::shared_ptr<ImmediateGeometry> batch_;
  DrawCall batchCall_;
  std::string batchKey_;
};

}  // namespace p3d
