// auto_detail.cpp - see auto_detail.h.
#include "auto_detail.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace p3d {

namespace {

// RMSE inside the silhouette ~ A (pi / d)^p in 8-bit levels (the tessellation's part), fitted
// to build/bin/speed-vs-error's sweep of the chapter scenes (docs/speed-vs-error.md):
// A (pi/d)^-p measured in the asymptotic range was 60..210 for flat shading (p = 1; it needs
// more than 256 for half a level in every chapter scene, so the cap decides), 85..150 for Phong
// shading (p = 2; 300 for the Blinn model's terminator step at shininess 1, not modelled),
// 145..210 for Gouraud without a sharp highlight and ~2,800 (shininess 250) to ~6,000 (Phong's
// R.V at shininess 250) with one (p = 2), which 3 * steepness covers.
struct ErrorModel {
  double a, p;
};
ErrorModel errorModel(ShadingMethod m, double steepness) {
  switch (m) {
    case ShadingMethod::Flat: return {160.0, 1.0};
    case ShadingMethod::Gouraud: return {240.0 * std::max(1.0, 3.0 * steepness), 2.0};
    case ShadingMethod::Phong: return {160.0, 2.0};
  }
  return {160.0, 1.0};
}
constexpr double kRoundingRmse = 0.28867513;  // 1 / sqrt(12)
constexpr double kMaxSagittaPx = 0.5;

int gLastAuto = 0;

}  // namespace

int autoSphereDetail(double radiusPx, ShadingMethod method, double target, double steepness, bool* capped) {
  if (capped) *capped = false;
  const ErrorModel e = errorModel(method, std::isfinite(steepness) && steepness > 0 ? steepness : 0);
  // The tessellation's share of the target (the rounding error adds in quadrature).
  const double t = target > 0.35 ? target : (target > 0 ? 0.35 : kAutoDetailDefaultTarget);  // NaN: default
  const double shareSq = t * t - kRoundingRmse * kRoundingRmse;
  const double share = std::sqrt(std::max(shareSq, 1e-4));
  double d = M_PI * std::pow(e.a / share, 1.0 / e.p);
  // Silhouette: 1 - cos(pi/d) <= s / r  <=>  d >= pi / acos(1 - s / r).
  if (std::isinf(radiusPx))
    d = kAutoDetailMax;  // the eye inside the sphere: as fine as allowed
  else if (radiusPx > kMaxSagittaPx)  // NaN (no size known): the shading rule alone
    d = std::max(d, M_PI / std::acos(1 - kMaxSagittaPx / radiusPx));
  if (!(d <= kAutoDetailMax)) {  // NaN too
    if (capped) *capped = true;
    return kAutoDetailMax;
  }
  return std::max(3, int(std::ceil(d - 1e-9)));
}

double highlightSteepness(const Material& m, const LightSet& lights) {
  float light = 0;
  for (int i = 0; lights.enabled && i < lights.count; i++) {
    const glm::vec3& c = lights.light[size_t(i)].specular;
    light = std::max(light, std::max(c.r, std::max(c.g, c.b)));
  }
  double peak = double(light) * std::max(m.specular.r, std::max(m.specular.g, m.specular.b));
  if (!(peak > 0)) return 0;
  const double shine = std::max(0.0f, m.shininess), r2 = double(m.roughness) * m.roughness;
  double nEff = 0;
  switch (m.specularModel) {
    case SpecularModel::Processing:
    case SpecularModel::Blinn: nEff = shine; break;
    case SpecularModel::Phong: nEff = 4 * shine; break;
    case SpecularModel::CookTorrance: {
      // F0 of the (per-channel) complex index, the largest channel.
      double f0 = 0;
      for (int c = 0; c < 3; c++) {
        const double n = m.iorN[c], k = m.iorK[c];
        f0 = std::max(f0, ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k));
      }
      peak *= f0 / (4 * r2);  // roughness >= 0.001 (roughness() clamps)
      nEff = 2 / r2;
      break;
    }
    default: nEff = 2 / r2; break;
  }
  return peak * std::sqrt(nEff);
}

int lastAutoSphereDetail() { return gLastAuto; }
void setLastAutoSphereDetail(int d) { gLastAuto = d; }

}  // namespace p3d
