// sphere_raycast.h - the fast path for sphere(): a ray caster that gives the mesh path's pixels.
//
// Instead of sending a sphere's ~U*V*2 triangles through the rasteriser (llvmpipe: ~1 us each),
// it lights the mesh's vertices in one transform-feedback pass (the mesh path's own vertex
// shader) and draws one screen rectangle whose fragment shader finds, per MSAA sample, the
// facet of the exact tessellated mesh the sample's ray enters, and interpolates that facet as
// the rasteriser does (see shaders/p3d_raycast.frag for the math). It takes a draw only where
// that is exact: a sphere whose hidden back faces are culled anyway (eye outside, opaque
// fill, nothing clipped by the near plane, no mirroring), no stroke, Gouraud or Phong shading
// or no lights, a perspective or orthographic projection of Processing's form.
// P3D_FAST=0 turns it off (every sphere goes through the mesh path, the reference);
// P3D_FAST=1 ray-casts every sphere it can (the tests); unset: only where it is faster (Auto).
#pragma once
#include <glad/gl.h>

#include <memory>
#include <string>

#include "../core/renderer.h"

namespace p3d {

class SphereRaycaster {
 public:
  enum class Mode { Off, Auto, Always };
  explicit SphereRaycaster(Mode mode);
  ~SphereRaycaster();
  // Reads the sample positions of the bound framebuffer; `samples` its sample count.
  void init(int width, int height, int samples);
  // True when it drew the call (false: the caller draws the mesh).
  bool draw(const DrawCall& dc, FrameCounters& counters);
  void beginFrame() { drawInFrame_ = 0; }
  bool enabled() const { return mode_ != Mode::Off; }
  static Mode modeFromEnvironment();  // P3D_FAST: "0" Off, "1" Always, else Auto

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Mode mode_;
  int drawInFrame_ = 0;
};

}  // namespace p3d
