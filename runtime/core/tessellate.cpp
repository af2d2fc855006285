// tessellate.cpp - endShape()'s triangles, edges and automatic normals (see tessellate.h).
#include "tessellate.h"

#include <cmath>

#include "ear_clip.h"
#include "processing.h"

namespace p3d {

int minimumVertices(int kind) {
  switch (kind) {
    case POINTS: return 1;
    case LINES: return 2;
    case POLYGON: case TRIANGLES: case TRIANGLE_FAN: case TRIANGLE_STRIP: return 3;
    case QUADS: case QUAD_STRIP: return 4;
    default: return 0;
  }
}

std::vector<uint32_t> shapeTriangles(int kind, const std::vector<glm::vec3>& pos) {
  const uint32_t n = uint32_t(pos.size());
  std::vector<uint32_t> t;
  t.reserve(size_t(n) * 3);  // every kind has at most n triangles
  auto tri = [&t](uint32_t a, uint32_t b, uint32_t c) { t.insert(t.end(), {a, b, c}); };
  switch (kind) {
    case TRIANGLES:
      for (uint32_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
      break;
    case TRIANGLE_FAN:
      for (uint32_t i = 1; i + 1 < n; i++) tri(0, i, i + 1);
      break;
    case TRIANGLE_STRIP:  // Tessellator.tessellateTriangleStrip: every triangle wound alike
      for (uint32_t i = 1; i + 1 < n; i++) {
        if (i % 2 == 1) tri(i - 1, i, i + 1);
        else tri(i, i - 1, i + 1);
      }
      break;
    case QUADS:
      for (uint32_t q = 0; q + 3 < n; q += 4) tri(q, q + 1, q + 2), tri(q + 2, q + 3, q);
      break;
    case QUAD_STRIP:
      for (uint32_t i = 1; 2 * i + 1 < n; i++) tri(2 * i - 2, 2 * i - 1, 2 * i), tri(2 * i, 2 * i - 1, 2 * i + 1);
      break;
    case POLYGON:
      t = triangulatePolygon(pos);
      break;
    default:
      break;
  }
  return t;
}

std::vector<uint32_t> shapeEdges(int kind, int count, bool close) {
  const uint32_t n = count > 0 ? uint32_t(count) : 0;
  std::vector<uint32_t> e;
  auto edge = [&e](uint32_t a, uint32_t b) { e.insert(e.end(), {a, b}); };
  switch (kind) {
    case POLYGON:
      for (uint32_t i = 0; i + 1 < n; i++) edge(i, i + 1);
      if (close && n > 2) edge(n - 1, 0);
      break;
    case LINES:
      for (uint32_t i = 0; i + 1 < n; i += 2) edge(i, i + 1);
      break;
    case TRIANGLES: case TRIANGLE_FAN: case TRIANGLE_STRIP: {
      std::vector<glm::vec3> dummy(n);  // the index pattern does not depend on positions
      std::vector<uint32_t> t = shapeTriangles(kind, dummy);
      for (size_t i = 0; i + 2 < t.size(); i += 3) edge(t[i], t[i + 1]), edge(t[i + 1], t[i + 2]), edge(t[i + 2], t[i]);
      break;
    }
    case QUADS:
      for (uint32_t q = 0; q + 3 < n; q += 4) edge(q, q + 1), edge(q + 1, q + 2), edge(q + 2, q + 3), edge(q + 3, q);
      break;
    case QUAD_STRIP:  // the outline of each quad (2i-2, 2i-1, 2i+1, 2i)
      for (uint32_t i = 1; 2 * i + 1 < n; i++) {
        uint32_t a = 2 * i - 2, b = 2 * i - 1, c = 2 * i + 1, d = 2 * i;
        edge(a, b), edge(b, c), edge(c, d), edge(d, a);
      }
      break;
    default:
      break;
  }
  return e;
}

glm::vec3 newellNormal(const std::vector<glm::vec3>& pos) {
  // Sum of the cross products of consecutive vertices (taken relative to the first one, which
  // keeps the sum accurate far from the origin): twice the vector area.
  glm::dvec3 s(0);
  if (pos.size() < 3) return glm::vec3(0);
  glm::dvec3 o(pos[0]);
  for (size_t i = 1; i + 1 < pos.size(); i++) s += glm::cross(glm::dvec3(pos[i]) - o, glm::dvec3(pos[i + 1]) - o);
  return glm::vec3(s);
}

namespace {

// Twice the signed area of the 2D triangle (a, b, c): > 0 when counter-clockwise.
double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace

std::vector<uint32_t> triangulatePolygon(const std::vector<glm::vec3>& pos) {
  std::vector<uint32_t> out;
  const size_t n = pos.size();
  if (n < 3) return out;
  glm::dvec3 nrm(newellNormal(pos));
  double len = glm::length(nrm);
  if (!(len > 0) || !std::isfinite(len)) return out;  // no area (collinear, repeated) or NaN
  nrm /= len;
  // An orthonormal basis (u, v) of the plane with u x v = the normal: the polygon is then
  // counter-clockwise in (u, v), whatever its winding in space.
  glm::dvec3 ref = std::fabs(nrm.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  glm::dvec3 u = glm::normalize(glm::cross(ref, nrm));
  glm::dvec3 v = glm::cross(nrm, u);
  std::vector<glm::dvec2> p(n);
  for (size_t i = 0; i < n; i++) p[i] = {glm::dot(glm::dvec3(pos[i]), u), glm::dot(glm::dvec3(pos[i]), v)};
  // Tolerance for "collinear": relative to the polygon's size.
  double extent = 0;
  for (size_t i = 1; i < n; i++) extent = std::fmax(extent, glm::length(p[i] - p[0]));
  const double eps = 1e-12 * extent * extent;

  bool convex = true;
  for (size_t i = 0; i < n && convex; i++) convex = cross2(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) >= -eps;
  if (convex) {
    for (uint32_t i = 1; i + 1 < n; i++)
      if (std::fabs(cross2(p[0], p[i], p[i + 1])) > eps) out.insert(out.end(), {0, i, i + 1});
    return out;
  }
  earClip(p, eps, out);  // any size (ear_clip.h)
  return out;
}

std::vector<glm::vec3> autoNormals(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& triangles,
                                   glm::vec3 fallback) {
  std::vector<glm::vec3> nrm(pos.size(), fallback);
  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const glm::vec3 &p0 = pos[triangles[t]], &p1 = pos[triangles[t + 1]], &p2 = pos[triangles[t + 2]];
    glm::vec3 c = glm::cross(p1 - p0, p2 - p0);
    float len = glm::length(c);
    if (!(len > 0) || !std::isfinite(len)) continue;  // degenerate: Processing would write NaN
    for (int k = 0; k < 3; k++) nrm[triangles[t + size_t(k)]] = c / len;
  }
  return nrm;
}

void makeFlatCopy(ImmediateGeometry& g) {
  const Mesh& s = g.fill;
  Mesh m;
  std::vector<float> colors, ambients;
  auto p = [&](uint32_t i) { return glm::vec3(s.positions[3 * i], s.positions[3 * i + 1], s.positions[3 * i + 2]); };
  for (size_t t = 0; t + 2 < s.triangles.size(); t += 3) {
    uint32_t id[3] = {s.triangles[t], s.triangles[t + 1], s.triangles[t + 2]};
    glm::vec3 a = p(id[0]), b = p(id[1]), c = p(id[2]);
    glm::vec3 n = glm::cross(b - a, c - a);
    float len = glm::length(n);
    if (!(len > 0) || !std::isfinite(len)) continue;  // no area: nothing to see, no normal
    n /= len;
    glm::vec3 centre = (a + b + c) / 3.0f;
    glm::vec4 col(0);
    glm::vec3 amb(0);
    for (uint32_t k : id) {
      col += glm::vec4(g.colors[4 * k], g.colors[4 * k + 1], g.colors[4 * k + 2], g.colors[4 * k + 3]) / 3.0f;
      amb += glm::vec3(g.ambients[3 * k], g.ambients[3 * k + 1], g.ambients[3 * k + 2]) / 3.0f;
    }
    for (const glm::vec3& q : {a, b, c}) {
      m.triangles.push_back(uint32_t(m.positions.size() / 3));
      m.positions.insert(m.positions.end(), {q.x, q.y, q.z});
      m.normals.insert(m.normals.end(), {n.x, n.y, n.z});
      m.centroids.insert(m.centroids.end(), {centre.x, centre.y, centre.z});
      colors.insert(colors.end(), {col.r, col.g, col.b, col.a});
      ambients.insert(ambients.end(), {amb.r, amb.g, amb.b});
    }
  }
  g.fill = std::move(m);
  g.colors = std::move(colors);
  g.ambients = std::move(ambients);
}

}  // namespace p3d
