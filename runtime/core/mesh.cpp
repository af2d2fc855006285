#include "mesh.h"

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

namespace p3d {

namespace {
constexpr float kSinCosPrecision = 0.5f;       // degrees per table entry
constexpr float kPI = float(3.14159265358979323846);
constexpr float kDegToRad = kPI / 180.0f;      // PConstants.DEG_TO_RAD (float)

struct Tables {
  float sin[kSinCosLength], cos[kSinCosLength];
  Tables() {
    for (int i = 0; i < kSinCosLength; i++) {
      // Java: (float) Math.sin(i * DEG_TO_RAD * SINCOS_PRECISION): float product, double sin.
      float theta = float(i) * kDegToRad * kSinCosPrecision;
      sin[i] = float(std::sin(double(theta)));
      cos[i] = float(std::cos(double(theta)));
    }
  }
};
const Tables& tables() {
  static Tables t;
  return t;
}
}  // namespace

float sinLUT(int i) { return tables().sin[i]; }
float cosLUT(int i) { return tables().cos[i]; }

SphereDetail clampSphereDetail(int ures, int vres) {
  return {ures < 3 ? 3 : ures, vres < 2 ? 2 : vres};
}

Mesh buildSphereMesh(int ures, int vres) {
  const SphereDetail d = clampSphereDetail(ures, vres);
  const int U = d.u, V = d.v;

  // PGraphics.sphereDetail: the unit circle in XZ and the rings, float32 throughout.
  std::vector<float> cx(U), cz(U);
  const float delta = float(kSinCosLength) / float(U);
  for (int i = 0; i < U; i++) {
    int k = int(float(i) * delta) % kSinCosLength;  // product once, then truncated
    cx[i] = cosLUT(k);
    cz[i] = sinLUT(k);
  }
  std::vector<float> sx, sy, sz;  // ring vertices, ring 1 (near +y) first
  const size_t ring = size_t(U) * size_t(V - 1);
  sx.reserve(ring), sy.reserve(ring), sz.reserve(ring);
  const float angleStep = (float(kSinCosLength) * 0.5f) / float(V);
  float angle = angleStep;  // float32 running sum: it drifts for some V, as in Processing
  for (int m = 1; m < V; m++) {
    int k = int(angle) % kSinCosLength;
    float radius = sinLUT(k), y = cosLUT(k);
    for (int j = 0; j < U; j++) {
      sx.push_back(cx[j] * radius);
      sy.push_back(y);
      sz.push_back(cz[j] * radius);
    }
    angle += angleStep;
  }

  // PGraphicsOpenGL.InGeometry.addSphere
  Mesh mesh;
  mesh.key = (uint64_t(1) << 62) | (uint64_t(U) << 31) | uint64_t(V);
  mesh.closedConvex = true;
  mesh.sphereU = U;
  mesh.sphereV = V;
  // Sizes known in advance (a 200x200 sphere grows these by far more copying than filling).
  const size_t vertices = size_t(U + 1) * size_t(V - 1) + 2 * size_t(U);
  mesh.positions.reserve(3 * vertices);
  mesh.normals.reserve(3 * vertices);
  mesh.triangles.reserve(3 * (2 * size_t(U) * size_t(V) + size_t(V)));
  mesh.lines.reserve(2 * 3 * size_t(U) * size_t(V));
  auto add = [&](float x, float y, float z) {
    for (std::vector<float>* v : {&mesh.positions, &mesh.normals}) v->push_back(x), v->push_back(y), v->push_back(z);
  };
  auto tri = [&](int a, int b, int c) {
    mesh.triangles.push_back(uint32_t(a)), mesh.triangles.push_back(uint32_t(b)), mesh.triangles.push_back(uint32_t(c));
  };
  auto edge = [&](int a, int b) { mesh.lines.push_back(uint32_t(a)), mesh.lines.push_back(uint32_t(b)); };

  for (int i = 0; i < U; i++) add(0, 1, 0);  // U copies of the +y pole (one per texture u)
  int vertCount = U;
  int vert0 = vertCount;
  for (int i = 0; i < U; i++) add(sx[i], sy[i], sz[i]);
  vertCount += U;
  int vert1 = vertCount;
  add(sx[0], sy[0], sz[0]);  // seam duplicate of column 0
  vertCount++;
  for (int i = 0; i < U; i++) {
    int i1 = vert0 + i, i0 = vert0 + i - U;
    tri(i1, i0, i1 + 1);
    edge(i0, i1);
    edge(i1, i1 + 1);
  }

  int offset = 0;
  for (int j = 2; j < V; j++) {
    offset += U;
    vert0 = vertCount;
    for (int i = 0; i < U; i++) add(sx[offset + i], sy[offset + i], sz[offset + i]);
    vertCount += U;
    vert1 = vertCount;
    add(sx[offset], sy[offset], sz[offset]);
    vertCount++;
    for (int i = 0; i < U; i++) {
      int i1 = vert0 + i, i0 = vert0 + i - U - 1;
      tri(i1, i0, i0 + 1);
      tri(i1, i0 + 1, i1 + 1);
      edge(i0, i1);
      edge(i1, i1 + 1);
      edge(i0 + 1, i1);
    }
    tri(vert1, vert1 - U, vert1 - 1);  // zero-area triangle Processing emits once per ring
  }

  for (int i = 0; i < U; i++) add(0, -1, 0);  // U copies of the -y pole
  vertCount += U;
  for (int i = 0; i < U; i++) {
    int i0 = vert0 + i, i1 = vert0 + i + U + 1;
    tri(i1, i0, i0 + 1);
    edge(i0, i0 + 1);
    edge(i0, i1);
  }
  (void)vert1;
  // The pole vertices carry exact unit normals (0, ±1, 0); positions equal normals (unit sphere).
  return mesh;
}

const Mesh& sphereMesh(int ures, int vres) {
  // The most recently used details stay built. A bounded cache: specular.pde sweeps the detail
  // from 3 to 200 with the mouse, and keeping all of them costs about 400 MB.
  struct Entry {
    std::unique_ptr<Mesh> mesh;
    long lastUse = 0;
  };
  static std::map<std::pair<int, int>, Entry> cache;
  static long clock = 0;
  const SphereDetail d = clampSphereDetail(ures, vres);
  Entry& e = cache[{d.u, d.v}];
  e.lastUse = ++clock;
  if (!e.mesh) {
    e.mesh = std::make_unique<Mesh>(buildSphereMesh(d.u, d.v));
    if (cache.size() > kMeshCacheSize) cache.erase(leastRecentlyUsed(cache, [](const Entry& x) { return x.lastUse; }));
  }
  return *e.mesh;
}

Mesh buildFlatMesh(const Mesh& smooth) {
  Mesh m;
  m.key = smooth.key | (uint64_t(1) << 61);
  m.closedConvex = smooth.closedConvex;
  auto at = [&](uint32_t i) {
    return std::array<float, 3>{smooth.positions[3 * i], smooth.positions[3 * i + 1], smooth.positions[3 * i + 2]};
  };
  for (size_t t = 0; t + 2 < smooth.triangles.size(); t += 3) {
    auto a = at(smooth.triangles[t]), b = at(smooth.triangles[t + 1]), c = at(smooth.triangles[t + 2]);
    float u[3], v[3], n[3];
    for (int k = 0; k < 3; k++) u[k] = b[k] - a[k], v[k] = c[k] - a[k];
    n[0] = u[1] * v[2] - u[2] * v[1];
    n[1] = u[2] * v[0] - u[0] * v[2];
    n[2] = u[0] * v[1] - u[1] * v[0];
    float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-12f)) continue;  // zero-area triangles (pole fans, seams) have no normal
    float centre[3];
    for (int k = 0; k < 3; k++) centre[k] = (a[k] + b[k] + c[k]) / 3.0f;
    for (const auto& p : {a, b, c}) {
      uint32_t idx = uint32_t(m.positions.size() / 3);
      m.positions.insert(m.positions.end(), {p[0], p[1], p[2]});
      m.normals.insert(m.normals.end(), {n[0] / len, n[1] / len, n[2] / len});
      m.centroids.insert(m.centroids.end(), {centre[0], centre[1], centre[2]});
      m.triangles.push_back(idx);
    }
  }
  return m;
}

