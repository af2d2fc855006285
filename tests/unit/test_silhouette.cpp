// test_silhouette.cpp - the ray caster's proxy polygons (runtime/core/silhouette.h), checked
// against the sphere's outline computed independently: a pixel ray misses the sphere of
// radius r exactly when its distance from the centre exceeds r.
#include <gtest/gtest.h>

#include <cmath>

#include "core/silhouette.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// P3D's default view of a 400x300 sketch, with the unit sphere at `centre` (world units,
// radius `radius`): projects an object-space point of the unit sphere to window pixels.
struct View {
  glm::dvec3 centre;
  double radius;
  double eyeZ = 150.0 / std::tan(kPi / 6);
  glm::dvec2 project(const float* p) const {
    glm::dvec3 w = centre + radius * glm::dvec3(p[0], p[1], p[2]);
    glm::dvec3 e(w.x - 200.0, w.y - 150.0, w.z - eyeZ);  // eye space (y down, as P3D's world)
    const double f = 1.0 / std::tan(kPi / 6);
    return {200.0 + 150.0 * f * e.x / -e.z, 150.0 + 150.0 * f * e.y / -e.z};
  }
  // Distance (world units) of the eye ray through window point q from the sphere's centre.
  double rayDistance(glm::dvec2 q) const {
    const double f = 1.0 / std::tan(kPi / 6);
    glm::dvec3 d = glm::normalize(glm::dvec3((q.x - 200.0) / (150.0 * f), (q.y - 150.0) / (150.0 * f), -1.0));
    glm::dvec3 c = centre - glm::dvec3(200.0, 150.0, eyeZ);
    return glm::length(c - glm::dot(c, d) * d);
  }
  glm::dvec3 eyeInObject() const { return (glm::dvec3(200.0, 150.0, eyeZ) - centre) / radius; }
};

// Whether window point q is inside the convex polygon of vertices [first, first + K).
bool insidePolygon(const p3d::SphereProxy& p, const View& v, int first, int K, glm::dvec2 q) {
  double sign = 0;
  for (int k = 0; k < K; k++) {
    glm::dvec2 a = v.project(&p.positions[3 * size_t(first + k)]);
    glm::dvec2 b = v.project(&p.positions[3 * size_t(first + (k + 1) % K)]);
    double c = (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
    if (sign == 0) sign = c > 0 ? 1 : -1;
    if (c * sign < 0) return false;
  }
  return true;
}

TEST(SphereProxy, OuterContainsTheOutlineAndInnerLiesInsideIt) {
  for (View v : {View{{200, 150, 0}, 100}, View{{100, 150, 0}, 60}, View{{320, 220, 0}, 70}, View{{90, 80, 0}, 45}}) {
    const int K = 32;
    const double inner = 0.95, outer = 1.0 / std::cos(kPi / K) * 1.01;
    p3d::SphereProxy p;
    ASSERT_TRUE(p3d::sphereProxy(v.eyeInObject(), false, inner, outer, K, p));
    ASSERT_EQ(p.positions.size(), size_t(3 * 2 * K));
    EXPECT_EQ(p.innerStart, size_t(3 * 2 * K));       // the annulus: two triangles a side
    EXPECT_EQ(p.indices.size(), p.innerStart + size_t(3 * (K - 2)));  // then the inner fan
    int outlinePixels = 0, innerPixels = 0;
    for (int y = 0; y < 300; y++)
      for (int x = 0; x < 400; x++) {
        glm::dvec2 q(x + 0.5, y + 0.5);
        const double d = v.rayDistance(q);
        if (d <= v.radius) {  // on the unit sphere's outline or inside it
          outlinePixels++;
          EXPECT_TRUE(insidePolygon(p, v, 0, K, q)) << "outer polygon misses (" << x << "," << y << ")";
        }
        if (insidePolygon(p, v, K, K, q)) {
          innerPixels++;
          EXPECT_LT(d, inner * v.radius) << "inner polygon sticks out at (" << x << "," << y << ")";
        }
      }
    EXPECT_GT(outlinePixels, 5000);
    EXPECT_GT(innerPixels, 0.8 * outlinePixels);  // and it is not trivially small
  }
}

TEST(SphereProxy, TrianglesTurnOneWayAndTileTheirPolygons) {
  View v{{200, 150, 0}, 100};
  p3d::SphereProxy p;
  ASSERT_TRUE(p3d::sphereProxy(v.eyeInObject(), false, 0.9, 1.05, 16, p));
  double annulus = 0, core = 0, sign = 0;
  for (size_t t = 0; t < p.indices.size(); t += 3) {
    glm::dvec2 a = v.project(&p.positions[3 * size_t(p.indices[t])]), b = v.project(&p.positions[3 * size_t(p.indices[t + 1])]),
               c = v.project(&p.positions[3 * size_t(p.indices[t + 2])]);
    double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    if (sign == 0) sign = area > 0 ? 1 : -1;
    EXPECT_GT(area * sign, 0) << "triangle " << t / 3;
    (t < p.innerStart ? annulus : core) += std::fabs(area);
  }
  // The pieces add up to the polygons they tile (shoelace areas of the two 16-gons).
  auto polygonArea = [&](int first) {
    double s = 0;
    for (int k = 0; k < 16; k++) {
      glm::dvec2 a = v.project(&p.positions[3 * size_t(first + k)]), b = v.project(&p.positions[3 * size_t(first + (k + 1) % 16)]);
      s += a.x * b.y - a.y * b.x;
    }
    return std::fabs(0.5 * s);
  };
  EXPECT_NEAR(core, polygonArea(16), 1e-6 * core);
  EXPECT_NEAR(annulus + core, polygonArea(0), 1e-6 * (annulus + core));
}

TEST(SphereProxy, WithoutInnerTheOuterFanDrawsAllAndBadInputIsRefused) {
  p3d::SphereProxy p;
  ASSERT_TRUE(p3d::sphereProxy(glm::dvec3(0, 0, 3), false, 0.0, 1.05, 32, p));
  EXPECT_EQ(p.innerStart, p.indices.size());
  EXPECT_EQ(p.indices.size(), size_t(3 * 30));
  ASSERT_TRUE(p3d::sphereProxy(glm::dvec3(0, 0, 1), true, 0.9, 1.05, 32, p));  // ortho: the great circle
  for (size_t i = 0; i < p.positions.size(); i += 3) EXPECT_NEAR(p.positions[i + 2], 0.0, 1e-6);
  EXPECT_FALSE(p3d::sphereProxy(glm::dvec3(0, 0, 1.0), false, 0.9, 1.05, 32, p));  // eye inside the outer sphere
  EXPECT_FALSE(p3d::sphereProxy(glm::dvec3(NAN, 0, 3), false, 0.9, 1.05, 32, p));
  EXPECT_FALSE(p3d::sphereProxy(glm::dvec3(0, 0, 3), false, 0.9, 1.05, 2, p));
}

}  // namespace
