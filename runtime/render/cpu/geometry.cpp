// geometry.cpp - the vertex stage (see geometry.h).
//
// Float throughout, as the shaders. This file is built with -ffp-contract=off: a product and a
// sum stay two roundings (no fused multiply-add), as llvmpipe runs the GLSL, so that window
// positions, and with them the snapped corners coverage is decided from, are GL's bit for bit.
#include "geometry.h"

#include <algorithm>
#include <cmath>

#include "probe.h"

namespace p3d::cpu {

namespace {

using glm::vec2;
using glm::vec3;
using glm::vec4;

// The shaders' matrix times vector as llvmpipe evaluates it: column by column, left to right.
// For `modelview * vec4(position, 1.0)` the product by 1 is dropped.
vec4 transformPoint(const glm::mat4& m, float x, float y, float z) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * x + m[1][i] * y + m[2][i] * z + m[3][i];
  return r;
}
vec4 transform(const glm::mat4& m, vec4 v) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z + m[3][i] * v.w;
  return r;
}
vec3 transform(const glm::mat3& m, const float* v) {
  vec3 r;
  for (int i = 0; i < 3; i++) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
  return r;
}
// gl_Position = projection * (modelview * vec4(position, 1.0)).
vec4 toClip(const DrawCall& dc, const float* p, vec3* eye = nullptr) {
  const vec4 e = transformPoint(dc.modelview, p[0], p[1], p[2]);
  if (eye) *eye = vec3(e);
  return transform(dc.projection, e);
}

// Snapped to 1/256 pixel as llvmpipe's setup does: the float product, rounded to nearest even
// (the float trick, inline, where |v * 256| < 2^22).
int32_t snap(float v) {
  const float t = v * float(kSubpixel);
  if (std::fabs(t) < 4194304.0f) return int32_t((t + 12582912.0f) - 12582912.0f);
  return int32_t(std::lrint(std::clamp(t, -1e9f, 1e9f)));
}

// Which clip planes a vertex is outside of: near (z < -w), far (z > w), and the guard band
// beyond the window's edges (there a triangle is cut, so window positions stay small enough
// for the rasteriser's integers). Not finite: outside everything (the triangle is dropped).
enum : uint8_t { kNear = 1, kFar = 2, kLeft = 4, kRight = 8, kBottom = 16, kTop = 32, kAll = 63 };
uint8_t outcode(vec4 c, float gx, float gy) {
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))) return kAll;
  uint8_t o = 0;
  if (c.z < -c.w) o |= kNear;
  if (c.z > c.w) o |= kFar;
  if (c.x < -gx * c.w) o |= kLeft;
  if (c.x > gx * c.w) o |= kRight;
  if (c.y < -gy * c.w) o |= kBottom;
  if (c.y > gy * c.w) o |= kTop;
  return o;
}
float planeDistance(int plane, vec4 c, float gx, float gy) {
  switch (plane) {
    case 0: return c.z + c.w;
    case 1: return c.w - c.z;
    case 2: return c.x + gx * c.w;
    case 3: return gx * c.w - c.x;
    case 4: return c.y + gy * c.w;
    default: return gy * c.w - c.y;
  }
}

// p3d_light.vert's normal: the transformed normal made unit, or where the modelview flattened
// it to nothing the direction toward the eye.
vec3 unitNormal(vec3 n, vec3 eye) {
  const float len = glm::length(n), elen = glm::length(eye);
  const vec3 toEye = elen > 0.0f ? -eye / elen : vec3(0, 0, 1);
  return len > 0.0f ? n / len : toEye;
}

bool translucent(const std::vector<float>& rgba) {
  for (size_t i = 3; i < rgba.size(); i += 4)
    if (!(rgba[i] >= 1.0f)) return true;
  return false;
}

}  // namespace

struct Geometry::ClipVertex {
  vec4 clip;
  float attr[2 * kMaxAttributes];
};

void Geometry::init(int width, int height, const SamplePattern& pattern, Workers& workers) {
  w_ = width, h_ = height, pattern_ = pattern, workers_ = &workers;
  halfW_ = 0.5f * float(width), halfH_ = 0.5f * float(height);
  // Window positions within 8192 pixels of the window's edges.
  guardX_ = 1.0f + 8192.0f / halfW_, guardY_ = 1.0f + 8192.0f / halfH_;
}

