// geometry.cpp - the vertex stage (see geometry.h).
//
// Float throughout, as the shaders, in llvmpipe's order of operations (vertex_math.h says why).
// Strokes, points, GL_LINES and text (screen-space quads, never lit): lines.cpp. The
// arithmetic both share (transform, snapping, clip codes): vertex_math.h.
#include "geometry.h"

#include <algorithm>
#include <cmath>

#include "probe.h"
#include "vertex_math.h"

namespace p3d::cpu {

using glm::vec2;
using glm::vec3;
using glm::vec4;
using namespace vmath;

void Geometry::init(int width, int height, const SamplePattern& pattern, Workers& workers) {
  w_ = width, h_ = height, pattern_ = pattern, workers_ = &workers;
  halfW_ = 0.5f * float(width), halfH_ = 0.5f * float(height);
  // Window positions within 8192 pixels of the window's edges.
  guardX_ = 1.0f + 8192.0f / halfW_, guardY_ = 1.0f + 8192.0f / halfH_;
}

// A vertex with its window position (the viewport transform as llvmpipe computes it) and
// room for `sides` sets of `attributes` floats.
// The perspective division and the viewport: window x, y in pixels (y up), depth 0..1, and
// the position snapped to 1/256 pixel that coverage is decided from.
void Geometry::toWindow(vec4 clip, RasterVertex& v) const {
  const float iw = 1.0f / clip.w;
  v.x = clip.x * iw * halfW_ + halfW_;
  v.y = clip.y * iw * halfH_ + halfH_;
  v.z = clip.z * iw * 0.5f + 0.5f;
  v.invW = iw;
  v.sx = snap(v.x), v.sy = snap(v.y);
}

uint32_t Geometry::addVertex(Frame& f, vec4 clip, int attributes, int sides) {
  RasterVertex v;
  toWindow(clip, v);
  v.attr = uint32_t(f.attributes.size());
  f.attributes.resize(f.attributes.size() + size_t(attributes) * size_t(sides));
  f.vertices.push_back(v);
  return uint32_t(f.vertices.size() - 1);
}

// Whether a triangle (snapped corners) can cover a sample of the window: the same bounds
// the rasteriser uses, over the whole window.
static bool coversSomeSample(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c,
                             const SamplePattern& p, int w, int h) {
  int minSx = kSubpixel, maxSx = 0, minSy = kSubpixel, maxSy = 0;
  for (int s = 0; s < p.count; s++)
    minSx = std::min(minSx, p.x[s]), maxSx = std::max(maxSx, p.x[s]), minSy = std::min(minSy, p.y[s]),
    maxSy = std::max(maxSy, p.y[s]);
  const int64_t minX = std::min({a.sx, b.sx, c.sx}), maxX = std::max({a.sx, b.sx, c.sx});
  const int64_t minY = std::min({a.sy, b.sy, c.sy}), maxY = std::max({a.sy, b.sy, c.sy});
  const int64_t px0 = std::max<int64_t>(0, -((maxSx - minX) >> 8)), px1 = std::min<int64_t>(w - 1, (maxX - minSx) >> 8);
  const int64_t py0 = std::max<int64_t>(0, -((maxSy - minY) >> 8)), py1 = std::min<int64_t>(h - 1, (maxY - minSy) >> 8);
  return px0 <= px1 && py0 <= py1;
}

// Twice the signed area of the snapped triangle: P3D's front faces wind clockwise on screen
// (glFrontFace(GL_CW), window y up): negative. Zero: no area, not drawn (as the rasteriser).
static int64_t snappedArea(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c) {
  return (int64_t(b.sx) - a.sx) * (int64_t(c.sy) - a.sy) - (int64_t(b.sy) - a.sy) * (int64_t(c.sx) - a.sx);
}

void Geometry::addTriangle(Frame& f, const uint32_t v[3], uint32_t state, bool cull) {
  const RasterVertex &a = f.vertices[v[0]], &b = f.vertices[v[1]], &c = f.vertices[v[2]];
  const int64_t area = snappedArea(a, b, c);
  if (area == 0 || (cull && area > 0) || !coversSomeSample(a, b, c, pattern_, w_, h_)) return;
  f.triangles.push_back({{v[0], v[1], v[2]}, state, area > 0});
}

// Sutherland-Hodgman against the six planes, the attributes interpolated linearly in clip
// space (GL's rule), then a fan.
void Geometry::clipTriangle(Frame& f, const ClipVertex in[3], uint32_t state, int attributes, bool cull) {
  ClipVertex poly[2][12];
  int n = 3;
  for (int k = 0; k < 3; k++) poly[0][k] = in[k];
  int cur = 0;
  for (int plane = 0; plane < 6 && n >= 3; plane++) {
    const ClipVertex* src = poly[cur];
    ClipVertex* dst = poly[1 - cur];
    int m = 0;
    for (int i = 0; i < n && m < 11; i++) {
      const ClipVertex &p = src[i], &q = src[(i + 1) % n];
      const float dp = planeDistance(plane, p.clip, guardX_, guardY_), dq = planeDistance(plane, q.clip, guardX_, guardY_);
      if (dp >= 0) dst[m++] = p;
      if ((dp >= 0) != (dq >= 0)) {
        const float t = dp / (dp - dq);
        ClipVertex& r = dst[m++];
        r.clip = p.clip + t * (q.clip - p.clip);
        for (int a = 0; a < attributes; a++) r.attr[a] = p.attr[a] + t * (q.attr[a] - p.attr[a]);
      }
    }
    n = m, cur = 1 - cur;
  }
  if (n < 3) return;
  uint32_t ids[12];
  for (int i = 0; i < n; i++) {
    ids[i] = addVertex(f, poly[cur][i].clip, attributes, 1);
    std::copy_n(poly[cur][i].attr, attributes, &f.attributes[f.vertices[ids[i]].attr]);
  }
  for (int i = 1; i + 1 < n; i++) {
    const uint32_t tri[3] = {ids[0], ids[i], ids[i + 1]};
    addTriangle(f, tri, state, cull);
  }
}

void Geometry::bin(Frame& f, size_t first) {
  int minSx = kSubpixel, maxSx = 0, minSy = kSubpixel, maxSy = 0;
  for (int s = 0; s < pattern_.count; s++)
    minSx = std::min(minSx, pattern_.x[s]), maxSx = std::max(maxSx, pattern_.x[s]),
    minSy = std::min(minSy, pattern_.y[s]), maxSy = std::max(maxSy, pattern_.y[s]);
  const int tilesX = (w_ + kTile - 1) / kTile;
  for (size_t t = first; t < f.triangles.size(); t++) {
    const Triangle& tri = f.triangles[t];
    const RasterVertex &a = f.vertices[tri.v[0]], &b = f.vertices[tri.v[1]], &c = f.vertices[tri.v[2]];
    const int64_t minX = std::min({a.sx, b.sx, c.sx}), maxX = std::max({a.sx, b.sx, c.sx});
    const int64_t minY = std::min({a.sy, b.sy, c.sy}), maxY = std::max({a.sy, b.sy, c.sy});
    const int px0 = int(std::max<int64_t>(0, -((maxSx - minX) >> 8))), px1 = int(std::min<int64_t>(w_ - 1, (maxX - minSx) >> 8));
    const int py0 = int(std::max<int64_t>(0, -((maxSy - minY) >> 8))), py1 = int(std::min<int64_t>(h_ - 1, (maxY - minSy) >> 8));
    for (int ty = py0 / kTile; ty <= py1 / kTile; ty++)
      for (int tx = px0 / kTile; tx <= px1 / kTile; tx++) f.bins[size_t(ty * tilesX + tx)].push_back(uint32_t(t));
  }
}

void Geometry::fill(const DrawCall& dc, Frame& f) {
  const Mesh& mesh = *dc.mesh;
  const ImmediateGeometry* g = dc.immediate.get();
  const Material& m = dc.material;
  const bool lit = dc.lights.enabled;
  const bool phong = lit && m.shadingMethod == ShadingMethod::Phong;
  const bool flat = !mesh.centroids.empty();  // FLAT_SHADING's copy: lit at each triangle's centroid

  DrawState st;
  st.shading = phong ? Shading::PerPixel : Shading::Interpolated;
  st.vertexColours = g != nullptr;
  st.attributes = phong ? (g ? 13 : 6) : 4;
  st.twoSided = lit && !phong && !dc.cullBackFaces;
  st.blend = g ? translucent(g->colors) : !(m.fill.a >= 1.0f);
  st.orthographic = dc.projection[2][3] == 0.0f;  // w does not depend on z: parallel
  st.depthTest = dc.depthTest, st.depthWrite = dc.depthWrite;  // hint(DISABLE_DEPTH_TEST) etc. (C4)
  st.material = shading::materialParams(m);
  st.lightCount = shading::lightParams(dc.lights, m, st.lights);  // those that add something (C1)
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(st);
  const int na = st.attributes, sides = st.twoSided ? 2 : 1;

  // A culled sphere: only the facets that can face the eye (facing.h), and their vertices.
  const uint32_t* ids = nullptr;            // the mesh vertex of each vertex here (null: all)
  const uint32_t* meshTriangles = mesh.triangles.data();
  size_t n = size_t(mesh.vertexCount()), nt = mesh.triangles.size() / 3;
  // (An affine modelview only: a projective one, such as a planar shadow's, has no eye point
  // in object space to choose by; every facet is then set up and the winding decides.)
  const glm::mat4& mv = dc.modelview;
  const bool affine = mv[0][3] == 0 && mv[1][3] == 0 && mv[2][3] == 0 && mv[3][3] == 1;
  if (dc.cullBackFaces && mesh.sphereU >= 3 && !g && affine) {
    const glm::mat4 toObject = glm::inverse(mv);
    const glm::vec3 eyeInObject(toObject * (st.orthographic ? glm::vec4(0, 0, 1, 0) : glm::vec4(0, 0, 0, 1)));
    if (std::isfinite(eyeInObject.x) && std::isfinite(eyeInObject.y) && std::isfinite(eyeInObject.z)) {
      const FrontFacets::Selection& sel = facets_.select(mesh, eyeInObject, st.orthographic);
      ids = sel.vertices.data(), n = sel.vertices.size();
      meshTriangles = sel.triangles.data(), nt = sel.triangles.size() / 3;
    }
  }
  auto meshId = [&](size_t k) { return ids ? size_t(ids[k]) : k; };

  // 1. Every vertex to clip space and (inside the clip volume) to the window.
  const uint32_t base = uint32_t(f.vertices.size());
  const size_t attrBase = f.attributes.size();
  f.vertices.resize(base + n);
  f.attributes.resize(attrBase + n * size_t(na) * size_t(sides));
  clip_.resize(n);
  outcode_.resize(n);
  eye_.resize(n);
  workers_->forRanges(n, 4096, [&](size_t b, size_t e) {
    for (size_t k = b; k < e; k++) {
      vec3 ec;
      const vec4 c = toClip(dc, &mesh.positions[3 * meshId(k)], &ec);
      eye_[k] = ec;
      clip_[k] = c;
      outcode_[k] = outcode(c, guardX_, guardY_);
      RasterVertex& v = f.vertices[base + k];
      v.attr = uint32_t(attrBase + k * size_t(na) * size_t(sides));
      if (outcode_[k]) continue;
      toWindow(c, v);
    }
  });

  // 2. Each triangle: its facing, whether it can show, whether it needs clipping. The vertices
  // a drawn triangle uses are marked (front, back): only those are lit.
  needs_.assign(n, 0);
  const size_t firstTriangle = f.triangles.size();
  std::vector<uint32_t> clipped;  // mesh triangles to clip, in order
  std::vector<size_t> clippedAt;  // where they go in f.triangles
  for (size_t t = 0; t < nt; t++) {
    const uint32_t* id = &meshTriangles[3 * t];
    if (id[0] >= n || id[1] >= n || id[2] >= n) continue;
    const uint8_t o0 = outcode_[id[0]], o1 = outcode_[id[1]], o2 = outcode_[id[2]];
    if (o0 & o1 & o2) continue;  // wholly outside one plane
    if (o0 | o1 | o2) {
      clipped.push_back(uint32_t(t)), clippedAt.push_back(f.triangles.size());
      for (int k = 0; k < 3; k++) needs_[id[k]] |= 3;
      continue;
    }
    const uint32_t v[3] = {base + id[0], base + id[1], base + id[2]};
    const size_t before = f.triangles.size();
    addTriangle(f, v, state, dc.cullBackFaces);
    if (f.triangles.size() == before) continue;
    const uint8_t side = f.triangles.back().back && st.twoSided ? 2 : 1;
    for (int k = 0; k < 3; k++) needs_[id[k]] |= side;
  }

  // 3. The marked vertices' attributes: lit colours (Gouraud, flat: the chapter's I at each
  // vertex), the fill as is (unlit), or what Phong shading lights per pixel.
  const shading::MaterialParams material = st.material;
  ProbeCapture* probe = lit && !phong ? f.probe : nullptr;  // probe.h: where each vertex colour was lit
  if (probe) probe->vertices.resize(f.vertices.size());
  workers_->forRanges(n, 2048, [&](size_t b, size_t e) {
    shading::MaterialParams mp = material;
    for (size_t k = b; k < e; k++) {
      if (!needs_[k]) continue;
      float* out = &f.attributes[attrBase + k * size_t(na) * size_t(sides)];
      const size_t i = meshId(k);
      const vec4 kd = g ? vec4(g->colors[4 * i], g->colors[4 * i + 1], g->colors[4 * i + 2], g->colors[4 * i + 3]) : m.fill;
      const vec3 ka = g ? vec3(g->ambients[3 * i], g->ambients[3 * i + 1], g->ambients[3 * i + 2]) : m.ambient;
      if (!lit) {  // p3d_unlit.vert
        for (int c = 0; c < 4; c++) out[c] = kd[c];
        continue;
      }
      // Flat shading lights the triangle's centroid (the same for its three copies).
      const vec3 P = flat ? vec3(transformPoint(dc.modelview, mesh.centroids[3 * i], mesh.centroids[3 * i + 1],
                                                mesh.centroids[3 * i + 2]))
                          : eye_[k];
      const vec3 nRaw = transform(dc.normalMatrix, &mesh.normals[3 * i]);
      if (phong) {  // p3d_phong.vert: P and the normal as they are, interpolated per pixel
        const float v[13] = {P.x, P.y, P.z, nRaw.x, nRaw.y, nRaw.z, kd.r, kd.g, kd.b, kd.a, ka.r, ka.g, ka.b};
        std::copy_n(v, na, out);
        continue;
      }
      mp.kd = kd, mp.ka = ka;
      const vec3 N = unitNormal(nRaw, P);
      auto light = [&](float* o, vec3 normal) {
        const vec3 c = shading::shadePoint(mp, st.lights, st.lightCount, st.orthographic, P, normal);
        o[0] = c.r, o[1] = c.g, o[2] = c.b, o[3] = kd.a;
      };
      if (probe) probe->vertices[base + k] = {true, flat, P, N, kd, ka};
      if (needs_[k] & 1 || !st.twoSided) light(out, N);
      if (st.twoSided && needs_[k] & 2) light(out + na, -N);  // back faces are lit with -N
    }
  });

  // 4. The triangles that cross a clip plane, cut there, in their place in the draw's order.
  if (!clipped.empty()) {
    std::vector<Triangle> kept(f.triangles.begin() + long(firstTriangle), f.triangles.end());
    f.triangles.resize(firstTriangle);
    size_t next = 0;
    for (size_t i = 0; i < clipped.size(); i++) {
      for (; next < clippedAt[i] - firstTriangle; next++) f.triangles.push_back(kept[next]);
      const uint32_t* id = &meshTriangles[3 * size_t(clipped[i])];
      ClipVertex in[3];
      for (int k = 0; k < 3; k++) {
        in[k].clip = clip_[id[k]];
        std::copy_n(&f.attributes[attrBase + id[k] * size_t(na) * size_t(sides)], na * sides, in[k].attr);
      }
      clipTriangle(f, in, state, na * sides, dc.cullBackFaces);
    }
    for (; next < kept.size(); next++) f.triangles.push_back(kept[next]);
  }
  bin(f, firstTriangle);
}


// A few vertices in clip space and triangles over them (strokes, points, glyphs): to the
// window, clipped where needed, added to the frame in order.
void Geometry::emit(Frame& f, const ClipVertex* verts, int count, const uint32_t* tris, int ntris, uint32_t state,
                    int attributes) {
  uint32_t ids[6];
  uint8_t codes[6];
  for (int i = 0; i < count; i++) {
    codes[i] = outcode(verts[i].clip, guardX_, guardY_);
    if (codes[i]) continue;
    ids[i] = addVertex(f, verts[i].clip, attributes, 1);
    std::copy_n(verts[i].attr, attributes, &f.attributes[f.vertices[ids[i]].attr]);
  }
  for (int t = 0; t < ntris; t++) {
    const uint32_t* k = &tris[3 * t];
    if (codes[k[0]] & codes[k[1]] & codes[k[2]]) continue;
    if (codes[k[0]] | codes[k[1]] | codes[k[2]]) {
      const ClipVertex in[3] = {verts[k[0]], verts[k[1]], verts[k[2]]};
      clipTriangle(f, in, state, attributes, false);
      continue;
    }
    const uint32_t v[3] = {ids[k[0]], ids[k[1]], ids[k[2]]};
    addTriangle(f, v, state, false);
  }
}

}  // namespace p3d::cpu
