// coordinates.cpp - screenX/Y/Z and modelX/Y/Z (Processing's "Lights, Camera: Coordinates").
//
// PGraphicsOpenGL's arithmetic, term by term: the point through the modelview, then through
// the projection (screen) or the inverse camera (model), divided by w when w is not zero
// (nonZero: |w| >= the float machine epsilon).
#include <cmath>

#include <glm/glm.hpp>

#include "../core/context.h"
#include "processing.h"

using p3d::ctx;

namespace {

constexpr float kFloatEps = 1.1920929e-7f;  // PGL.FLOAT_EPS (2^-23)
bool nonZero(float a) { return kFloatEps <= std::fabs(a); }

// m * (x, y, z, 1), written out in PMatrix3D's order (row r: m_r0 x + m_r1 y + m_r2 z + m_r3).
glm::vec4 apply(const glm::mat4& m, float x, float y, float z, float w) {
  auto row = [&](int r) { return m[0][r] * x + m[1][r] * y + m[2][r] * z + m[3][r] * w; };
  return {row(0), row(1), row(2), row(3)};
}

glm::vec4 eye(float x, float y, float z) { return apply(ctx().state.modelview, x, y, z, 1); }

glm::vec4 clip(float x, float y, float z) {
  glm::vec4 a = eye(x, y, z);
  return apply(ctx().state.projection, a.x, a.y, a.z, a.w);
}

glm::vec4 model(float x, float y, float z) {
  glm::vec4 a = eye(x, y, z);
  return apply(glm::inverse(ctx().state.camera), a.x, a.y, a.z, a.w);
}

float divide(float v, float w) { return nonZero(w) ? v / w : v; }

}  // namespace

float screenX(float x, float y) { return screenX(x, y, 0); }
float screenY(float x, float y) { return screenY(x, y, 0); }

float screenX(float x, float y, float z) {
  glm::vec4 o = clip(x, y, z);
  return float(ctx().state.width) * (1 + divide(o.x, o.w)) / 2.0f;
}

float screenY(float x, float y, float z) {
  glm::vec4 o = clip(x, y, z);
  const float h = float(ctx().state.height);
  float sy = h * (1 + divide(o.y, o.w)) / 2.0f;
  return h - sy;  // Processing's y axis points down
}

float screenZ(float x, float y, float z) {
  glm::vec4 o = clip(x, y, z);
  return (divide(o.z, o.w) + 1) / 2.0f;
}

float modelX(float x, float y, float z) { glm::vec4 o = model(x, y, z); return divide(o.x, o.w); }
float modelY(float x, float y, float z) { glm::vec4 o = model(x, y, z); return divide(o.y, o.w); }
float modelZ(float x, float y, float z) { glm::vec4 o = model(x, y, z); return divide(o.z, o.w); }
