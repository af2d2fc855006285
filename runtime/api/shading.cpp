// shading.cpp - the chapter's reflection models and shading methods (extensions to P3D).
//
// They are material state, like shininess(): captured by each shape at call time.
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#if __has_include("../shading/metals.h")
#include "../shading/metals.h"
#define HAVE_METALS 1
#endif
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

void roughness(float m) { material().roughness = positive("roughness", m, 0.3f); }

void refractiveIndex(float n) { refractiveIndex(n, n, n, 0, 0, 0); }
void refractiveIndex(float n, float k) { refractiveIndex(n, n, n, k, k, k); }
void refractiveIndex(float nr, float ng, float nb, float kr, float kg, float kb) {
  auto& m = material();
  m.iorN = {positive("refractiveIndex", nr, 1.5f), positive("refractiveIndex", ng, 1.5f),
            positive("refractiveIndex", nb, 1.5f)};
  auto k = [](float v) {
    if (std::isfinite(v) && v >= 0) return v;
    p3d::warnOnce("refractiveIndex:k", "refractiveIndex(): the extinction k (" + std::to_string(v) +
                                           ") must be 0 or more; using 0");
    return 0.0f;
  };
  m.iorK = {k(kr), k(kg), k(kb)};
}

void metal(int which) {
#ifdef HAVE_METALS
  if (which < 0 || which >= int(std::size(p3d::brdf::kMetals))) {
    p3d::warnOnce("metal:unknown", "metal(" + std::to_string(which) +
                                       "): unknown metal; use IRON, ALUMINIUM, GOLD, SILVER or COPPER");
    return;
  }
  const auto& mp = p3d::brdf::kMetals[which];
  refractiveIndex(float(mp.n[0]), float(mp.n[1]), float(mp.n[2]), float(mp.k[0]), float(mp.k[1]), float(mp.k[2]));
#endif
}
