// shapes_2d.cpp - rect(), square(), ellipse(), circle(), arc(), triangle(), quad(),
// rectMode(), ellipseMode() (Processing's "Shape: 2D Primitives" and "Attributes").
//
// The argument handling is PGraphics's (modes, negative sizes, arc angles); the vertices are
// P3D's (core/shapes2d.h), lit with the current normal() like any P3D shape (normalMode
// SHAPE: no normals computed from the winding). Each becomes one DrawCall (shape_emit.h).
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "../core/shapes2d.h"
#include "api_util.h"
#include "processing.h"
#include "shape_emit.h"

using p3d::ctx;
using p3d::api::args;
using p3d::api::finiteArgs;

namespace {

constexpr float kFloatEps = 1.1920929e-7f;  // PGL.FLOAT_EPS: PGraphicsOpenGL.nonZero's bound

void draw(const p3d::Primitive& p, bool close, bool explicitEdges) {
  std::vector<p3d::State::ShapeVertex> vs;
  vs.reserve(p.points.size());
  for (const glm::vec3& q : p.points) vs.push_back(p3d::api::currentVertex(q.x, q.y, q.z));
  p3d::api::emitShape(vs, p.kind, false, close, explicitEdges ? &p.edges : nullptr);
}

bool visible() {
  const auto& m = ctx().state.material;
  return m.hasFill || m.hasStroke;
}

// PGraphics.rect's corners from its four arguments and rectMode(), ordered so x1 <= x2.
void rectCorners(float& a, float& b, float& c, float& d) {
  switch (ctx().state.rectMode) {
    case CORNERS: break;
    case CORNER: c += a, d += b; break;
    case RADIUS: {
      float hr = c, vr = d;
      c = a + hr, d = b + vr, a -= hr, b -= vr;
      break;
    }
    case CENTER: {
      float hr = c / 2.0f, vr = d / 2.0f;
      c = a + hr, d = b + vr, a -= hr, b -= vr;
      break;
    }
    default: break;
  }
  if (a > c) std::swap(a, c);
  if (b > d) std::swap(b, d);
}

// PGraphics.ellipse / arc: the bounding box (x, y, w, h) from the arguments and ellipseMode().
void ellipseBox(float a, float b, float c, float d, float& x, float& y, float& w, float& h) {
  x = a, y = b, w = c, h = d;
  switch (ctx().state.ellipseMode) {
    case CORNERS: w = c - a, h = d - b; break;
    case RADIUS: x = a - c, y = b - d, w = c * 2, h = d * 2; break;
    case CENTER: x = a - c / 2.0f, y = b - d / 2.0f; break;  // (DIAMETER is the same mode)
    default: break;
  }
}

int accuracyFor(float x, float y, float w, float h) {
  return p3d::ellipseAccuracy(screenX(x, y), screenY(x, y), screenX(x + w, y + h), screenY(x + w, y + h));
}

bool modeOk(const char* call, int mode) {
  if (mode == CORNER || mode == CORNERS || mode == CENTER || mode == RADIUS) return true;
  p3d::warnOnce(std::string(call) + ":mode", std::string(call) + "(" + std::to_string(mode) +
                                                 "): use CORNER, CORNERS, CENTER or RADIUS; ignored");
  return false;
}

}  // namespace

void rectMode(int mode) {
  if (modeOk("rectMode", mode)) ctx().state.rectMode = mode;
}
void ellipseMode(int mode) {
  if (modeOk("ellipseMode", mode)) ctx().state.ellipseMode = mode;
}

void triangle(float x1, float y1, float x2, float y2, float x3, float y3) {
  if (!finiteArgs("triangle", {x1, y1, x2, y2, x3, y3}) || !visible()) return;
  p3d::Primitive p;
  p.kind = TRIANGLES;
  p.points = {{x1, y1, 0}, {x2, y2, 0}, {x3, y3, 0}};
  draw(p, false, false);
}

void quad(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4) {
  if (!finiteArgs("quad", {x1, y1, x2, y2, x3, y3, x4, y4}) || !visible()) return;
  p3d::Primitive p;
  p.kind = QUADS;
  p.points = {{x1, y1, 0}, {x2, y2, 0}, {x3, y3, 0}, {x4, y4, 0}};
  draw(p, false, false);
}

void rect(float a, float b, float c, float d) {
  if (!finiteArgs("rect", {a, b, c, d})) return;
  rectCorners(a, b, c, d);
  quad(a, b, c, b, c, d, a, d);  // PGraphics.rectImpl
}

void rect(float a, float b, float c, float d, float r) { rect(a, b, c, d, r, r, r, r); }

