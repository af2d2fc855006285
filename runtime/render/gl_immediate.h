// gl_immediate.h - draws the DrawCalls of beginShape()/endShape(), line() and point().
//
// Their geometry exists for one draw only, so it is not cached by key like sphere() meshes:
// each draw of a frame gets buffers of its own from a pool (llvmpipe runs fragment work late,
// at flush, so a buffer rewritten between two draws of one frame would feed both draws its last
// contents). The pool is reused from the next frame on, after the previous one has finished.
#pragma once
#include <glad/gl.h>

#include <vector>

#include "../core/renderer.h"
#include "shader_cache.h"

namespace p3d {

class ImmediateDrawer {
 public:
  ~ImmediateDrawer();
  void beginFrame() { next_ = 0; }
  // Fill (lit or not, with per-vertex colours), then outlines and lines, then points.
  void draw(const DrawCall& dc, ShaderCache& shaders, FrameCounters& counters, int width, int height);

 private:
  struct Slot {
    GLuint vao = 0, vbo = 0, ibo = 0;
  };
  Slot& take();
  void drawFill(const DrawCall& dc, ShaderCache& shaders, FrameCounters& counters);
  void drawLines(const DrawCall& dc, const Program& prog, FrameCounters& counters);
  void drawPoints(const DrawCall& dc, const Program& prog, FrameCounters& counters);
  std::vector<Slot> pool_;
  size_t next_ = 0;
};

}  // namespace p3d