// A vertex with its window position (the viewport transform as llvmpipe computes it) and
// room for `sides` sets of `attributes` floats.
uint32_t Geometry::addVertex(Frame& f, vec4 clip, int attributes, int sides) {
  RasterVertex v;
  const float iw = 1.0f / clip.w;
  v.x = clip.x * iw * halfW_ + halfW_;
  v.y = clip.y * iw * halfH_ + halfH_;
  v.z = clip.z * iw * 0.5f + 0.5f;
  v.invW = iw;
  v.sx = snap(v.x), v.sy = snap(v.y);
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
      const float iw = 1.0f / c.w;
      v.x = c.x * iw * halfW_ + halfW_;
      v.y = c.y * iw * halfH_ + halfH_;
      v.z = c.z * iw * 0.5f + 0.5f;
      v.invW = iw;
      v.sx = snap(v.x), v.sy = snap(v.y);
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

namespace {

// PGL.STROKE_DISPLACEMENT: strokes and points move 0.1 % toward the eye so that an outline
// wins the depth test against its own fill; under ortho() only the depth moves.
vec3 displacement(const DrawCall& dc) {
  const bool ortho = dc.projection[2][3] == 0.0f;
  return ortho ? vec3(1.0f, 1.0f, 0.999f) : vec3(0.999f);
}
vec4 displacedClip(const DrawCall& dc, const float* p, vec3 d) {
  const vec4 e = transformPoint(dc.modelview, p[0], p[1], p[2]);
  return transform(dc.projection, vec4(e.x * d.x, e.y * d.y, e.z * d.z, 1.0f));
}

DrawState unlitState(bool blend) {
  DrawState st;
  st.shading = Shading::Interpolated;
  st.attributes = 4;
  st.blend = blend;
  return st;
}

}  // namespace

void Geometry::strokes(const DrawCall& dc, Frame& f) {
  const ImmediateGeometry& g = *dc.immediate;
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(unlitState(translucent(g.lineColors)));
  const size_t first = f.triangles.size();
  const vec3 d = displacement(dc);
  const vec2 halfVp(halfW_, halfH_);
  for (int s = 0; s < g.segmentCount(); s++) {
    // p3d_stroke.vert for the quad's four corners: A+, A-, B+, B- (the segment's two ends,
    // each pushed strokeWeight / 2 pixels to either side of the projected segment).
    ClipVertex q[4];
    for (int k = 0; k < 4; k++) {
      const bool atA = k < 2;
      const int end = 2 * s + (atA ? 0 : 1), other = 2 * s + (atA ? 1 : 0);
      vec4 p = displacedClip(dc, &g.linePositions[size_t(3 * end)], d);
      vec4 o = displacedClip(dc, &g.linePositions[size_t(3 * other)], d);
      const float side = (k == 0 || k == 3) ? 1.0f : -1.0f, weight = g.lineWeights[size_t(end)];
      const float eps = 1e-5f;
      // An end behind the eye would flip the direction on screen: cut the segment at w = eps.
      if (p.w < eps && o.w < eps) {
        p = vec4(2.0f, 2.0f, 2.0f, 1.0f);
      } else {
        if (p.w < eps) p = glm::mix(p, o, (eps - p.w) / (o.w - p.w));
        if (o.w < eps) o = glm::mix(o, p, (eps - o.w) / (p.w - o.w));
        const vec2 t = vec2(o) / o.w * halfVp - vec2(p) / p.w * halfVp;
        const float len = glm::length(t);
        const vec2 perp = len > 0.0f ? vec2(-t.y, t.x) / len : vec2(0.0f);
        const vec2 offset = perp * (side * 0.5f * weight);
        p = p + vec4(offset / halfVp * p.w, 0.0f, 0.0f);
      }
      q[k].clip = p;
      std::copy_n(&g.lineColors[size_t(4 * end)], 4, q[k].attr);
    }
    const uint32_t tris[6] = {0, 2, 3, 0, 3, 1};
    emit(f, q, 4, tris, 2, state, 4);
  }
  bin(f, first);
}

void Geometry::points(const DrawCall& dc, Frame& f) {
  const ImmediateGeometry& g = *dc.immediate;
  DrawState st = unlitState(translucent(g.pointColors));
  st.roundPoints = g.roundPoints;
  st.attributes = g.roundPoints ? 6 : 4;
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(st);
  const size_t first = f.triangles.size();
  const vec3 d = displacement(dc);
  const float cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < g.pointCount(); i++) {
    // p3d_point.vert: a square of strokeWeight pixels about the projected point.
    const vec4 p = displacedClip(dc, &g.pointPositions[size_t(3 * i)], d);
    const float weight = g.pointWeights[size_t(i)];
    ClipVertex q[4];
    for (int k = 0; k < 4; k++) {
      const vec2 offset = vec2(cx[k], cy[k]) * (0.5f * weight);
      q[k].clip = p + vec4(offset / (0.5f * vec2(float(w_), float(h_))) * p.w, 0.0f, 0.0f);
      std::copy_n(&g.pointColors[size_t(4 * i)], 4, q[k].attr);
      q[k].attr[4] = cx[k], q[k].attr[5] = cy[k];
    }
    const uint32_t tris[6] = {0, 1, 2, 0, 2, 3};
    emit(f, q, 4, tris, 2, state, st.attributes);
  }
  bin(f, first);
}

