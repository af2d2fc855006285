// silhouette.cpp - see silhouette.h.
#include "silhouette.h"

#include <cmath>

namespace p3d {

namespace {
// K points on the circle where the eye's tangent cone touches the sphere of radius r.
void contactPolygon(glm::dvec3 eye, bool ortho, double r, int K, std::vector<float>& out) {
  const glm::dvec3 e = glm::normalize(eye);
  // Two unit vectors normal to e.
  glm::dvec3 a = std::fabs(e.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 u = glm::normalize(glm::cross(e, a)), v = glm::cross(e, u);
  glm::dvec3 centre(0.0);
  double radius = r;
  if (!ortho) {
    const double d = glm::length(eye);
    centre = e * (r * r / d);
    radius = r * std::sqrt(1.0 - (r * r) / (d * d));
  }
  for (int k = 0; k < K; k++) {
    const double phi = 2.0 * 3.14159265358979323846 * double(k) / double(K);
    glm::dvec3 p = centre + radius * (std::cos(phi) * u + std::sin(phi) * v);
    out.push_back(float(p.x));
    out.push_back(float(p.y));
    out.push_back(float(p.z));
  }
}
}  // namespace

bool sphereProxy(glm::dvec3 eye, bool ortho, double inner, double outer, int K, SphereProxy& out) {
  out.positions.clear();
  out.indices.clear();
  out.innerStart = 0;
  if (K < 3 || !(outer > 0) || !std::isfinite(glm::length(eye)) || !(glm::length(eye) > 0)) return false;
  if (!ortho && !(glm::length(eye) > outer * 1.0001)) return false;
  // u x v = e points at the eye, so k = 0, 1, 2... runs counter-clockwise seen from it.
  contactPolygon(eye, ortho, outer, K, out.positions);
  const bool hasInner = inner > 0 && inner < outer;
  if (!hasInner) {
    for (int k = 1; k + 1 < K; k++) out.indices.insert(out.indices.end(), {0u, uint32_t(k), uint32_t(k + 1)});
    out.innerStart = out.indices.size();
    return true;
  }
  contactPolygon(eye, ortho, inner, K, out.positions);
  for (int k = 0; k < K; k++) {
    const uint32_t o0 = uint32_t(k), o1 = uint32_t((k + 1) % K), i0 = uint32_t(K + k), i1 = uint32_t(K + (k + 1) % K);
    out.indices.insert(out.indices.end(), {o0, o1, i1, o0, i1, i0});
  }
  out.innerStart = out.indices.size();
  for (int k = 1; k + 1 < K; k++)
    out.indices.insert(out.indices.end(), {uint32_t(K), uint32_t(K + k), uint32_t(K + k + 1)});
  return true;
}

}  // namespace p3d
