// depth_sort.cpp - see depth_sort.h.
#include "depth_sort.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace p3d {

namespace {

bool sameLight(const Light& a, const Light& b) {
  return a.kind == b.kind && a.position == b.position && a.normal == b.normal && a.ambient == b.ambient &&
         a.diffuse == b.diffuse && a.specular == b.specular && a.falloff == b.falloff && a.spotCos == b.spotCos &&
         a.spotExp == b.spotExp;
}

void pushXYZ(std::vector<float>& v, const glm::vec3& p) { v.insert(v.end(), {p.x, p.y, p.z}); }

}  // namespace

bool sameUniforms(const DrawCall& a, const DrawCall& b) {
  const Material &m = a.material, &n = b.material;
  if (m.specular != n.specular || m.emissive != n.emissive || m.shininess != n.shininess ||
      m.roughness != n.roughness || m.iorN != n.iorN || m.iorK != n.iorK || m.specularModel != n.specularModel ||
      m.shadingMethod != n.shadingMethod)
    return false;
  if (a.projection != b.projection || a.lights.enabled != b.lights.enabled ||
      a.lights.count != b.lights.count || a.depthTest != b.depthTest || a.depthWrite != b.depthWrite)
    return false;
  for (int i = 0; i < a.lights.count; i++)
    if (!sameLight(a.lights.light[size_t(i)], b.lights.light[size_t(i)])) return false;
  const bool ra = a.immediate ? a.immediate->roundPoints : true, rb = b.immediate ? b.immediate->roundPoints : true;
  return ra == rb;
}

void appendEyeSpace(ImmediateGeometry& b, const ImmediateGeometry& g, bool withFill, const glm::mat4& mv,
                    const glm::mat3& nm) {
  auto point = [&](std::vector<float>& out, const std::vector<float>& in) {
    for (size_t i = 0; i + 2 < in.size(); i += 3) {
      glm::vec3 p(mv * glm::vec4(in[i], in[i + 1], in[i + 2], 1.0f));
      out.insert(out.end(), {p.x, p.y, p.z});
    }
  };
  if (withFill) {
    const Mesh& f = g.fill;
    const uint32_t base = uint32_t(b.fill.positions.size() / 3);
    point(b.fill.positions, f.positions);
    for (size_t i = 0; i + 2 < f.normals.size(); i += 3) {
      glm::vec3 n = nm * glm::vec3(f.normals[i], f.normals[i + 1], f.normals[i + 2]);
      b.fill.normals.insert(b.fill.normals.end(), {n.x, n.y, n.z});
    }
    point(b.fill.centroids, f.centroids);
    for (uint32_t t : f.triangles) b.fill.triangles.push_back(base + t);
    b.colors.insert(b.colors.end(), g.colors.begin(), g.colors.end());
    b.ambients.insert(b.ambients.end(), g.ambients.begin(), g.ambients.end());
  }
  point(b.linePositions, g.linePositions);
  b.lineColors.insert(b.lineColors.end(), g.lineColors.begin(), g.lineColors.end());
  b.lineWeights.insert(b.lineWeights.end(), g.lineWeights.begin(), g.lineWeights.end());
  point(b.pointPositions, g.pointPositions);
  b.pointColors.insert(b.pointColors.end(), g.pointColors.begin(), g.pointColors.end());
  b.pointWeights.insert(b.pointWeights.end(), g.pointWeights.begin(), g.pointWeights.end());
  b.roundPoints = g.roundPoints;
}

void appendMeshEyeSpace(ImmediateGeometry& b, const DrawCall& dc) {
  const Material& m = dc.material;
  if (m.hasFill && dc.mesh) {
    ImmediateGeometry g;
    g.fill = *dc.mesh;
    const size_t n = size_t(dc.mesh->vertexCount());
    for (size_t i = 0; i < n; i++) {
      g.colors.insert(g.colors.end(), {m.fill.r, m.fill.g, m.fill.b, m.fill.a});
      g.ambients.insert(g.ambients.end(), {m.ambient.r, m.ambient.g, m.ambient.b});
    }
    appendEyeSpace(b, g, true, dc.modelview, dc.normalMatrix);
  }
  if (m.hasStroke && dc.strokeMesh) {
    const Mesh& s = *dc.strokeMesh;
    for (uint32_t i : s.lines) {
      pushXYZ(b.linePositions, glm::vec3(dc.modelview * glm::vec4(s.positions[3 * i], s.positions[3 * i + 1],
                                                                   s.positions[3 * i + 2], 1.0f)));
      b.lineColors.insert(b.lineColors.end(), {m.stroke.r, m.stroke.g, m.stroke.b, m.stroke.a});
      b.lineWeights.push_back(1.0f);
    }
  }
}

