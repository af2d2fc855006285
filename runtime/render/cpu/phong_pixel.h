// phong_pixel.h - what Phong shading lights at one pixel, from the attributes interpolated
// there: the one place this is decided, for the rasteriser (raster.cpp) and the pixel probe
// (probe.cpp), so the probe's numbers are the picture's.
#pragma once
#include "frame.h"

namespace p3d::cpu {

struct PhongPoint {
  glm::vec3 P, N;                   // eye space; N unit, toward the side that is seen
  shading::MaterialParams material; // the draw's, with k_d and k_a per vertex for beginShape()
};

// v: the draw's attributes at the pixel (P, the normal as interpolated, then for beginShape()
// shapes k_d rgba and k_a). Interpolated unit normals are shorter than 1 inside a triangle and
// vanish where the vertex normals are opposite: then the normal facing the eye stands in (as
// the GLSL does). A back face is lit with -N (two-sided lighting).
inline PhongPoint phongPoint(const DrawState& st, const float* v, bool back) {
  PhongPoint p;
  p.P = glm::vec3(v[0], v[1], v[2]);
  const glm::vec3 raw(v[3], v[4], v[5]);
  const float len = glm::length(raw), plen = glm::length(p.P);
  const glm::vec3 toEye = plen > 0.0f ? -p.P / plen : glm::vec3(0, 0, 1);
  p.N = len > 1e-6f ? raw / len : toEye;
  if (back) p.N = -p.N;
  p.material = st.material;
  if (st.vertexColours) {
    p.material.kd = glm::vec4(v[6], v[7], v[8], v[9]);
    p.material.ka = glm::vec3(v[10], v[11], v[12]);
  }
  return p;
}

}  // namespace p3d::cpu