// --- GL_LINES, as llvmpipe rasterises them (its lp_setup_line.c) ---
// A line of width 1 becomes a quad whose four snapped corners are given here; the quad is then
// two triangles sharing a diagonal, which together cover exactly the quad's samples (the fill
// rule gives a sample on the diagonal to one of them). Multisampled: GL's rectangle of width 1
// along the segment. Single-sampled: the "diamond exit" rule's quad (a pixel is drawn where the
// segment leaves the diamond around its centre), with llvmpipe's end adjustments.
namespace {

bool sign(float x) { return x >= 0; }
float fracf(float f) { return f - std::floor(f); }
int32_t snapRound(float a) { return int32_t(std::lrint(float(kSubpixel) * a)); }  // util_iround

// Corners in 1/256 pixel, in this renderer's convention (the pixel's corner at 0), and which
// end (0: v1, 1: v2) each corner belongs to.
bool lineCorners(vec3 v1, vec3 v2, bool rectangular, int32_t x[4], int32_t y[4], int end[4]) {
  const float dx = v1.x - v2.x, dy = v1.y - v2.y;
  const float area = dx * dx + dy * dy;
  if (area == 0) return false;
  const float po = 0.5f;  // llvmpipe's pixel_offset for GL (pixel centres at .5); undone below
  const int32_t back = kSubpixel / 2;
  end[0] = 0, end[1] = 1, end[2] = 1, end[3] = 0;
  if (rectangular) {
    const float scale = 0.5f / std::sqrt(area);
    const int32_t tx = snapRound(-dy * scale), ty = snapRound(dx * scale);
    x[0] = snapRound(v1.x - po) - tx, x[1] = snapRound(v2.x - po) - tx;
    x[2] = snapRound(v2.x - po) + tx, x[3] = snapRound(v1.x - po) + tx;
    y[0] = snapRound(v1.y - po) - ty, y[1] = snapRound(v2.y - po) - ty;
    y[2] = snapRound(v2.y - po) + ty, y[3] = snapRound(v1.y - po) + ty;
  } else {
    float xo = 0, yo = 0, xoEnd = 0, yoEnd = 0;
    const float x1diff = v1.x - std::floor(v1.x) - 0.5f, y1diff = v1.y - std::floor(v1.y) - 0.5f;
    float x2diff = v2.x - std::floor(v2.x) - 0.5f, y2diff = v2.y - std::floor(v2.y) - 0.5f;
    const int32_t halfWidth = kSubpixel / 2;
    bool drawStart, drawEnd, willStart, willEnd;
    bool swapped = false;
    if (std::fabs(dx) >= std::fabs(dy)) {  // x-major
      const float dydx = dy / dx;
      if (y2diff == -0.5f && dy < 0.0f) y2diff = 0.5f;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) drawStart = true;
      else if (sign(x1diff) == sign(-dx)) drawStart = false;
      else if (sign(-y1diff) != sign(dy)) drawStart = true;
      else {
        const float yi = fracf(v1.y) + x1diff * dydx;
        drawStart = yi < 1.0f && yi > 0.0f;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) drawEnd = false;
      else if (sign(x2diff) != sign(-dx)) drawEnd = false;
      else if (sign(-y2diff) == sign(dy)) drawEnd = true;
      else {
        const float yi = fracf(v2.y) + x2diff * dydx;
        drawEnd = yi < 1.0f && yi > 0.0f;
      }
      if (dx < 0.0f) {
        swapped = true;
        willStart = x1diff <= 0.f;
        if (willStart != drawStart) xoEnd = -x1diff - 0.5f, yoEnd = xoEnd * dydx;
        willEnd = x2diff > 0.f;
        if (willEnd != drawEnd) xo = -x2diff - 0.5f, yo = xo * dydx;
      } else {
        willStart = x1diff > 0.f;
        if (willStart != drawStart) xo = -x1diff + 0.5f, yo = xo * dydx;
        willEnd = x2diff <= 0.f;
        if (willEnd != drawEnd) xoEnd = -x2diff + 0.5f, yoEnd = xoEnd * dydx;
      }
      const vec3 a = swapped ? v2 : v1, b = swapped ? v1 : v2;
      x[0] = snapRound(a.x + xo - po), x[1] = snapRound(b.x + xoEnd - po);
      x[2] = snapRound(b.x + xoEnd - po), x[3] = snapRound(a.x + xo - po);
      y[0] = snapRound(a.y + yo - po) - halfWidth, y[1] = snapRound(b.y + yoEnd - po) - halfWidth;
      y[2] = snapRound(b.y + yoEnd - po) + halfWidth, y[3] = snapRound(a.y + yo - po) + halfWidth;
    } else {  // y-major
      const float dxdy = dx / dy;
      if (x2diff == -0.5f && dx < 0.0f) x2diff = 0.5f;
      if (std::fabs(x1diff) + std::fabs(y1diff) < 0.5f) drawStart = true;
      else if (sign(-y1diff) == sign(dy)) drawStart = false;
      else if (sign(x1diff) != sign(-dx)) drawStart = true;
      else {
        const float xi = fracf(v1.x) + y1diff * dxdy;
        drawStart = xi < 1.0f && xi > 0.0f;
      }
      if (std::fabs(x2diff) + std::fabs(y2diff) < 0.5f) drawEnd = false;
      else if (sign(-y2diff) != sign(dy)) drawEnd = false;
      else if (sign(x2diff) == sign(-dx)) drawEnd = true;
      else {
        const float xi = fracf(v2.x) + y2diff * dxdy;
        drawEnd = xi < 1.0f && xi >= 0.0f;
      }
      if (dy > 0.0f) {
        swapped = true;
        willStart = y1diff > 0.f, willEnd = y2diff <= 0.f;
        if (willStart != drawStart) yoEnd = -y1diff + 0.5f, xoEnd = yoEnd * dxdy;
        if (willEnd != drawEnd) yo = -y2diff + 0.5f, xo = yo * dxdy;
      } else {
        willStart = y1diff <= 0.f, willEnd = y2diff > 0.f;
        if (willStart != drawStart) yo = -y1diff - 0.5f, xo = yo * dxdy;
        if (willEnd != drawEnd) yoEnd = -y2diff - 0.5f, xoEnd = yoEnd * dxdy;
      }
      const vec3 a = swapped ? v2 : v1, b = swapped ? v1 : v2;
      x[0] = snapRound(a.x + xo - po) - halfWidth, x[1] = snapRound(b.x + xoEnd - po) - halfWidth;
      x[2] = snapRound(b.x + xoEnd - po) + halfWidth, x[3] = snapRound(a.x + xo - po) + halfWidth;
      y[0] = snapRound(a.y + yo - po), y[1] = snapRound(b.y + yoEnd - po);
      y[2] = snapRound(b.y + yoEnd - po), y[3] = snapRound(a.y + yo - po);
    }
    if (swapped) end[0] = 1, end[1] = 0, end[2] = 0, end[3] = 1;
  }
  for (int k = 0; k < 4; k++) x[k] += back, y[k] += back;
  return true;
}

}  // namespace

