// Sphere and box meshes against the counts and orientation rules of Processing's addSphere
// and addBox (Processing 4's InGeometry).
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include "core/mesh.h"

using namespace p3d;

namespace {
glm::vec3 vertex(const Mesh& m, uint32_t i) { return {m.positions[3 * i], m.positions[3 * i + 1], m.positions[3 * i + 2]}; }
glm::vec3 normal(const Mesh& m, uint32_t i) { return {m.normals[3 * i], m.normals[3 * i + 1], m.normals[3 * i + 2]}; }
}  // namespace

TEST(SphereMesh, CountsFollowTheFormulas) {
  for (int u : {3, 4, 7, 30, 128, 200})
    for (int v : {2, 3, 25, 30, 128}) {
      Mesh m = buildSphereMesh(u, v);
      EXPECT_EQ(m.vertexCount(), 2 * u + (v - 1) * (u + 1)) << u << "x" << v;
      EXPECT_EQ(int(m.triangles.size()), 3 * u + (6 * u + 3) * (v - 2) + 3 * u) << u << "x" << v;
    }
  Mesh m30 = buildSphereMesh(30, 30);
  EXPECT_EQ(m30.vertexCount(), 959);
  EXPECT_EQ(m30.triangleCount(), 1768);
  Mesh m128 = buildSphereMesh(128, 128);
  EXPECT_EQ(m128.triangleCount(), 32638);  // shininess.pde's sphereDetail(128)
}

TEST(SphereMesh, DetailIsClampedTo3By2) {
  SphereDetail d = clampSphereDetail(1, 1);
  EXPECT_EQ(d.u, 3);
  EXPECT_EQ(d.v, 2);
  Mesh m = buildSphereMesh(1, 1);  // sphereDetail(1): the triangular bipyramid
  EXPECT_EQ(m.vertexCount(), 10);
  EXPECT_EQ(m.triangleCount(), 6);
  d = clampSphereDetail(-5, 0);
  EXPECT_EQ(d.u, 3);
  EXPECT_EQ(d.v, 2);
}

TEST(SphereMesh, EveryRealTriangleIsOutwardAndDegeneratesAreOnePerRing) {
  for (int d : {3, 7, 16, 25, 30, 64}) {
    Mesh m = buildSphereMesh(d, d);
    int degenerate = 0;
    for (size_t t = 0; t < m.triangles.size(); t += 3) {
      glm::vec3 a = vertex(m, m.triangles[t]), b = vertex(m, m.triangles[t + 1]), c = vertex(m, m.triangles[t + 2]);
      glm::vec3 n = glm::cross(b - a, c - a);  // right-hand rule in Processing's y-down world
      if (glm::length(n) < 1e-7f) {
        degenerate++;
        continue;
      }
      EXPECT_GT(glm::dot(n, (a + b + c) / 3.0f), 0) << "detail " << d << " triangle " << t / 3;
    }
    EXPECT_EQ(degenerate, d - 2) << d;  // 28 for 30x30
  }
}

TEST(SphereMesh, VerticesAreUnitAndNormalsEqualPositions) {
  Mesh m = buildSphereMesh(30, 30);
  for (int i = 0; i < m.vertexCount(); i++) {
    EXPECT_NEAR(glm::length(vertex(m, uint32_t(i))), 1.0f, 1e-6f);
    EXPECT_EQ(vertex(m, uint32_t(i)), normal(m, uint32_t(i)));
  }
  // Ring 1 sits near +y (screen-down, Processing's "south"), 6 degrees from the pole for 30.
  EXPECT_NEAR(vertex(m, 30).y, std::cos(glm::radians(6.0)), 1e-6);
}

TEST(SphereMesh, LookupTableQuantisesAngles) {
  EXPECT_EQ(sinLUT(0), 0.0f);
  EXPECT_NEAR(cosLUT(180), 0.0f, 1e-7f);  // 90 degrees
  // ures = 7 uses table entries floor(j * 720/7): 0, 102, 205, ... (51 degrees, not 51.43)
  Mesh m = buildSphereMesh(7, 2);
  glm::vec3 v1 = vertex(m, 8);  // ring 1, column 1
  float angle = std::atan2(v1.z, v1.x);
  EXPECT_NEAR(glm::degrees(angle), 51.0f, 1e-4f);
}

TEST(SphereMesh, FloatDriftOfTheRingSumMatchesProcessing) {
  // vres = 25: the float32 running sum puts rings 15 and 20 one table entry (0.5 deg) low.
  Mesh m = buildSphereMesh(4, 25);
  auto ringLatitude = [&](int ring) {  // first vertex of ring `ring` (1-based)
    uint32_t first = uint32_t(4 + (ring - 1) * 5);
    return glm::degrees(std::acos(double(vertex(m, first).y)));
  };
  EXPECT_NEAR(ringLatitude(14), 100.5, 1e-3);  // floor(14 * 14.4) = 201 entries
  EXPECT_NEAR(ringLatitude(15), 107.5, 1e-3);           // exact would be 108
  EXPECT_NEAR(ringLatitude(20), 143.5, 1e-3);           // exact would be 144
}

TEST(BoxMesh, SixOutwardQuads) {
  const Mesh& m = boxMesh();
  EXPECT_EQ(m.vertexCount(), 24);
  EXPECT_EQ(m.triangleCount(), 12);
  EXPECT_EQ(m.lines.size(), 48u);
  for (size_t t = 0; t < m.triangles.size(); t += 3) {
    glm::vec3 a = vertex(m, m.triangles[t]), b = vertex(m, m.triangles[t + 1]), c = vertex(m, m.triangles[t + 2]);
    glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_NEAR(glm::dot(n, normal(m, m.triangles[t])), 1.0f, 1e-6f) << t / 3;
    EXPECT_GT(glm::dot(n, a), 0);
  }
}
