// sphere_auto.cpp - sphereDetailAuto() (an extension, not Processing; docs/speed-vs-error.md).
//
// The detail is chosen per sphere() from the sphere's radius on screen and the shading method
// (core/auto_detail.h holds the error model measured by build/bin/speed-vs-error).
#include <cmath>
#include <string>

#include "../core/auto_detail.h"
#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

void sphereDetailAuto() { sphereDetailAuto(p3d::kAutoDetailDefaultTarget); }

void sphereDetailAuto(float maxError) {
  float t = maxError;
  if (!std::isfinite(t) || t <= 0) {
    p3d::warnOnce("sphereDetailAuto:range", "sphereDetailAuto(" + std::to_string(maxError) +
                                                "): the error must be a positive number of levels; using 0.5");
    t = p3d::kAutoDetailDefaultTarget;
  } else if (t < 0.35f) {
    // Rounding to 8 bits alone gives 0.29 levels RMSE: no tessellation gets under that.
    p3d::warnOnce("sphereDetailAuto:small", "sphereDetailAuto(" + std::to_string(maxError) +
                                                "): 8-bit rounding alone is 0.29 levels RMSE; using 0.35");
    t = 0.35f;
  }
  ctx().state.sphereAutoTarget = t;
}

// The radius in pixels of the outline of sphere(r) drawn now: the eye-space centre C and
// radius R (the largest axis scale of the modelview) seen at focal length f = |P[1][1]| h / 2
// pixels: f R / sqrt(|C|^2 - R^2) under perspective (exact on the view axis), f R under ortho.
namespace p3d {
int sphereAutoDetailFor(float r) {
  const auto& s = ctx().state;
  const glm::mat3 m3(s.modelview);
  const float stretch = std::sqrt(std::fmax(glm::dot(m3[0], m3[0]), std::fmax(glm::dot(m3[1], m3[1]), glm::dot(m3[2], m3[2]))));
  const double R = std::fabs(double(r)) * stretch;
  const double f = std::fabs(double(s.projection[1][1])) * s.height / 2;
  double radiusPx;
  if (s.orthographic) {
    radiusPx = f * R;
  } else {
    const glm::vec3 c(s.modelview[3]);
    const double D2 = double(glm::dot(c, c));
    radiusPx = D2 > R * R ? f * R / std::sqrt(D2 - R * R) : INFINITY;
  }
  bool capped = false;
  const int d = p3d::autoSphereDetail(radiusPx, s.material.shadingMethod, s.sphereAutoTarget,
                                      p3d::highlightSteepness(s.material, s.lights), &capped);
  if (capped)
    p3d::warnOnce("sphereDetailAuto:cap", "sphereDetailAuto(" + std::to_string(s.sphereAutoTarget) +
                                              "): this sphere would need more than " + std::to_string(p3d::kAutoDetailMax) +
                                              " under this shading method; using " + std::to_string(p3d::kAutoDetailMax));
  return d;
}
}  // namespace p3d
