// vertex_shapes.cpp - beginShape()/vertex()/normal()/endShape(), line(), point(),
// strokeWeight(), strokeCap(), applyMatrix(), pushStyle()/popStyle().
//
// P3D's rules (PGraphics / PGraphicsOpenGL):
// - vertex() takes the fill, stroke, strokeWeight, ambient and normal current at that call;
//   whether the shape is filled or stroked at all is decided at endShape() (tessellate()).
// - Normals: beginShape() resets normalMode to AUTO. With no normal() inside the shape,
//   endShape() computes each triangle's right-hand normal from its winding (calc*Normals);
//   once normal() is called, every vertex keeps the normal current when it was added (those
//   added before the first normal() keep the previous one: (0, 0, 1) at a frame start).
// - Strokes and points are never lit: screen-space quads of strokeWeight pixels.
// - bezierVertex(), quadraticVertex() and curveVertex() mark their first point with a code;
//   endShape() of a POLYGON turns them into the polyline P3D tessellates (core/shapes2d.h).
// The geometry is made once per call (core/tessellate.cpp) and goes to the renderer in one
// DrawCall that owns it (DrawCall::immediate). The 2D primitives (shapes_2d.cpp) come here too.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "../core/shapes2d.h"
#include "../core/tessellate.h"
#include "api_util.h"
#include "modelview.h"
#include "processing.h"
#include "shape_emit.h"

using p3d::ctx;
using p3d::api::num;

