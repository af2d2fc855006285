// lights.cpp - lights(), ambientLight, directionalLight, pointLight, spotLight, falloff.
//
// Each light is frozen in eye space with the modelview of the moment it is declared
// (PGraphicsOpenGL.lightPosition / lightNormal); lightFalloff() and lightSpecular() only set
// the values that lights created afterwards copy. All lights are dropped at each frame start.
#include <cmath>
#include <initializer_list>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "api_util.h"
#include "processing.h"

using p3d::ctx;
using p3d::Light;
using p3d::LightKind;

namespace {
// A light's colour: PGraphicsOpenGL.lightAmbient/lightDiffuse keep colorCalc's floats.
glm::vec3 lightRgb(const char* call, float r, float g, float b) {
  p3d::CalcColor c = p3d::api::colorOf(call, r, g, b);
  return {c.r, c.g, c.b};
}

glm::vec4 eyePosition(float x, float y, float z) {
  return ctx().state.modelview * glm::vec4(x, y, z, 1);
}

// d = normalize((M^-1)^T n). A zero (or non-finite) direction stays zero: that light then adds
// no diffuse or specular term, which is what Processing's shader computes for it.
glm::vec3 eyeDirection(const char* call, float nx, float ny, float nz) {
  glm::vec3 d = p3d::normalMatrix(ctx().state.modelview) * glm::vec3(nx, ny, nz);
  float len = glm::length(d);
  if (!(len > 0) || !std::isfinite(len)) {
    p3d::warnOnce(std::string(call) + ":direction",
                  std::string(call) + "(): the direction (" + std::to_string(nx) + ", " +
                      std::to_string(ny) + ", " + std::to_string(nz) +
                      ") has no length; this light gives no diffuse or specular light");
    return glm::vec3(0);
  }
  return d / len;
}

// A NaN or infinite colour, position or direction would light nothing silently (a NaN
// channel clamps to 0: a NaN ambientLight turned the sphere black) or poison the shading:
// the call is ignored with one message, as transform calls are (transform.cpp).
bool finiteLightArgs(const char* call, std::initializer_list<float> v) {
  for (float f : v)
    if (!std::isfinite(f)) {
      std::string a;
      for (float x : v) a += (a.empty() ? "" : ", ") + std::to_string(x);
      p3d::warnOnce(std::string(call) + ":nonfinite",
                    std::string(call) + "(" + a + "): the values must be finite numbers; ignored");
      return false;
    }
  return true;
}

void add(const char* call, Light l) {
  // Finite arguments can still overflow in eye space (a position of 3e38 under a scale).
  const glm::vec4& p = l.position;
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w))) {
    p3d::warnOnce(std::string(call) + ":overflow",
                  std::string(call) + "(): the position is past the float range once transformed; ignored");
    return;
  }
  if (!ctx().state.addLight(l))
    p3d::warnOnce("lights:max", std::string(call) + "(): can only create 8 lights; this one and "
                                    "any further lights in this frame are ignored");
}
}  // namespace

void lights() {
  auto& s = ctx().state;
  s.lights = p3d::LightSet{};
  s.lights.enabled = true;
  s.currentFalloff = {1, 0, 0};
  s.currentLightSpecular = {0, 0, 0};
  // Half of each maximum, read in RGB whatever the colorMode() (PGraphicsOpenGL.lights): 0.5
  // exactly (the docs say 128: processing/processing#410).
  const p3d::ColorMode saved = s.colorMode;
  s.colorMode.mode = RGB;
  ambientLight(saved.x * 0.5f, saved.y * 0.5f, saved.z * 0.5f);
  directionalLight(saved.x * 0.5f, saved.y * 0.5f, saved.z * 0.5f, 0, 0, -1);
  s.colorMode = saved;
}

void noLights() {
  ctx().state.lights.enabled = false;
  ctx().state.lights.count = 0;
}

void ambientLight(float v1, float v2, float v3) { ambientLight(v1, v2, v3, 0, 0, 0); }
void ambientLight(float v1, float v2, float v3, float x, float y, float z) {
  if (!finiteLightArgs("ambientLight", {v1, v2, v3, x, y, z})) return;
  Light l;
  l.kind = LightKind::Ambient;
  l.ambient = lightRgb("ambientLight", v1, v2, v3);
  l.position = eyePosition(x, y, z);  // matters only when the falloff is not constant
  l.falloff = ctx().state.currentFalloff;
  add("ambientLight", l);
}

void directionalLight(float v1, float v2, float v3, float nx, float ny, float nz) {
  if (!finiteLightArgs("directionalLight", {v1, v2, v3, nx, ny, nz})) return;
  Light l;
  l.kind = LightKind::Directional;
  l.diffuse = lightRgb("directionalLight", v1, v2, v3);
  l.specular = ctx().state.currentLightSpecular;
  l.normal = eyeDirection("directionalLight", nx, ny, nz);
  l.position = glm::vec4(0, 0, 0, 0);  // w = 0 marks a directional light
  l.falloff = {1, 0, 0};               // directional lights ignore lightFalloff()
  add("directionalLight", l);
}

void pointLight(float v1, float v2, float v3, float x, float y, float z) {
  if (!finiteLightArgs("pointLight", {v1, v2, v3, x, y, z})) return;
  Light l;
  l.kind = LightKind::Point;
  l.diffuse = lightRgb("pointLight", v1, v2, v3);
  l.specular = ctx().state.currentLightSpecular;
  l.position = eyePosition(x, y, z);
  l.falloff = ctx().state.currentFalloff;
  add("pointLight", l);
}

void spotLight(float v1, float v2, float v3, float x, float y, float z, float nx, float ny, float nz,
               float angle, float concentration) {
  if (!finiteLightArgs("spotLight", {v1, v2, v3, x, y, z, nx, ny, nz, angle, concentration})) return;
  Light l;
  l.kind = LightKind::Spot;
  l.diffuse = lightRgb("spotLight", v1, v2, v3);
  l.specular = ctx().state.currentLightSpecular;
  l.position = eyePosition(x, y, z);
  l.normal = eyeDirection("spotLight", nx, ny, nz);
  l.falloff = ctx().state.currentFalloff;
  l.spotCos = std::fmax(0.0f, std::cos(angle));  // cones of 90 degrees or more: a hemisphere
  l.spotExp = std::isfinite(concentration) ? concentration : 0;
  add("spotLight", l);
}

void lightFalloff(float constant, float linear, float quadratic) {
  glm::vec3 f(constant, linear, quadratic);
  bool finite = std::isfinite(constant) && std::isfinite(linear) && std::isfinite(quadratic);
  // 1 / (c + l d + q d^2) must stay finite and positive for every distance d >= 0.
  if (!finite || constant < 0 || linear < 0 || quadratic < 0 || (constant == 0 && linear == 0 && quadratic == 0)) {
    p3d::warnOnce("lightFalloff:range",
                  "lightFalloff(" + std::to_string(constant) + ", " + std::to_string(linear) + ", " +
                      std::to_string(quadratic) +
                      "): the coefficients must be >= 0 and not all 0; using (1, 0, 0)");
    f = {1, 0, 0};
  }
  ctx().state.currentFalloff = f;
}

void lightSpecular(float gray) { lightSpecular(gray, gray, gray); }
void lightSpecular(float v1, float v2, float v3) {
  if (finiteLightArgs("lightSpecular", {v1, v2, v3})) ctx().state.currentLightSpecular = lightRgb("lightSpecular", v1, v2, v3);
}
