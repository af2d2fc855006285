// material.cpp - ambient, specular, emissive, shininess (captured by each shape at call time).
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;
using p3d::quantize8;

namespace {
glm::vec3 rgb8(float r, float g, float b) { return {quantize8(r), quantize8(g), quantize8(b)}; }
}  // namespace

void ambient(float gray) { ambient(gray, gray, gray); }
void ambient(float r, float g, float b) {
  auto& m = ctx().state.material;
  m.ambient = rgb8(r, g, b);
  m.setAmbient = true;  // from now on fill() no longer changes the ambient colour
}

void specular(float gray) { specular(gray, gray, gray); }
void specular(float r, float g, float b) { ctx().state.material.specular = rgb8(r, g, b); }

void emissive(float gray) { emissive(gray, gray, gray); }
void emissive(float r, float g, float b) { ctx().state.material.emissive = rgb8(r, g, b); }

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