void rect(float a, float b, float c, float d, float tl, float tr, float br, float bl) {
  if (!finiteArgs("rect", {a, b, c, d, tl, tr, br, bl}) || !visible()) return;
  if (tl < 0 || tr < 0 || br < 0 || bl < 0) {
    // Processing would draw the corner's curve outwards (a bulge); a radius is a length.
    p3d::warnOnce("rect:radius", "rect(" + args({a, b, c, d, tl, tr, br, bl}) +
                                     "): corner radii must be 0 or more; negative ones are drawn as 0");
    tl = std::fmax(tl, 0), tr = std::fmax(tr, 0), br = std::fmax(br, 0), bl = std::fmax(bl, 0);
  }
  rectCorners(a, b, c, d);
  const float maxRounding = std::fmin((c - a) / 2, (d - b) / 2);
  tl = std::fmin(tl, maxRounding), tr = std::fmin(tr, maxRounding);
  br = std::fmin(br, maxRounding), bl = std::fmin(bl, maxRounding);
  // InGeometry.addRect: clockwise from the top right, a quadratic curve round each rounded
  // corner; beginShape(POLYGON) ... endShape(CLOSE).
  auto nonZero = [](float v) { return kFloatEps <= std::fabs(v); };
  std::vector<glm::vec3> pos;
  std::vector<int> codes;
  auto vertex = [&](float x, float y) { pos.push_back({x, y, 0}), codes.push_back(p3d::kVertex); };
  auto quadratic = [&](float cx, float cy, float x, float y) {
    pos.push_back({cx, cy, 0}), codes.push_back(p3d::kQuadraticVertex);
    pos.push_back({x, y, 0}), codes.push_back(p3d::kVertex);
  };
  if (nonZero(tr)) vertex(c - tr, b), quadratic(c, b, c, b + tr);
  else vertex(c, b);
  if (nonZero(br)) vertex(c, d - br), quadratic(c, d, c - br, d);
  else vertex(c, d);
  if (nonZero(bl)) vertex(a + bl, d), quadratic(a, d, a, d - bl);
  else vertex(a, d);
  if (nonZero(tl)) vertex(a, b + tl), quadratic(a, b, a + tl, b);
  else vertex(a, b);
  const auto& s = ctx().state;
  p3d::Primitive p;
  p.kind = POLYGON;
  for (const p3d::CurvePoint& q : p3d::expandCurves(pos, codes, s.bezierDetail, s.curveDetail, s.curveTightness))
    p.points.push_back(q.position);
  draw(p, true, false);
}

void square(float x, float y, float extent) { rect(x, y, extent, extent); }

void ellipse(float a, float b, float c, float d) {
  if (!finiteArgs("ellipse", {a, b, c, d}) || !visible()) return;
  float x, y, w, h;
  ellipseBox(a, b, c, d, x, y, w, h);
  if (w < 0) x += w, w = -w;  // PGraphics.ellipse undoes negative sizes
  if (h < 0) y += h, h = -h;
  p3d::Primitive p = p3d::ellipsePrimitive(x, y, w, h, accuracyFor(x, y, w, h), ctx().state.material.hasFill);
  draw(p, false, true);
}

void circle(float x, float y, float extent) { ellipse(x, y, extent, extent); }

void arc(float a, float b, float c, float d, float start, float stop) { arc(a, b, c, d, start, stop, 0); }

void arc(float a, float b, float c, float d, float start, float stop, int mode) {
  if (!finiteArgs("arc", {a, b, c, d, start, stop}) || !visible()) return;
  if (mode != 0 && mode != OPEN && mode != CHORD && mode != PIE) {
    p3d::warnOnce("arc:mode", "arc(): the mode " + std::to_string(mode) + " is not OPEN, CHORD or PIE; drawing the default");
    mode = 0;
  }
  float x, y, w, h;
  ellipseBox(a, b, c, d, x, y, w, h);
  if (!(stop > start)) return;  // PGraphics.arc ignores empty and reversed arcs
  // PGraphics.arc: start moved into 0..TWO_PI by whole turns (one turn at a time, as there,
  // while that stays exact), at most a full turn drawn.
  if (start < 0) {
    if (start > -100 * TWO_PI) {
      while (start < 0) start += TWO_PI, stop += TWO_PI;
    } else {  // (Processing would loop here for good: TWO_PI no longer changes such a float)
      const double span = double(stop) - double(start);
      double s0 = std::fmod(double(start), double(TWO_PI));  // exact
      if (s0 < 0) s0 += double(TWO_PI);
      start = float(s0);
      stop = float(s0 + std::fmin(span, 2 * double(TWO_PI)));
    }
  }
  if (stop - start > TWO_PI) stop = start + TWO_PI;
  const auto& m = ctx().state.material;
  p3d::Primitive p = p3d::arcPrimitive(x, y, w, h, start, stop, mode, accuracyFor(x, y, w, h), m.hasFill, m.hasStroke);
  draw(p, false, true);
}