// --- PGraphicsOpenGL.DepthSorter ---

namespace {

struct ScreenTri {
  float v[9];  // X0 Y0 Z0 X1 Y1 Z1 X2 Y2 Z2
};

float dot3(float a1, float a2, float a3, float b1, float b2, float b3) { return a1 * b1 + a2 * b2 + a3 * b3; }

// DepthSorter.side: on which side of tri1's plane tri2 lies, relative to the point 100 tz
// along z from tri1's first vertex: 1 all on that side, -1 all on the other, 0 across.
int side(const ScreenTri& t1, const ScreenTri& t2, float tz) {
  const float* a = t1.v;
  const float* b = t2.v;
  const float ABx = a[3] - a[0], ACx = a[6] - a[0];
  const float ABy = a[4] - a[1], ACy = a[7] - a[1];
  const float ABz = a[5] - a[2], ACz = a[8] - a[2];
  float Dx = ABy * ACz - ABz * ACy, Dy = ABz * ACx - ABx * ACz, Dz = ABx * ACy - ABy * ACx;
  const float rMag = 1.0f / float(std::sqrt(double(Dx * Dx + Dy * Dy + Dz * Dz)));
  Dx *= rMag, Dy *= rMag, Dz *= rMag;
  const float Dw = -dot3(Dx, Dy, Dz, a[0], a[1], a[2]);
  const float distTest = dot3(Dx, Dy, Dz, a[0], a[1], a[2] + 100 * tz) + Dw;
  const float distA = dot3(Dx, Dy, Dz, b[0], b[1], b[2]) + Dw;
  const float distB = dot3(Dx, Dy, Dz, b[3], b[4], b[5]) + Dw;
  const float distC = dot3(Dx, Dy, Dz, b[6], b[7], b[8]) + Dw;
  // Vertices relatively close to the plane are ignored, for stable results.
  const float absA = std::fabs(distA), absB = std::fabs(distB), absC = std::fabs(distC);
  const float m = (absA > absB) ? ((absA > absC) ? absA : absC) : ((absB > absC) ? absB : absC);  // PApplet.max
  const float eps = m * 0.1f;
  const float sideA = ((absA < eps) ? 0.0f : distA) * distTest;
  const float sideB = ((absB < eps) ? 0.0f : distB) * distTest;
  const float sideC = ((absC < eps) ? 0.0f : distC) * distTest;
  const bool sameSide = sideA >= 0 && sideB >= 0 && sideC >= 0;
  const bool notSameSide = sideA <= 0 && sideB <= 0 && sideC <= 0;
  return sameSide ? 1 : notSameSide ? -1 : 0;
}

// DepthSorter.sortByMinZ: the same partitions (middle pivot moved to the front, then those
// below it swapped forward), with the larger part looped rather than recursed, so a long
// sorted run cannot overflow the stack. The parts are disjoint: the result is the same.
void sortByMinZ(int left, int right, std::vector<int>& ids, const std::vector<float>& minZ) {
  while (left < right) {
    std::swap(ids[size_t(left)], ids[size_t((left + right) / 2)]);
    int k = left;
    const float leftMinZ = minZ[size_t(ids[size_t(left)])];
    for (int t = left + 1; t <= right; t++)
      if (minZ[size_t(ids[size_t(t)])] < leftMinZ) std::swap(ids[size_t(++k)], ids[size_t(t)]);
    std::swap(ids[size_t(left)], ids[size_t(k)]);
    // Processing recurses into [left, k - 1] when left < k - 1 and [k + 1, right] when k + 1 < right.
    if (k - left < right - k) {
      if (left < k - 1) sortByMinZ(left, k - 1, ids, minZ);
      left = k + 1;
    } else {
      if (k + 1 < right) sortByMinZ(k + 1, right, ids, minZ);
      right = k - 1;
    }
  }
}

}  // namespace

