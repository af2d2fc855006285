// facing.cpp - see facing.h.
#include "facing.h"

#include <algorithm>
#include <cstring>

namespace p3d::cpu {

namespace {

// The least recently used of a few entries, or a new one while there are fewer.
template <class T>
T& oldestOrNew(std::vector<T>& v, size_t most) {
  if (v.size() < most) return v.emplace_back();
  return *std::min_element(v.begin(), v.end(), [](const T& a, const T& b) { return a.lastUse < b.lastUse; });
}

}  // namespace

const FrontFacets::Selection& FrontFacets::select(const Mesh& mesh, glm::vec3 eye, bool ortho) {
  ++clock_;
  for (Answer& a : answers_)
    if (a.mesh == mesh.key && a.eye == eye && a.ortho == ortho) return a.lastUse = clock_, a.selection;
  const size_t nt = mesh.triangles.size() / 3, nv = size_t(mesh.vertexCount());
  // The facets' planes, once per mesh.
  Planes* pl = nullptr;
  for (Planes& p : planes_)
    if (p.mesh == mesh.key && p.planes.size() == nt) pl = &p;
  if (!pl) {
    pl = &oldestOrNew(planes_, kKept);
    pl->mesh = mesh.key;
    pl->planes.assign(nt, glm::vec4(0));
    for (size_t t = 0; t < nt; t++) {
      glm::vec3 p[3];
      for (int k = 0; k < 3; k++) std::memcpy(&p[k], &mesh.positions[size_t(mesh.triangles[3 * t + size_t(k)]) * 3], 12);
      glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float len = glm::length(n);
      if (!(len > 0.0f)) continue;  // no area: the rasteriser draws nothing of it either
      n /= len;
      if (glm::dot(n, p[0] + p[1] + p[2]) < 0.0f) n = -n;  // outward (the mesh surrounds the origin)
      pl->planes[t] = glm::vec4(n, glm::dot(n, p[0]));
    }
  }
  pl->lastUse = clock_;
  Answer& a = oldestOrNew(answers_, kKept);
  a.mesh = mesh.key, a.eye = eye, a.ortho = ortho, a.lastUse = clock_;
  std::vector<uint32_t>& vertices = a.selection.vertices;
  std::vector<uint32_t>& triangles = a.selection.triangles;
  vertices.clear();
  triangles.clear();
  if (slot_.size() < nv) slot_.assign(nv, ~0u);
  vertices.reserve(nv), triangles.reserve(3 * nt);
  // Keep a facet when the sine of the view ray's elevation above its plane is over -0.25:
  // dot(n, eye) - d > -0.25 |eye - corner|, with |eye| + 1 >= |eye - corner| (the mesh lies in
  // the unit sphere) standing in for the distance (a few more kept, one dot product each).
  // Ortho: the view direction's elevation, dot(n, eye) > -0.25 |eye|.
  const float margin = -0.25f * (glm::length(eye) + (ortho ? 0.0f : 1.0f));
  for (size_t t = 0; t < nt; t++) {
    const glm::vec4 p = pl->planes[t];
    const glm::vec3 n(p);
    if (n == glm::vec3(0)) continue;
    if (!(glm::dot(n, eye) - (ortho ? 0.0f : p.w) > margin)) continue;
    for (int k = 0; k < 3; k++) {
      const uint32_t v = mesh.triangles[3 * t + size_t(k)];
      if (slot_[v] == ~0u) slot_[v] = uint32_t(vertices.size()), vertices.push_back(v);
      triangles.push_back(slot_[v]);
    }
  }
  for (uint32_t v : vertices) slot_[v] = ~0u;  // clean for the next call
  return a.selection;
}

}  // namespace p3d::cpu
