// vertex_math.h - the vertex stage's arithmetic as the GL shaders run it on llvmpipe (transform,
// snapping, clip codes), shared by geometry.cpp (fills) and lines.cpp (strokes, points, text).
//
// Float throughout, as the shaders. The CPU renderer is built with -ffp-contract=off: a product
// and a sum stay two roundings (no fused multiply-add), as llvmpipe runs the GLSL, so that window
// positions, and with them the snapped corners coverage is decided from, are GL's bit for bit.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "../../core/renderer.h"
#include "frame.h"

namespace p3d::cpu::vmath {

using glm::vec2;
using glm::vec3;
using glm::vec4;

// The shaders' matrix times vector as llvmpipe evaluates it: column by column, left to right.
// For `modelview * vec4(position, 1.0)` the product by 1 is dropped.
inline vec4 transformPoint(const glm::mat4& m, float x, float y, float z) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * x + m[1][i] * y + m[2][i] * z + m[3][i];
  return r;
}
inline vec4 transform(const glm::mat4& m, vec4 v) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z + m[3][i] * v.w;
  return r;
}
inline vec3 transform(const glm::mat3& m, const float* v) {
  vec3 r;
  for (int i = 0; i < 3; i++) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
  return r;
}
// gl_Position = projection * (modelview * vec4(position, 1.0)).
inline vec4 toClip(const DrawCall& dc, const float* p, vec3* eye = nullptr) {
  const vec4 e = transformPoint(dc.modelview, p[0], p[1], p[2]);
  if (eye) *eye = vec3(e);
  return transform(dc.projection, e);
}

// Snapped to 1/256 pixel as llvmpipe's setup does: the float product, rounded to nearest even
// (the float trick, inline, where |v * 256| < 2^22).
inline int32_t snap(float v) {
  const float t = v * float(kSubpixel);
  if (std::fabs(t) < 4194304.0f) return int32_t((t + 12582912.0f) - 12582912.0f);
  return int32_t(std::lrint(std::clamp(t, -1e9f, 1e9f)));
}

// Which clip planes a vertex is outside of: near (z < -w), far (z > w), and the guard band
// beyond the window's edges (there a triangle is cut, so window positions stay small enough
// for the rasteriser's integers). Not finite: outside everything (the triangle is dropped).
enum : uint8_t { kNear = 1, kFar = 2, kLeft = 4, kRight = 8, kBottom = 16, kTop = 32, kAll = 63 };
inline uint8_t outcode(vec4 c, float gx, float gy) {
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))) return kAll;
  uint8_t o = 0;
  if (c.z < -c.w) o |= kNear;
  if (c.z > c.w) o |= kFar;
  if (c.x < -gx * c.w) o |= kLeft;
  if (c.x > gx * c.w) o |= kRight;
  if (c.y < -gy * c.w) o |= kBottom;
  if (c.y > gy * c.w) o |= kTop;
  return o;
}
inline float planeDistance(int plane, vec4 c, float gx, float gy) {
  switch (plane) {
    case 0: return c.z + c.w;
    case 1: return c.w - c.z;
    case 2: return c.x + gx * c.w;
    case 3: return gx * c.w - c.x;
    case 4: return c.y + gy * c.w;
    default: return gy * c.w - c.y;
  }
}

// p3d_light.vert's normal: the transformed normal made unit, or where the modelview flattened
// it to nothing the direction toward the eye.
inline vec3 unitNormal(vec3 n, vec3 eye) {
  const float len = glm::length(n), elen = glm::length(eye);
  const vec3 toEye = elen > 0.0f ? -eye / elen : vec3(0, 0, 1);
  return len > 0.0f ? n / len : toEye;
}

inline bool translucent(const std::vector<float>& rgba) {
  for (size_t i = 3; i < rgba.size(); i += 4)
    if (!(rgba[i] >= 1.0f)) return true;
  return false;
}

}  // namespace p3d::cpu::vmath
