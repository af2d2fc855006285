// shapes2d.cpp - see shapes2d.h. Each function follows its PGraphicsOpenGL / PGraphics
// original step by step (the comments name it).
#include "shapes2d.h"

#include "color.h"  // javaInt

#include <algorithm>
#include <cstdint>
#include <cmath>

namespace p3d {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;  // PConstants.TWO_PI (float)
constexpr int kMinPointAccuracy = 20, kMaxPointAccuracy = 200;
constexpr float kPointAccuracyFactor = 10.0f;

}  // namespace

int ellipseAccuracy(float ax, float ay, float bx, float by) {
  const float dx = bx - ax, dy = by - ay;
  const float d = float(std::sqrt(double(dx * dx + dy * dy)));  // PApplet.dist
  const int a = javaInt(kTwoPi * d / kPointAccuracyFactor);
  return std::min(kMaxPointAccuracy, std::max(kMinPointAccuracy, a));
}

Primitive ellipsePrimitive(float x, float y, float w, float h, int accuracy, bool fill) {
  // InGeometry.addEllipse
  Primitive p;
  p.kind = 11;  // TRIANGLE_FAN
  const float radiusH = w / 2, radiusV = h / 2;
  const float centerX = x + radiusH, centerY = y + radiusV;
  const float inc = float(kSinCosLength) / float(accuracy);
  if (fill) p.points.push_back({centerX, centerY, 0});
  uint32_t idx0 = 0, pidx = 0, idx = 0;
  float val = 0;
  for (int i = 0; i < accuracy; i++) {
    idx = uint32_t(p.points.size());
    const int k = int(val);
    p.points.push_back({centerX + cosLUT(k) * radiusH, centerY + sinLUT(k) * radiusV, 0});
    val = std::fmod(val + inc, float(kSinCosLength));
    if (0 < i) p.edges.insert(p.edges.end(), {pidx, idx});
    else idx0 = idx;
    pidx = idx;
  }
  p.points.push_back({centerX + cosLUT(0) * radiusH, centerY + sinLUT(0) * radiusV, 0});  // back to the start
  p.edges.insert(p.edges.end(), {idx, idx0});
  return p;
}

Primitive arcPrimitive(float x, float y, float w, float h, float start, float stop, int mode, int accuracy,
                       bool fill, bool stroke) {
  // InGeometry.addArc; mode 1 OPEN, 2 CHORD, 3 PIE (0: the default, outline not closed)
  constexpr int kOpen = 1, kChord = 2, kPie = 3;
  (void)fill;
  Primitive p;
  p.kind = 11;  // TRIANGLE_FAN
  const float hr = w / 2.0f, vr = h / 2.0f;
  const float centerX = x + hr, centerY = y + vr;
  int startLUT = javaInt(0.5f + (start / kTwoPi) * float(kSinCosLength));
  int stopLUT = javaInt(0.5f + (stop / kTwoPi) * float(kSinCosLength));
  // the length before wrapping the indices, so that startLUT <= stopLUT
  int length = int(std::min(std::max(int64_t(stopLUT) - int64_t(startLUT), int64_t(0)), int64_t(kSinCosLength)));
  const bool fullCircle = length == kSinCosLength;
  if (fullCircle && mode == kChord) {  // no overlapping vertices (the closing edge)
    length -= 1;
    stopLUT -= 1;
  }
  startLUT %= kSinCosLength;
  if (startLUT < 0) startLUT += kSinCosLength;
  stopLUT %= kSinCosLength;
  if (stopLUT < 0) stopLUT += kSinCosLength;
  auto add = [&](float px, float py) {
    p.points.push_back({px, py, 0});
    return uint32_t(p.points.size() - 1);
  };
  auto edge = [&](uint32_t a, uint32_t b) {
    if (stroke) p.edges.insert(p.edges.end(), {a, b});
  };
  uint32_t idx0;
  if (mode == kChord || mode == kOpen) {
    // the centre moves to the middle of the flat side, for arcs smaller than PI
    const float relX = (cosLUT(startLUT) + cosLUT(stopLUT)) * 0.5f * hr;
    const float relY = (sinLUT(startLUT) + sinLUT(stopLUT)) * 0.5f * vr;
    idx0 = add(centerX + relX, centerY + relY);
  } else {
    idx0 = add(centerX, centerY);
  }
  const int inc = std::max(1, kSinCosLength / accuracy);
  uint32_t idx = idx0, pidx = idx0;
  int i = -inc;
  do {
    i += inc;
    i = std::min(i, length);  // the last vertex exactly at the end
    int ii = startLUT + i;
    if (ii >= kSinCosLength) ii -= kSinCosLength;
    pidx = idx;
    idx = add(centerX + cosLUT(ii) * hr, centerY + sinLUT(ii) * vr);
    if (mode == kChord || mode == kPie) {
      edge(pidx, idx);
    } else if (0 < i) {
      edge(pidx, idx);  // a full circle is closed below
    }
  } while (i < length);
  if (mode == kChord || mode == kPie) {
    edge(idx, idx0);
  } else if (fullCircle) {
    edge(pidx, idx);  // closeEdge(pidx, idx): the last segment again, closing the strip
  }
  return p;
}