const Mesh& flatMesh(const Mesh& smooth) {
  static std::map<uint64_t, std::pair<long, std::unique_ptr<Mesh>>> cache;
  static long clock = 0;
  auto& e = cache[smooth.key];
  e.first = ++clock;
  if (!e.second) {
    e.second = std::make_unique<Mesh>(buildFlatMesh(smooth));
    if (cache.size() > kMeshCacheSize) cache.erase(leastRecentlyUsed(cache, [](const auto& x) { return x.first; }));
  }
  return *e.second;
}

const Mesh& boxMesh() {
  static const Mesh mesh = [] {
    // PGraphicsOpenGL.InGeometry.addBox with w = h = d = 1: six quads, four vertices each,
    // flat normals, wound so that the outside is front-facing (clockwise on the y-down screen).
    Mesh m;
    m.key = uint64_t(2) << 62;
    m.closedConvex = true;
    const float a = -0.5f, b = 0.5f;
    struct Face { float n[3]; float v[4][3]; };
    const Face faces[6] = {
        {{0, 0, -1}, {{a, a, a}, {a, b, a}, {b, b, a}, {b, a, a}}},  // back
        {{0, 0, 1}, {{a, b, b}, {a, a, b}, {b, a, b}, {b, b, b}}},   // front
        {{1, 0, 0}, {{b, a, a}, {b, b, a}, {b, b, b}, {b, a, b}}},   // right
        {{-1, 0, 0}, {{a, b, a}, {a, a, a}, {a, a, b}, {a, b, b}}},  // left
        {{0, -1, 0}, {{b, a, a}, {b, a, b}, {a, a, b}, {a, a, a}}},  // top (y-down: -y is up)
        {{0, 1, 0}, {{a, b, a}, {a, b, b}, {b, b, b}, {b, b, a}}},   // bottom
    };
    for (const Face& f : faces) {
      uint32_t base = uint32_t(m.positions.size() / 3);
      for (const auto& v : f.v) {
        m.positions.insert(m.positions.end(), {v[0], v[1], v[2]});
        m.normals.insert(m.normals.end(), {f.n[0], f.n[1], f.n[2]});
      }
      m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      for (uint32_t e = 0; e < 4; e++) m.lines.insert(m.lines.end(), {base + e, base + (e + 1) % 4});
    }
    return m;
  }();
  return mesh;
}

}  // namespace p3d
