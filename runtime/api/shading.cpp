// shading.cpp - the chapter's reflection models and shading methods (extensions to P3D).
//
// They are material state, like shininess(): captured by each shape at call time.
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "../shading/metals.h"
#include "processing.h"

using p3d::ctx;

namespace {
p3d::Material& material() { return ctx().state.material; }

// A positive, finite value, or the fallback with one message naming the call.
float positive(const char* call, float v, float fallback) {
  if (std::isfinite(v) && v > 0) return v;
  p3d::warnOnce(std::string(call) + ":range", std::string(call) + "(" + std::to_string(v) +
                                                  "): the value must be a positive number; using " +
                                                  std::to_string(fallback));
  return fallback;
}
}  // namespace

void specularModel(int model) {
  if (model < PROCESSING_SPECULAR || model > COOK_TORRANCE) {
    p3d::warnOnce("specularModel:unknown", "specularModel(" + std::to_string(model) +
                                               "): unknown model; keeping the current one (use PROCESSING_SPECULAR, "
                                               "PHONG_SPECULAR, BLINN_SPECULAR, BLINN_GAUSSIAN, "
                                               "BLINN_TROWBRIDGE_REITZ or COOK_TORRANCE)");
    return;
  }
  material().specularModel = p3d::SpecularModel(model);
}

void shadingMethod(int method) {
  if (method < FLAT_SHADING || method > PHONG_SHADING) {
    p3d::warnOnce("shadingMethod:unknown", "shadingMethod(" + std::to_string(method) +
                                               "): unknown method; keeping the current one (use FLAT_SHADING, "
                                               "GOURAUD_SHADING or PHONG_SHADING)");
    return;
  }
  material().shadingMethod = p3d::ShadingMethod(method);
}

void roughness(float m) {
  // m outside [0.001, 1000] changes nothing visible but overflows m^2 in float.
  float r = positive("roughness", m, 0.3f);
  float c = r < 1e-3f ? 1e-3f : (r > 1e3f ? 1e3f : r);
  if (c != r)
    p3d::warnOnce("roughness:clamp", "roughness(" + std::to_string(m) + "): roughness must be 0.001..1000; using " +
                                         std::to_string(c));
  material().roughness = c;
}

void refractiveIndex(float n) { refractiveIndex(n, n, n, 0, 0, 0); }
void refractiveIndex(float n, float k) { refractiveIndex(n, n, n, k, k, k); }
void refractiveIndex(float nr, float ng, float nb, float kr, float kg, float kb) {
  // Real materials have n and k well under 100; above 1e4 the shader's float squares would
  // overflow, and the reflectance is already 1 to 4 digits.
  constexpr float kMaxIndex = 1e4f;
  auto n = [&](float v) {
    float p = positive("refractiveIndex", v, 1.5f);
    if (p <= kMaxIndex) return p;
    p3d::warnOnce("refractiveIndex:max", "refractiveIndex(" + std::to_string(v) + "): using " + std::to_string(kMaxIndex));
    return kMaxIndex;
  };
  auto& m = material();
  m.iorN = {n(nr), n(ng), n(nb)};
  auto k = [&](float v) {
    if (std::isfinite(v) && v >= 0 && v <= kMaxIndex) return v;
    float use = (std::isfinite(v) && v > kMaxIndex) ? kMaxIndex : 0.0f;
    p3d::warnOnce("refractiveIndex:k", "refractiveIndex(): the extinction k (" + std::to_string(v) +
                                           ") must be 0.." + std::to_string(kMaxIndex) + "; using " + std::to_string(use));
    return use;
  };
  m.iorK = {k(kr), k(kg), k(kb)};
}

void metal(int which) {
  if (which < 0 || which >= int(std::size(p3d::brdf::kMetals))) {
    p3d::warnOnce("metal:unknown", "metal(" + std::to_string(which) +
                                       "): unknown metal; use IRON, ALUMINIUM, GOLD, SILVER or COPPER");
    return;
  }
  const auto& mp = p3d::brdf::kMetals[which];
  refractiveIndex(float(mp.n[0]), float(mp.n[1]), float(mp.n[2]), float(mp.k[0]), float(mp.k[1]), float(mp.k[2]));
}