void Geometry::lineQuad(Frame& f, vec4 a, vec4 b, uint32_t state, uint32_t colour) {
  // Clip the segment to the near and far planes and the guard band (t along a -> b).
  float t0 = 0, t1 = 1;
  for (int plane = 0; plane < 6; plane++) {
    const float da = planeDistance(plane, a, guardX_, guardY_), db = planeDistance(plane, b, guardX_, guardY_);
    if (!(da >= 0) && !(db >= 0)) return;
    if (da < 0) t0 = std::max(t0, da / (da - db));
    else if (db < 0) t1 = std::min(t1, da / (da - db));
  }
  if (!(t0 < t1) || !std::isfinite(t0) || !std::isfinite(t1)) return;
  const vec4 p = t0 > 0 ? a + t0 * (b - a) : a, q = t1 < 1 ? a + t1 * (b - a) : b;
  auto window = [&](vec4 c) {
    const float iw = 1.0f / c.w;
    return vec3(c.x * iw * halfW_ + halfW_, c.y * iw * halfH_ + halfH_, c.z * iw * 0.5f + 0.5f);
  };
  const vec3 w1 = window(p), w2 = window(q);
  int32_t x[4], y[4];
  int end[4];
  if (!lineCorners(w1, w2, pattern_.count > 1, x, y, end)) return;
  uint32_t ids[4];
  for (int k = 0; k < 4; k++) {
    RasterVertex v;
    v.sx = x[k], v.sy = y[k];
    v.x = float(x[k]) / kSubpixel, v.y = float(y[k]) / kSubpixel;
    v.z = end[k] ? w2.z : w1.z;
    v.attr = colour;
    f.vertices.push_back(v);
    ids[k] = uint32_t(f.vertices.size() - 1);
  }
  const uint32_t t[2][3] = {{ids[0], ids[1], ids[2]}, {ids[0], ids[2], ids[3]}};
  addTriangle(f, t[0], state, false);
  addTriangle(f, t[1], state, false);
}

