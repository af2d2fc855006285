// curves.cpp - bezier(), curve(), their details, points and tangents (Processing's "Shape:
// Curves"). bezier() and curve() are beginShape() shapes, as PGraphics draws them: filled
// like a polygon when fill() is on, their outline left open.
#include <cmath>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "../core/shapes2d.h"
#include "api_util.h"
#include "processing.h"

using p3d::ctx;

void bezier(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4) {
  bezier(x1, y1, 0, x2, y2, 0, x3, y3, 0, x4, y4, 0);
}
void bezier(float x1, float y1, float z1, float x2, float y2, float z2, float x3, float y3, float z3,
            float x4, float y4, float z4) {
  if (!p3d::api::finiteArgs("bezier", {x1, y1, z1, x2, y2, z2, x3, y3, z3, x4, y4, z4})) return;
  beginShape();
  vertex(x1, y1, z1);
  bezierVertex(x2, y2, z2, x3, y3, z3, x4, y4, z4);
  endShape();
}

void curve(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4) {
  curve(x1, y1, 0, x2, y2, 0, x3, y3, 0, x4, y4, 0);
}
void curve(float x1, float y1, float z1, float x2, float y2, float z2, float x3, float y3, float z3,
           float x4, float y4, float z4) {
  if (!p3d::api::finiteArgs("curve", {x1, y1, z1, x2, y2, z2, x3, y3, z3, x4, y4, z4})) return;
  beginShape();
  curveVertex(x1, y1, z1);
  curveVertex(x2, y2, z2);
  curveVertex(x3, y3, z3);
  curveVertex(x4, y4, z4);
  endShape();
}

namespace {
// A detail of 0 or less divides by zero in splineForward (NaN vertices); a huge one makes
// millions of vertices per curve.
int detailIn(const char* call, int detail) {
  constexpr int kMaxDetail = 10000;
  int use = detail < 1 ? 1 : (detail > kMaxDetail ? kMaxDetail : detail);
  if (use != detail)
    p3d::warnOnce(std::string(call) + ":range", std::string(call) + "(" + std::to_string(detail) +
                                                    "): the detail must be 1.." + std::to_string(kMaxDetail) +
                                                    "; using " + std::to_string(use));
  return use;
}
}  // namespace

void bezierDetail(int detail) { ctx().state.bezierDetail = detailIn("bezierDetail", detail); }
void curveDetail(int detail) { ctx().state.curveDetail = detailIn("curveDetail", detail); }
void curveTightness(float tightness) {
  if (!std::isfinite(tightness)) {
    p3d::warnOnce("curveTightness:nan", "curveTightness(" + p3d::api::num(tightness) +
                                            "): the tightness must be a finite number; ignored");
    return;
  }
  ctx().state.curveTightness = tightness;
}

// PGraphics.bezierPoint / bezierTangent
float bezierPoint(float a, float b, float c, float d, float t) {
  float t1 = 1.0f - t;
  return (a * t1 + 3 * b * t) * t1 * t1 + (3 * c * t1 + d * t) * t * t;
}
float bezierTangent(float a, float b, float c, float d, float t) {
  return (3 * t * t * (-a + 3 * b - 3 * c + d) + 6 * t * (a - 2 * b + c) + 3 * (-a + b));
}

// PGraphics.curvePoint / curveTangent with the basis of the current curveTightness()
float curvePoint(float a, float b, float c, float d, float t) {
  const p3d::SplineMatrix cb = p3d::curveBasisMatrix(ctx().state.curveTightness);
  const auto& m = cb.m;
  float tt = t * t, ttt = t * tt;
  return (a * (ttt * m[0][0] + tt * m[1][0] + t * m[2][0] + m[3][0]) +
          b * (ttt * m[0][1] + tt * m[1][1] + t * m[2][1] + m[3][1]) +
          c * (ttt * m[0][2] + tt * m[1][2] + t * m[2][2] + m[3][2]) +
          d * (ttt * m[0][3] + tt * m[1][3] + t * m[2][3] + m[3][3]));
}
float curveTangent(float a, float b, float c, float d, float t) {
  const p3d::SplineMatrix cb = p3d::curveBasisMatrix(ctx().state.curveTightness);
  const auto& m = cb.m;
  float tt3 = t * t * 3, t2 = t * 2;
  return (a * (tt3 * m[0][0] + t2 * m[1][0] + m[2][0]) + b * (tt3 * m[0][1] + t2 * m[1][1] + m[2][1]) +
          c * (tt3 * m[0][2] + t2 * m[1][2] + m[2][2]) + d * (tt3 * m[0][3] + t2 * m[1][3] + m[2][3]));
}
