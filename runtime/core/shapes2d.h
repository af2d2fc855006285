// shapes2d.h - P3D's 2D primitives and curves as vertices: ellipse(), arc(), rounded rect(),
// bezierVertex(), quadraticVertex(), curveVertex().
//
// The vertex orders, point counts and float arithmetic are PGraphicsOpenGL's (InGeometry
// addEllipse / addArc / addRect, the Tessellator's addBezierVertex / addQuadraticVertex /
// addCurveVertex with PGraphics's forward-differencing matrices), so that a shape has the same
// vertices as in Processing. The result is renderer-agnostic: the API layer turns it into one
// ImmediateGeometry like any beginShape(). GL-free, unit-tested.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "mesh.h"  // sinLUT, cosLUT

namespace p3d {

// A primitive as P3D builds it: its beginShape() kind (processing.h TRIANGLES, QUADS,
// TRIANGLE_FAN or POLYGON), its points in order (z = 0) and the edges its outline strokes
// (pairs of indices; P3D strokes the perimeter, not every triangle's edges).
struct Primitive {
  int kind = 0;
  std::vector<glm::vec3> points;
  std::vector<uint32_t> edges;
};

// The number of points of an ellipse or arc whose bounding box runs from screen point a to
// screen point b: min(200, max(20, (int)(TWO_PI * |b - a| / 10))) (MIN/MAX_POINT_ACCURACY,
// POINT_ACCURACY_FACTOR). Non-finite distances give 20.
int ellipseAccuracy(float ax, float ay, float bx, float by);

// ellipse() in its box (x, y, w, h), w and h >= 0: a TRIANGLE_FAN of the centre (when
// filled), `accuracy` points from angle 0 clockwise on screen, and the first point again.
Primitive ellipsePrimitive(float x, float y, float w, float h, int accuracy, bool fill);

// arc() in its box (x, y, w, h) from `start` to `stop` (radians, start < stop <= start + 2 PI,
// start >= 0 as PGraphics.arc leaves them); mode 0 (Processing's default, filled like PIE,
// unclosed outline), OPEN, CHORD or PIE.
Primitive arcPrimitive(float x, float y, float w, float h, float start, float stop, int mode, int accuracy,
                       bool fill, bool stroke);

// --- curves ---
// Processing's forward-differencing matrices (row-major 4x4, as PMatrix3D's m00..m33):
// splineForward(detail) * basis, in float arithmetic in PMatrix3D.apply's order.
struct SplineMatrix {
  float m[4][4];
};
SplineMatrix bezierDrawMatrix(int detail);
SplineMatrix curveDrawMatrix(int detail, float tightness);
// PGraphics.curveBasisMatrix for the tightness (what curvePoint/curveTangent evaluate).
SplineMatrix curveBasisMatrix(float tightness);

// What beginShape(POLYGON) makes of vertices that carry curve codes (core/state.h ShapeCode):
// the polyline P3D tessellates, each point with the index of the input vertex whose colours
// it takes. `codes[i]` marks vertex i as the first point of a bezierVertex (3 points), a
// quadraticVertex (2) or a curveVertex; plain vertices are kept as they are.
struct CurvePoint {
  glm::vec3 position;
  uint32_t source;
};
std::vector<CurvePoint> expandCurves(const std::vector<glm::vec3>& pos, const std::vector<int>& codes,
                                     int bezierDetail, int curveDetail, float curveTightness);

}  // namespace p3d