namespace {

SplineMatrix multiply(const SplineMatrix& a, const SplineMatrix& b) {
  // PMatrix3D.apply: r_ij = a_i0 b_0j + a_i1 b_1j + a_i2 b_2j + a_i3 b_3j, left to right, in float
  SplineMatrix r;
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++)
      r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j] + a.m[i][3] * b.m[3][j];
  return r;
}

SplineMatrix splineForward(int segments) {
  const float f = 1.0f / float(segments);
  const float ff = f * f;
  const float fff = ff * f;
  return {{{0, 0, 0, 1}, {fff, ff, f, 0}, {6 * fff, 2 * ff, 0, 0}, {6 * fff, 0, 0, 0}}};
}

const SplineMatrix kBezierBasis = {{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}};

// Forward differencing of one cubic segment (x1..x4 its four control values): `detail`
// points after the start, appended to `out` (PGraphicsOpenGL.Tessellator's loops).
void forward(const SplineMatrix& d, const glm::vec3& p1, const glm::vec3& p2, const glm::vec3& p3,
             const glm::vec3& p4, glm::vec3 start, int detail, uint32_t source, std::vector<CurvePoint>& out) {
  glm::vec3 plot1, plot2, plot3;
  for (int c = 0; c < 3; c++) {
    plot1[c] = d.m[1][0] * p1[c] + d.m[1][1] * p2[c] + d.m[1][2] * p3[c] + d.m[1][3] * p4[c];
    plot2[c] = d.m[2][0] * p1[c] + d.m[2][1] * p2[c] + d.m[2][2] * p3[c] + d.m[2][3] * p4[c];
    plot3[c] = d.m[3][0] * p1[c] + d.m[3][1] * p2[c] + d.m[3][2] * p3[c] + d.m[3][3] * p4[c];
  }
  for (int j = 0; j < detail; j++) {
    for (int c = 0; c < 3; c++) {
      start[c] += plot1[c];
      plot1[c] += plot2[c];
      plot2[c] += plot3[c];
    }
    out.push_back({start, source});
  }
}

}  // namespace

SplineMatrix bezierDrawMatrix(int detail) { return multiply(splineForward(detail), kBezierBasis); }

SplineMatrix curveBasisMatrix(float s) {
  return {{{(s - 1) / 2.0f, (s + 3) / 2.0f, (-3 - s) / 2.0f, (1 - s) / 2.0f},
           {(1 - s), (-5 - s) / 2.0f, (s + 2), (s - 1) / 2.0f},
           {(s - 1) / 2.0f, 0, (1 - s) / 2.0f, 0},
           {0, 1, 0, 0}}};
}

SplineMatrix curveDrawMatrix(int detail, float tightness) {
  return multiply(splineForward(detail), curveBasisMatrix(tightness));
}

std::vector<CurvePoint> expandCurves(const std::vector<glm::vec3>& pos, const std::vector<int>& codes,
                                     int bezierDetail, int curveDetail, float curveTightness) {
  constexpr int kBezier = 1, kQuadratic = 2, kCurve = 3;  // core/state.h ShapeCode
  std::vector<CurvePoint> out;
  const size_t n = pos.size();
  const SplineMatrix bez = bezierDrawMatrix(bezierDetail);
  const SplineMatrix crv = curveDrawMatrix(curveDetail, curveTightness);
  std::vector<glm::vec3> curve;  // PGraphics.curveVertices of the current run
  size_t i = 0;
  while (i < n) {
    const int code = i < codes.size() ? codes[i] : 0;
    const uint32_t src = uint32_t(i);
    if (code == kBezier && i >= 1 && i + 2 < n) {
      curve.clear();
      forward(bez, pos[i - 1], pos[i], pos[i + 1], pos[i + 2], pos[i - 1], bezierDetail, src, out);
      i += 3;
    } else if (code == kQuadratic && i >= 1 && i + 1 < n) {
      curve.clear();
      // the quadratic as the cubic with control points 2/3 of the way to its control point
      const glm::vec3 p1 = pos[i - 1], c = pos[i], p = pos[i + 1];
      const glm::vec3 p2 = p1 + ((c - p1) * 2.0f / 3.0f), p3 = p + ((c - p) * 2.0f / 3.0f);
      forward(bez, p1, p2, p3, p, p1, bezierDetail, src, out);
      i += 2;
    } else if (code == kCurve) {
      curve.push_back(pos[i]);
      const size_t k = curve.size();
      if (k == 3) out.push_back({curve[1], src});  // the curve starts at its second point
      if (k > 3) forward(crv, curve[k - 4], curve[k - 3], curve[k - 2], curve[k - 1], curve[k - 3], curveDetail, src, out);
      i++;
    } else {
      curve.clear();
      out.push_back({pos[i], src});
      i++;
    }
  }
  return out;
}

}  // namespace p3d