void depthSortTriangles(Mesh& fill, const glm::mat4& projection) {
  const int count = int(fill.triangles.size() / 3);
  if (count < 2) return;
  // The vertices on the screen: x, y after the perspective divide, z flipped (larger is nearer
  // in P3D's NDC, so -z grows away from the eye).
  const size_t nv = fill.positions.size() / 3;
  std::vector<float> screen(3 * nv);
  auto row = [&](int r, float x, float y, float z) {
    return projection[0][r] * x + projection[1][r] * y + projection[2][r] * z + projection[3][r] * 1.0f;
  };
  for (size_t i = 0; i < nv; i++) {
    const float x = fill.positions[3 * i], y = fill.positions[3 * i + 1], z = fill.positions[3 * i + 2];
    float ox = row(0, x, y, z), oy = row(1, x, y, z), oz = row(2, x, y, z);
    const float ow = row(3, x, y, z);
    if (1.1920929e-7f <= std::fabs(ow)) ox /= ow, oy /= ow, oz /= ow;  // PGL.FLOAT_EPS
    screen[3 * i] = ox, screen[3 * i + 1] = oy, screen[3 * i + 2] = -oz;
  }
  auto fetch = [&](int t) {
    ScreenTri s;
    for (int k = 0; k < 3; k++) {
      const size_t v = fill.triangles[size_t(3 * t + k)];
      s.v[3 * k] = screen[3 * v], s.v[3 * k + 1] = screen[3 * v + 1], s.v[3 * k + 2] = screen[3 * v + 2];
    }
    return s;
  };
  const size_t n = size_t(count);
  std::vector<float> minX(n), maxX(n), minY(n), maxY(n), minZ(n), maxZ(n);
  auto min3 = [](float a, float b, float c) { return (a < b) ? ((a < c) ? a : c) : ((b < c) ? b : c); };
  auto max3 = [](float a, float b, float c) { return (a > b) ? ((a > c) ? a : c) : ((b > c) ? b : c); };
  for (int i = 0; i < count; i++) {
    const ScreenTri t = fetch(i);
    const size_t k = size_t(i);
    minX[k] = min3(t.v[0], t.v[3], t.v[6]), maxX[k] = max3(t.v[0], t.v[3], t.v[6]);
    minY[k] = min3(t.v[1], t.v[4], t.v[7]), maxY[k] = max3(t.v[1], t.v[4], t.v[7]);
    minZ[k] = min3(t.v[2], t.v[5], t.v[8]), maxZ[k] = max3(t.v[2], t.v[5], t.v[8]);
  }
  std::vector<int> ids(n);
  for (int i = 0; i < count; i++) ids[size_t(i)] = i;
  sortByMinZ(0, count - 1, ids, minZ);

  std::vector<bool> marked(n, false), swapped(n, false);
  for (int active = 0; active < count; active++) {
    int test = active + 1;
    bool draw = false;
    std::fill(swapped.begin(), swapped.end(), false);
    int ati = ids[size_t(active)];
    ScreenTri triA = fetch(ati);
    while (!draw && test < count) {
      const int tti = ids[size_t(test)];
      const size_t a = size_t(ati), t = size_t(tti);
      if (maxZ[a] <= minZ[t] && !marked[t]) {
        draw = true;  // 1: not overlapping in z
      } else if (maxX[a] <= minX[t] || maxY[a] <= minY[t] || minX[a] >= maxX[t] || minY[a] >= maxY[t]) {
        test++;  // 2: not overlapping on screen
      } else {
        const ScreenTri triB = fetch(tti);
        if (side(triB, triA, -1) > 0) {
          test++;  // 3: the active one is behind the test one's plane
        } else if (side(triA, triB, 1) > 0) {
          test++;  // 4: the test one is in front of the active one's plane
        } else if (!swapped[t]) {  // the wrong order: the test one goes first
          swapped[a] = true;
          marked[t] = true;
          std::rotate(ids.begin() + active, ids.begin() + test, ids.begin() + test + 1);  // rotateRight
          ati = tti;
          triA = triB;
          test = active + 1;
        } else {
          test++;  // tested before (coplanar, or interlocked in a cycle): left as it is
        }
      }
    }
  }
  std::vector<uint32_t> sorted(fill.triangles.size());
  for (int i = 0; i < count; i++)
    for (int k = 0; k < 3; k++) sorted[size_t(3 * i + k)] = fill.triangles[size_t(3 * ids[size_t(i)] + k)];
  fill.triangles.swap(sorted);
}

}  // namespace p3d