void Geometry::meshLines(const DrawCall& dc, Frame& f) {
  const Mesh& mesh = *dc.strokeMesh;
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(unlitState(!(dc.material.stroke.a >= 1.0f)));
  const uint32_t colour = uint32_t(f.attributes.size());  // one colour for every corner
  for (int c = 0; c < 4; c++) f.attributes.push_back(dc.material.stroke[c]);
  const size_t first = f.triangles.size();
  const vec3 d = displacement(dc);
  const size_t n = size_t(mesh.vertexCount());
  for (size_t i = 0; i + 1 < mesh.lines.size(); i += 2) {
    const uint32_t a = mesh.lines[i], b = mesh.lines[i + 1];
    if (a >= n || b >= n) continue;
    // p3d_line.vert: eyePos.xyz *= displacement; gl_Position = projection * eyePos.
    lineQuad(f, displacedClip(dc, &mesh.positions[3 * a], d), displacedClip(dc, &mesh.positions[3 * b], d), state,
             colour);
  }
  bin(f, first);
}

void Geometry::glyphs(const GlyphBatch& b, Frame& f) {
  DrawState st;
  st.shading = Shading::Glyph;
  st.attributes = 2;
  st.blend = true;
  st.depthTest = st.depthWrite = false;  // on top (gl_text.cpp disables the depth test)
  st.atlas = b.atlas;
  st.colour = b.color;
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(st);
  const size_t first = f.triangles.size();
  DrawCall dc;
  dc.modelview = b.modelview, dc.projection = b.projection;
  for (size_t i = 0; i + 30 <= b.vertices.size(); i += 30) {  // a glyph: 6 vertices of x, y, z, u, v
    ClipVertex q[6];
    for (int k = 0; k < 6; k++) {
      const float* v = &b.vertices[i + size_t(5 * k)];
      q[k].clip = toClip(dc, v);
      q[k].attr[0] = v[3], q[k].attr[1] = v[4];
    }
    const uint32_t tris[6] = {0, 1, 2, 3, 4, 5};
    emit(f, q, 6, tris, 2, state, 2);
  }
  bin(f, first);
}

}  // namespace p3d::cpu