namespace {

constexpr float kMaxStrokeWeight = 1024;  // pixels; beyond, a line covers any window anyway
constexpr size_t kMaxStyleStack = 64;     // PGraphics.STYLE_STACK_DEPTH

const char* kindName(int kind) {
  switch (kind) {
    case POINTS: return "POINTS";
    case LINES: return "LINES";
    case TRIANGLES: return "TRIANGLES";
    case TRIANGLE_STRIP: return "TRIANGLE_STRIP";
    case TRIANGLE_FAN: return "TRIANGLE_FAN";
    case QUADS: return "QUADS";
    case QUAD_STRIP: return "QUAD_STRIP";
    case POLYGON: return "POLYGON";
    default: return "?";
  }
}

bool finite3(float x, float y, float z) { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

void pushRGBA(std::vector<float>& v, const glm::vec4& c) { v.insert(v.end(), {c.r, c.g, c.b, c.a}); }
void pushXYZ(std::vector<float>& v, const glm::vec3& p) { v.insert(v.end(), {p.x, p.y, p.z}); }

// The DrawCall for immediate geometry with the state of this moment.
void submit(std::shared_ptr<p3d::ImmediateGeometry> g, bool filled, glm::vec4 maxFill, glm::vec3 maxAmbient) {
  auto& c = ctx();
  const auto& s = c.state;
  p3d::DrawCall dc;
  dc.modelview = s.modelview;
  dc.normalMatrix = p3d::normalMatrix(s.modelview);
  dc.projection = s.projection;
  dc.material = s.material;
  dc.material.hasFill = filled;
  dc.material.hasStroke = g->segmentCount() > 0 || g->pointCount() > 0;
  // The shader keeps only the light terms a material can produce (shader_cache.cpp): judge
  // them by the largest fill and ambient among the vertices, which carry their own colours.
  dc.material.fill = maxFill;
  dc.material.ambient = maxAmbient;
  dc.lights = s.lights;
  dc.depthTest = s.depthTest;
  dc.depthWrite = s.depthMask;
  dc.mesh = filled ? &g->fill : nullptr;
  dc.immediate = std::move(g);
  c.draw(dc);
}

}  // namespace

void beginShape() { beginShape(POLYGON); }

void beginShape(int kind) {
  auto& shape = ctx().state.shape;
  if (shape.open)
    p3d::warnOnce("beginShape:nested", "beginShape(): called again before endShape(); the unfinished shape is dropped");
  if (p3d::minimumVertices(kind) == 0) {
    p3d::warnOnce("beginShape:kind", "beginShape(" + std::to_string(kind) +
                                         "): not a shape kind (POINTS, LINES, TRIANGLES, TRIANGLE_FAN, "
                                         "TRIANGLE_STRIP, QUADS, QUAD_STRIP, POLYGON); using POLYGON");
    kind = POLYGON;
  }
  shape.reset();  // (its memory kept)
  shape.open = true;
  shape.kind = kind;
}

void vertex(float x, float y) { vertex(x, y, 0); }

void vertex(float x, float y, float z) {
  auto& s = ctx().state;
  if (!s.shape.open) {
    p3d::warnOnce("vertex:outside", "vertex(): called outside beginShape() and endShape(); ignored");
    return;
  }
  if (!finite3(x, y, z)) {
    p3d::warnOnce("vertex:nan", "vertex(" + num(x) + ", " + num(y) + ", " + num(z) +
                                    "): the coordinates must be finite numbers; this vertex is left out");
    return;
  }
  s.shape.vertices.push_back(p3d::api::currentVertex(x, y, z));
}

namespace {
// bezierVertex() and friends: P3D's bezierVertexCheck / curveVertexCheck, then the points with
// the code of the first one (expanded at endShape()).
bool curveAllowed(const char* call, bool needsVertex, std::initializer_list<float> v) {
  auto& shape = ctx().state.shape;
  if (!shape.open) {
    p3d::warnOnce(std::string(call) + ":outside", std::string(call) + "(): called outside beginShape() and endShape(); ignored");
    return false;
  }
  if (shape.kind != POLYGON) {
    p3d::warnOnce(std::string(call) + ":kind", std::string(call) +
                                                   "(): only in beginShape() or beginShape(POLYGON) (Processing "
                                                   "stops the sketch here); ignored");
    return false;
  }
  if (needsVertex && shape.vertices.empty()) {
    p3d::warnOnce(std::string(call) + ":first", std::string(call) +
                                                    "(): call vertex() once before it, for the curve's start; ignored");
    return false;
  }
  return p3d::api::finiteArgs(call, v);
}
void addCoded(int code, std::initializer_list<glm::vec3> points) {
  auto& vs = ctx().state.shape.vertices;
  bool first = true;
  for (const glm::vec3& p : points) {
    vs.push_back(p3d::api::currentVertex(p.x, p.y, p.z));
    vs.back().code = first ? code : p3d::kVertex;
    first = false;
  }
  // (the points after the first carry kVertex but are consumed by the first's code)
}
}  // namespace

void bezierVertex(float x2, float y2, float x3, float y3, float x4, float y4) {
  bezierVertex(x2, y2, 0, x3, y3, 0, x4, y4, 0);
}
void bezierVertex(float x2, float y2, float z2, float x3, float y3, float z3, float x4, float y4, float z4) {
  if (curveAllowed("bezierVertex", true, {x2, y2, z2, x3, y3, z3, x4, y4, z4}))
    addCoded(p3d::kBezierVertex, {{x2, y2, z2}, {x3, y3, z3}, {x4, y4, z4}});
}
void quadraticVertex(float cx, float cy, float x3, float y3) { quadraticVertex(cx, cy, 0, x3, y3, 0); }
void quadraticVertex(float cx, float cy, float cz, float x3, float y3, float z3) {
  if (curveAllowed("quadraticVertex", true, {cx, cy, cz, x3, y3, z3}))
    addCoded(p3d::kQuadraticVertex, {{cx, cy, cz}, {x3, y3, z3}});
}
void curveVertex(float x, float y) { curveVertex(x, y, 0); }
void curveVertex(float x, float y, float z) {
  if (curveAllowed("curveVertex", false, {x, y, z})) addCoded(p3d::kCurveVertex, {{x, y, z}});
}

void normal(float nx, float ny, float nz) {
  auto& s = ctx().state;
  float len = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!finite3(nx, ny, nz) || !(len > 0) || !std::isfinite(len)) {
    p3d::warnOnce("normal:zero", "normal(" + num(nx) + ", " + num(ny) + ", " + num(nz) +
                                     "): a normal needs a finite direction; ignored");
    return;
  }
  s.normal = {nx, ny, nz};  // not normalised here: the shader does it, as in P3D
  if (s.shape.open) s.shape.normalCalls++;
}

void endShape() { endShape(OPEN); }

void endShape(int mode) {
  auto& s = ctx().state;
  if (!s.shape.open) {
    p3d::warnOnce("endShape:without", "endShape(): called without beginShape(); ignored");
    return;
  }
  p3d::State::Shape shape;
  std::swap(shape, s.shape);  // closed now; its vertices are handed back at the end (memory kept)
  std::vector<p3d::State::ShapeVertex>& vs = shape.vertices;
  bool coded = false;
  for (const auto& v : vs) coded = coded || v.code != p3d::kVertex;
  if (coded) {  // POLYGON with curves: the polyline P3D tessellates, each point with its source's colours
    std::vector<glm::vec3> pos;
    std::vector<int> codes;
    for (const auto& v : vs) pos.push_back(v.position), codes.push_back(v.code);
    std::vector<p3d::State::ShapeVertex> out;
    for (const p3d::CurvePoint& c : p3d::expandCurves(pos, codes, s.bezierDetail, s.curveDetail, s.curveTightness)) {
      out.push_back(vs[c.source]);
      out.back().position = c.position;
      out.back().code = p3d::kVertex;
    }
    vs = std::move(out);
  }
  const int kind = shape.kind;
  const int n = int(vs.size());
  if (n < p3d::minimumVertices(kind)) {
    p3d::warnOnce(std::string("endShape:few:") + kindName(kind),
                  std::string("endShape(): beginShape(") + kindName(kind) + ") needs at least " +
                      std::to_string(p3d::minimumVertices(kind)) + " vertices, got " + std::to_string(n) +
                      "; nothing drawn");
    return;
  }
  p3d::api::emitShape(vs, kind, shape.normalCalls == 0, mode == CLOSE, nullptr);
  if (!s.shape.open) std::swap(s.shape.vertices, vs), s.shape.vertices.clear();  // for the next beginShape()
}

