// phong_pixel.h - the normal Phong shading lights a pixel with, from the one interpolated
// there: the one place this is decided, for the rasteriser (pixel_colour.h) and the pixel
// probe (probe.cpp), so the probe's numbers are the picture's.
#pragma once
#include <glm/glm.hpp>

namespace p3d::cpu {

// P and raw: the eye-space point and normal interpolated at the pixel. Interpolated unit
// normals are shorter than 1 inside a triangle and vanish where the vertex normals are
// opposite: then the normal facing the eye stands in (as the GLSL does). A back face is lit
// with -N (two-sided lighting). (Values in, a value out, which the compiler inlines: a
// version that passed the material through measured 20 % to 70 % more raster time on
// fig13_03_phong, at load 3 to 6.)
inline glm::vec3 phongNormal(glm::vec3 P, glm::vec3 raw, bool back) {
  const float len = glm::length(raw), plen = glm::length(P);
  const glm::vec3 toEye = plen > 0.0f ? -P / plen : glm::vec3(0, 0, 1);
  const glm::vec3 N = len > 1e-6f ? raw / len : toEye;
  return back ? -N : N;
}

}  // namespace p3d::cpu
