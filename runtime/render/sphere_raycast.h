// sphere_raycast.h - the fast path for sphere(): a ray caster that gives the mesh path's pixels.
//
// Instead of sending a sphere's ~U*V*2 triangles through the rasteriser (llvmpipe: ~1 us each),
// it runs the mesh path's own vertex shader over the mesh's vertices once (transform
// feedback: each vertex's lit colour and window position) and draws a few dozen triangles
// around the sphere's outline (core/silhouette.h) whose fragment shader finds, for each pixel,
// the facets of the projected mesh that cover its samples and interpolates them as the
// rasteriser does (shaders/p3d_raycast.frag has the math). Two variants: one that walks every
// sample to its facet and decides coverage itself (the ring along the rim, or everywhere when
// facets are small and the colour bends sharply), and a loop-free one for the rest.
// It takes a draw only where that is exact: a sphere whose hidden back faces are culled anyway
// (eye outside, opaque fill, nothing clipped by the near plane, no mirroring), no stroke,
// Gouraud or Phong shading or no lights, a perspective or orthographic projection of
// Processing's form, a GL with ARB_sample_shading.
// P3D_FAST=0 turns it off (every sphere goes through the mesh path, the reference);
// P3D_FAST=1 ray-casts every sphere it can (the tests); unset: only where it is faster (Auto).
// P3D_FAST=cpu: it draws nothing, but its vertex pass feeds the CPU rasteriser (cpu_raster.h).
#pragma once
#include <glad/gl.h>

#include <memory>
#include <string>
#include <vector>

#include "../core/renderer.h"
#include "cpu_raster.h"

namespace p3d {

class SphereRaycaster {
 public:
  enum class Mode { Off, Auto, Always, VertexPassOnly };
  explicit SphereRaycaster(Mode mode);
  ~SphereRaycaster();
  // Reads the sample positions of the bound framebuffer; `samples` its sample count.
  void init(int width, int height, int samples);
  // True when it drew the call (false: the caller draws the mesh).
  bool draw(const DrawCall& dc, FrameCounters& counters);
  void beginFrame() { drawInFrame_ = 0, proxyInFrame_ = 0; }
  bool enabled() const { return mode_ != Mode::Off; }
  static Mode modeFromEnvironment();  // P3D_FAST: "0" Off, "1" Always, "cpu" VertexPassOnly, else Auto
  // The mesh path's own vertex shader over a sphere's vertices, read back (for cpu_raster.h
  // with P3D_VERTEX_PASS=gl: the reference the C++ pass, cpu_vertex.h, is tested against):
  // per vertex its lit colour and window position; only vertices `ids` (in that order), or all.
  // False where the call is not a sphere.
  bool vertexPass(const DrawCall& dc, std::vector<PassVertex>& out, const std::vector<uint32_t>* ids = nullptr);
  // The framebuffer's sample positions (init), `samples` (x, y) pairs within the pixel.
  const float* samplePositions() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Mode mode_;
  int drawInFrame_ = 0;  // Gouraud spheres ray-cast this frame (their colour buffers)
  int proxyInFrame_ = 0;   // spheres ray-cast this frame (their proxy buffers)
};

}  // namespace p3d