namespace p3d::api {

State::ShapeVertex currentVertex(float x, float y, float z) {
  const auto& s = ctx().state;
  const auto& m = s.material;
  return {{x, y, z}, s.normal, m.fill, m.stroke, m.ambient, s.strokeWeight};
}

void emitShape(const std::vector<State::ShapeVertex>& vs, int kind, bool autoNormals, bool close,
               const std::vector<uint32_t>* edges) {
  const auto& s = ctx().state;
  const auto& m = s.material;
  const int n = int(vs.size());
  auto g = std::make_shared<ImmediateGeometry>();
  g->roundPoints = s.strokeCap == ROUND;
  std::vector<glm::vec3> pos(static_cast<size_t>(n));
  for (int i = 0; i < n; i++) pos[size_t(i)] = vs[size_t(i)].position;

  // The fill.
  const bool fillKind = kind != POINTS && kind != LINES;
  glm::vec4 maxFill(0);
  glm::vec3 maxAmbient(0);
  bool filled = false;
  if (fillKind && m.hasFill) {
    Mesh& mesh = g->fill;
    mesh.triangles = shapeTriangles(kind, pos);
    mesh.positions.reserve(size_t(3 * n)), mesh.normals.reserve(size_t(3 * n));
    g->colors.reserve(size_t(4 * n)), g->ambients.reserve(size_t(3 * n));
    std::vector<glm::vec3> normals;
    if (autoNormals) {
      glm::vec3 fallback = newellNormal(pos);
      fallback = glm::length(fallback) > 0 ? glm::normalize(fallback) : glm::vec3(0, 0, 1);
      normals = p3d::autoNormals(pos, mesh.triangles, fallback);
    }
    for (int i = 0; i < n; i++) {
      const auto& v = vs[size_t(i)];
      pushXYZ(mesh.positions, v.position);
      pushXYZ(mesh.normals, autoNormals ? normals[size_t(i)] : v.normal);
      pushRGBA(g->colors, v.fill);
      pushXYZ(g->ambients, v.ambient);
      maxFill = glm::max(maxFill, v.fill);
      maxAmbient = glm::max(maxAmbient, v.ambient);
    }
    if (m.shadingMethod == ShadingMethod::Flat) makeFlatCopy(*g);
    filled = !g->fill.triangles.empty();
  }

  // The outline (or the lines, or the points), in each vertex's own stroke colour and weight.
  if (m.hasStroke) {
    if (kind == POINTS) {
      for (const auto& v : vs) {
        pushXYZ(g->pointPositions, v.position);
        pushRGBA(g->pointColors, v.stroke);
        g->pointWeights.push_back(v.strokeWeight);
      }
    } else {
      const std::vector<uint32_t> own = edges ? std::vector<uint32_t>() : shapeEdges(kind, n, close);
      for (uint32_t i : edges ? *edges : own) {
        pushXYZ(g->linePositions, vs[i].position);
        pushRGBA(g->lineColors, vs[i].stroke);
        g->lineWeights.push_back(vs[i].strokeWeight);
      }
      if (g->segmentCount() > 0) note2DStroke(s.strokeWeight);
    }
  }
  if (!filled && g->segmentCount() == 0 && g->pointCount() == 0) return;
  submit(std::move(g), filled, maxFill, maxAmbient);
}

}  // namespace p3d::api

void line(float x1, float y1, float x2, float y2) { line(x1, y1, 0, x2, y2, 0); }

void line(float x1, float y1, float z1, float x2, float y2, float z2) {
  const auto& s = ctx().state;
  if (!finite3(x1, y1, z1) || !finite3(x2, y2, z2)) {
    p3d::warnOnce("line:nan", "line(" + num(x1) + ", " + num(y1) + ", " + num(z1) + ", " + num(x2) + ", " + num(y2) +
                                  ", " + num(z2) + "): the coordinates must be finite numbers; not drawn");
    return;
  }
  if (!s.material.hasStroke) return;  // a line is all stroke
  p3d::api::note2DStroke(s.strokeWeight);
  auto g = std::make_shared<p3d::ImmediateGeometry>();
  g->linePositions = {x1, y1, z1, x2, y2, z2};
  pushRGBA(g->lineColors, s.material.stroke);
  pushRGBA(g->lineColors, s.material.stroke);
  g->lineWeights = {s.strokeWeight, s.strokeWeight};
  submit(std::move(g), false, glm::vec4(0), glm::vec3(0));
}

