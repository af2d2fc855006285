// lines.cpp - the vertex stage of what P3D draws unlit in screen space (see geometry.h):
// beginShape() outlines and line() as quads of strokeWeight pixels (P3D's line shader),
// point() as squares or discs, sphere()/box() outlines as GL_LINES the way llvmpipe sets them
// up, and text() as glyph quads on top.
#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "vertex_math.h"

namespace p3d::cpu {

using glm::vec2;
using glm::vec3;
using glm::vec4;
using namespace vmath;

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

// hint(DISABLE_DEPTH_TEST) / hint(DISABLE_DEPTH_MASK) (contract C4): the draw's own flags.
DrawState unlitState(const DrawCall& dc, bool blend) {
  DrawState st;
  st.shading = Shading::Interpolated;
  st.attributes = 4;
  st.blend = blend;
  st.depthTest = dc.depthTest, st.depthWrite = dc.depthWrite;
  return st;
}

}  // namespace

void Geometry::strokes(const DrawCall& dc, Frame& f) {
  const ImmediateGeometry& g = *dc.immediate;
  const uint32_t state = uint32_t(f.states.size());
  f.states.push_back(unlitState(dc, translucent(g.lineColors)));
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
  DrawState st = unlitState(dc, translucent(g.pointColors));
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
  f.states.push_back(unlitState(dc, !(dc.material.stroke.a >= 1.0f)));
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
