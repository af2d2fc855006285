// material.cpp - ambient, specular, emissive, shininess (captured by each shape at call time).
//
// Colours in the current colorMode(), kept as 8 bits a channel as P3D keeps its int
// ambientColor, specularColor and emissiveColor.
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "api_util.h"
#include "processing.h"

using p3d::ctx;
using p3d::api::colorOf;

namespace {
glm::vec3 rgb8(const p3d::CalcColor& c) { return {c.r8(), c.g8(), c.b8()}; }
void setAmbient(const p3d::CalcColor& c) {
  auto& m = ctx().state.material;
  m.ambient = rgb8(c);
  m.setAmbient = true;  // from now on fill() no longer changes the ambient colour
}
}  // namespace

void ambient(GrayOrColor v) { setAmbient(colorOf("ambient", v)); }
void ambient(float v1, float v2, float v3) { setAmbient(colorOf("ambient", v1, v2, v3)); }

void specular(GrayOrColor v) { ctx().state.material.specular = rgb8(colorOf("specular", v)); }
void specular(float v1, float v2, float v3) { ctx().state.material.specular = rgb8(colorOf("specular", v1, v2, v3)); }

void emissive(GrayOrColor v) { ctx().state.material.emissive = rgb8(colorOf("emissive", v)); }
void emissive(float v1, float v2, float v3) { ctx().state.material.emissive = rgb8(colorOf("emissive", v1, v2, v3)); }

void shininess(float shine) {
  // GLSL pow(x, y) is undefined for y < 0 at x = 0 and overflows for x < 1; NaN poisons every
  // pixel. Processing passes the value straight to the shader; we keep [0, 1e6].
  constexpr float kMaxShine = 1e6f;
  float s = shine;
  if (std::isnan(s)) s = 1;
  if (s < 0) s = 0;
  if (s > kMaxShine) s = kMaxShine;
  if (s != shine)
    p3d::warnOnce("shininess:range", "shininess(" + std::to_string(shine) +
                                         "): shininess must be 0.." + std::to_string(int(kMaxShine)) +
                                         "; using " + std::to_string(s));
  ctx().state.material.shininess = s;
}