void point(float x, float y) { point(x, y, 0); }

void point(float x, float y, float z) {
  const auto& s = ctx().state;
  if (!finite3(x, y, z)) {
    p3d::warnOnce("point:nan", "point(" + num(x) + ", " + num(y) + ", " + num(z) +
                                   "): the coordinates must be finite numbers; not drawn");
    return;
  }
  if (!s.material.hasStroke) return;  // points take the stroke colour
  auto g = std::make_shared<p3d::ImmediateGeometry>();
  g->roundPoints = s.strokeCap == ROUND;  // Tessellator.tessellatePoints: round or square
  g->pointPositions = {x, y, z};
  pushRGBA(g->pointColors, s.material.stroke);
  g->pointWeights = {s.strokeWeight};
  submit(std::move(g), false, glm::vec4(0), glm::vec3(0));
}

void strokeWeight(float weight) {
  auto& s = ctx().state;
  if (!(weight > 0)) {  // also NaN
    p3d::warnOnce("strokeWeight:bad", "strokeWeight(" + num(weight) + "): the weight must be a positive number; " +
                                          "ignored (it stays " + num(s.strokeWeight) + ")");
    return;
  }
  if (weight > kMaxStrokeWeight) {
    p3d::warnOnce("strokeWeight:huge", "strokeWeight(" + num(weight) + "): more than " + num(kMaxStrokeWeight) +
                                           " pixels; using " + num(kMaxStrokeWeight));
    weight = kMaxStrokeWeight;
  }
  s.strokeWeight = weight;
}

void strokeJoin(int join) {
  if (join != MITER && join != BEVEL && join != ROUND) {
    p3d::warnOnce("strokeJoin:bad", "strokeJoin(" + std::to_string(join) + "): use MITER, BEVEL or ROUND; ignored");
    return;
  }
  ctx().state.strokeJoin = join;  // kept (pushStyle() saves it); P3D's 3D strokes do not use it
}

void strokeCap(int cap) {
  if (cap != SQUARE && cap != ROUND && cap != PROJECT) {
    p3d::warnOnce("strokeCap:bad", "strokeCap(" + std::to_string(cap) + "): use SQUARE, PROJECT or ROUND; ignored");
    return;
  }
  ctx().state.strokeCap = cap;
}

void applyMatrix(float n00, float n01, float n02, float n03, float n10, float n11, float n12, float n13,
                 float n20, float n21, float n22, float n23, float n30, float n31, float n32, float n33) {
  const float n[16] = {n00, n01, n02, n03, n10, n11, n12, n13, n20, n21, n22, n23, n30, n31, n32, n33};
  for (float v : n) {
    if (!std::isfinite(v)) {
      p3d::warnOnce("applyMatrix:nan", "applyMatrix(): every entry must be a finite number; ignored");
      return;
    }
  }
  // Processing gives the matrix row by row; glm stores it column by column (m[col][row]).
  glm::mat4 m;
  for (int r = 0; r < 4; r++)
    for (int c = 0; c < 4; c++) m[c][r] = n[4 * r + c];
  // PMatrix3D.apply: the new matrix acts first on the shape's coordinates
  p3d::setModelview("applyMatrix", "...", ctx().state.modelview * m);
}

void pushStyle() {
  auto& s = ctx().state;
  if (s.styleStack.size() >= kMaxStyleStack) {
    p3d::warnOnce("pushStyle:overflow", "pushStyle(): too many calls (more than 64 without popStyle()); ignored");
    return;
  }
  s.styleStack.push_back({s.material, s.strokeWeight, s.strokeCap, s.strokeJoin, s.rectMode, s.ellipseMode,
                          s.colorMode, s.text});
}

void popStyle() {
  auto& s = ctx().state;
  if (s.styleStack.empty()) {
    p3d::warnOnce("popStyle:underflow", "popStyle(): missing a pushStyle() to go with it; ignored");
    return;
  }
  bool setAmbient = s.material.setAmbient;  // PGraphicsOpenGL.popStyle keeps the flag as it is
  s.material = s.styleStack.back().material;
  s.material.setAmbient = setAmbient;
  const auto& top = s.styleStack.back();
  s.strokeWeight = top.strokeWeight;
  s.strokeCap = top.strokeCap;
  s.strokeJoin = top.strokeJoin;
  s.rectMode = top.rectMode;
  s.ellipseMode = top.ellipseMode;
  s.colorMode = top.colorMode;
  s.text = top.text;
  s.styleStack.pop_back();
}
