// beginShape()/endShape(), line(), point(), applyMatrix(), pushStyle(): tessellation (pure CPU,
// core/tessellate.h) and the DrawCalls the API records. Expected values are worked out by hand
// (areas by the shoelace formula here, indices from PGraphicsOpenGL's Tessellator order).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/tessellate.h"
#include "processing.h"
#include "recording_renderer.h"

using namespace p3d;
using p3d::fake::freshSketch;

namespace {

std::vector<glm::vec3> xy(std::initializer_list<std::pair<float, float>> pts) {
  std::vector<glm::vec3> v;
  for (auto [x, y] : pts) v.push_back({x, y, 0});
  return v;
}

// Shoelace: signed area of a 2D polygon (x, y), > 0 counter-clockwise in a y-up frame.
double shoelace(const std::vector<glm::vec3>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); i++) {
    const auto &u = p[i], &w = p[(i + 1) % p.size()];
    a += double(u.x) * w.y - double(w.x) * u.y;
  }
  return a / 2;
}

// Signed area of triangle t (z = 0 plane), same sign convention as shoelace().
double triArea(const std::vector<glm::vec3>& p, const std::vector<uint32_t>& t, size_t i) {
  const auto &a = p[t[i]], &b = p[t[i + 1]], &c = p[t[i + 2]];
  return ((double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x)) / 2;
}

// Even-odd point-in-polygon (crossing number).
bool inside(const std::vector<glm::vec3>& p, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y > y) != (p[j].y > y) && x < (p[j].x - p[i].x) * (y - p[i].y) / (p[j].y - p[i].y) + p[i].x) in = !in;
  }
  return in;
}

// Checks a triangulation of a simple polygon: n - 2 triangles (fewer when `allCorners` is false:
// vertices that become collinear as ears are cut go without a triangle), each wound like the
// polygon, their areas summing to the polygon's, each centroid inside the polygon.
void expectGoodTriangulation(const std::vector<glm::vec3>& poly, double expectedArea, bool allCorners = true) {
  std::vector<uint32_t> t = triangulatePolygon(poly);
  if (allCorners) ASSERT_EQ(t.size(), 3 * (poly.size() - 2));
  else ASSERT_LE(t.size(), 3 * (poly.size() - 2));
  double total = shoelace(poly);
  EXPECT_NEAR(std::fabs(total), expectedArea, 1e-6 * expectedArea);  // float vertices
  double sum = 0;
  for (size_t i = 0; i < t.size(); i += 3) {
    double a = triArea(poly, t, i);
    EXPECT_GT(a * total, 0) << "triangle " << i / 3 << " is wound against the polygon";
    sum += a;
    const auto &p = poly[t[i]], &q = poly[t[i + 1]], &r = poly[t[i + 2]];
    EXPECT_TRUE(inside(poly, (p.x + q.x + r.x) / 3.0, (p.y + q.y + r.y) / 3.0)) << "triangle " << i / 3;
  }
  EXPECT_NEAR(sum, total, 1e-6 * std::fabs(total));
}

}  // namespace

TEST(Tessellate, KindsGiveProcessingsIndexOrder) {
  std::vector<glm::vec3> six(6), five(5), eight(8);
  EXPECT_EQ(shapeTriangles(TRIANGLES, six), (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(shapeTriangles(TRIANGLES, five), (std::vector<uint32_t>{0, 1, 2}));  // leftovers ignored
  EXPECT_EQ(shapeTriangles(TRIANGLE_FAN, five), (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
  EXPECT_EQ(shapeTriangles(TRIANGLE_STRIP, five), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
  EXPECT_EQ(shapeTriangles(QUADS, eight), (std::vector<uint32_t>{0, 1, 2, 2, 3, 0, 4, 5, 6, 6, 7, 4}));
  EXPECT_EQ(shapeTriangles(QUAD_STRIP, six), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4, 4, 3, 5}));
  EXPECT_TRUE(shapeTriangles(POINTS, six).empty());
  EXPECT_TRUE(shapeTriangles(LINES, six).empty());
}

TEST(Tessellate, StripAndQuadStripTrianglesAllWindTheSameWay) {
  // A zig-zag strip 0(0,0) 1(0,1) 2(1,0) 3(1,1) 4(2,0) 5(2,1): every triangle must have the
  // same orientation, or half of them would show their back face.
  auto p = xy({{0, 0}, {0, 1}, {1, 0}, {1, 1}, {2, 0}, {2, 1}});
  for (int kind : {TRIANGLE_STRIP, QUAD_STRIP}) {
    auto t = shapeTriangles(kind, p);
    ASSERT_EQ(t.size(), 12u);
    double first = triArea(p, t, 0);
    EXPECT_NE(first, 0);
    for (size_t i = 0; i < t.size(); i += 3) EXPECT_EQ(triArea(p, t, i) > 0, first > 0) << kind << " " << i;
  }
}

TEST(Tessellate, EdgesFollowTheKind) {
  EXPECT_EQ(shapeEdges(POLYGON, 4, false), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3}));
  EXPECT_EQ(shapeEdges(POLYGON, 4, true), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 0}));
  EXPECT_EQ(shapeEdges(LINES, 5, false), (std::vector<uint32_t>{0, 1, 2, 3}));
  EXPECT_EQ(shapeEdges(QUADS, 4, false), (std::vector<uint32_t>{0, 1, 1, 2, 2, 3, 3, 0}));
  EXPECT_EQ(shapeEdges(TRIANGLES, 3, false), (std::vector<uint32_t>{0, 1, 1, 2, 2, 0}));
  EXPECT_EQ(shapeEdges(QUAD_STRIP, 4, false), (std::vector<uint32_t>{0, 1, 1, 3, 3, 2, 2, 0}));
  EXPECT_TRUE(shapeEdges(POINTS, 4, true).empty());
}

TEST(Tessellate, ConcaveLShape) {
  // (0,0) (4,0) (4,1) (1,1) (1,3) (0,3): a 4x1 bar plus a 1x2 bar, area 6.
  auto L = xy({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}});
  expectGoodTriangulation(L, 6);
  std::vector<glm::vec3> reversed(L.rbegin(), L.rend());  // clockwise: the winding is kept
  expectGoodTriangulation(reversed, 6);
}

TEST(Tessellate, ConcaveStarAndComb) {
  // A five-pointed star, outer radius 10, inner 4: area = 5 * outer * inner * sin(36 deg).
  std::vector<glm::vec3> star;
  for (int i = 0; i < 10; i++) {
    double a = i * M_PI / 5, r = i % 2 ? 4 : 10;
    star.push_back({float(r * std::cos(a)), float(r * std::sin(a)), 0});
  }
  expectGoodTriangulation(star, 5 * 10 * 4 * std::sin(M_PI / 5));
  // A comb: base 0..7 x 0..1 with three teeth 1 wide and 2 tall (x = 1..2, 3..4, 5..6):
  // area 7 + 3 * 2 = 13. The base's top corners line up once the teeth are cut.
  auto comb = xy({{0, 0}, {7, 0}, {7, 1}, {6, 1}, {6, 3}, {5, 3}, {5, 1}, {4, 1}, {4, 3}, {3, 3}, {3, 1},
                  {2, 1}, {2, 3}, {1, 3}, {1, 1}, {0, 1}});
  expectGoodTriangulation(comb, 13, false);
}

TEST(Tessellate, TiltedPlanarPolygonKeepsItsArea) {
  // The L shape turned out of the xy plane: triangle areas (cross products) still sum to 6.
  auto L = xy({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}});
  glm::mat4 m = glm::rotate(glm::rotate(glm::mat4(1), 0.9f, glm::vec3(1, 0, 0)), 0.4f, glm::vec3(0, 1, 0));
  for (auto& p : L) p = glm::vec3(m * glm::vec4(p, 1)) + glm::vec3(100, -50, 20);
  auto t = triangulatePolygon(L);
  ASSERT_EQ(t.size(), 12u);
  glm::vec3 n = glm::normalize(newellNormal(L));
  double sum = 0;
  for (size_t i = 0; i < t.size(); i += 3) {
    glm::vec3 c = glm::cross(L[t[i + 1]] - L[t[i]], L[t[i + 2]] - L[t[i]]);
    EXPECT_GT(glm::dot(c, n), 0);  // wound like the polygon
    sum += glm::length(c) / 2;
  }
  EXPECT_NEAR(sum, 6, 1e-3);
}

TEST(Tessellate, DegeneratePolygonsGiveNoTriangles) {
  EXPECT_TRUE(triangulatePolygon(xy({{0, 0}, {1, 0}, {2, 0}, {3, 0}})).empty());  // collinear
  EXPECT_TRUE(triangulatePolygon(xy({{5, 5}, {5, 5}, {5, 5}})).empty());          // one point
  EXPECT_TRUE(triangulatePolygon(xy({{0, 0}, {1, 1}})).empty());
  std::vector<glm::vec3> nan = {{0, 0, 0}, {NAN, 0, 0}, {0, 1, 0}};
  EXPECT_TRUE(triangulatePolygon(nan).empty());
  // A square with a repeated and a collinear vertex: 16 of area, no zero-area triangle.
  auto sq = xy({{0, 0}, {2, 0}, {4, 0}, {4, 4}, {4, 4}, {0, 4}});
  auto t = triangulatePolygon(sq);
  double sum = 0;
  for (size_t i = 0; i < t.size(); i += 3) {
    EXPECT_NE(triArea(sq, t, i), 0);
    sum += triArea(sq, t, i);
  }
  EXPECT_NEAR(sum, 16, 1e-9);
}

TEST(Tessellate, SelfIntersectingPolygonTerminates) {
  auto bowtie = xy({{0, 0}, {4, 4}, {4, 0}, {0, 4}});
  auto t = triangulatePolygon(bowtie);
  EXPECT_LE(t.size(), 6u);
  std::vector<glm::vec3> many;
  for (int i = 0; i < 200; i++) many.push_back({float(std::cos(i * 2.4)), float(std::sin(i * 1.7)), 0});
  t = triangulatePolygon(many);
  EXPECT_LE(t.size(), 3u * 198);
}

TEST(Tessellate, AutoNormalsAreTheRightHandNormalLastTriangleWins) {
  // Clockwise on the y-down screen: (0,0) (10,0) (10,10) (0,10) -> +z, toward the viewer.
  auto p = xy({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  auto n = autoNormals(p, shapeTriangles(QUADS, p), {9, 9, 9});
  for (auto v : n) EXPECT_EQ(v, glm::vec3(0, 0, 1));
  // Two triangles sharing vertices 1 and 2 with opposite windings: (0,1,2) gives
  // (1,0,0) x (0,1,0) = +z; (2,3,1) gives (1,0,0) x (1,-1,0) = -z, and it comes last.
  std::vector<glm::vec3> q = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  n = autoNormals(q, {0, 1, 2, 2, 3, 1}, {9, 9, 9});
  EXPECT_EQ(n[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(n[1], glm::vec3(0, 0, -1));
  EXPECT_EQ(n[2], glm::vec3(0, 0, -1));
  EXPECT_EQ(n[3], glm::vec3(0, 0, -1));
}

TEST(Tessellate, AutoNormalsSkipDegenerateTriangles) {
  std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  auto n = autoNormals(p, {0, 1, 2, 0, 1, 3}, {0, 0, 1});
  for (auto v : n) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
  EXPECT_EQ(n[2], glm::vec3(0, 0, 1));  // only in the degenerate triangle: the fallback
}

// ---- the API against the recording renderer --------------------------------------------------

TEST(Shapes, PerVertexFillAndAutoNormals) {
  auto* r = freshSketch();
  noStroke();
  beginShape(TRIANGLES);
  fill(255, 0, 0);
  vertex(0, 0);
  fill(0, 255, 0);
  vertex(10, 0);
  fill(0, 0, 255, 128);
  vertex(10, 10);
  endShape();
  ASSERT_EQ(r->draws.size(), 1u);
  const DrawCall& d = r->draws.back();
  ASSERT_TRUE(d.immediate && d.mesh);
  EXPECT_EQ(d.mesh->triangles, (std::vector<uint32_t>{0, 1, 2}));
  const auto& c = d.immediate->colors;
  ASSERT_EQ(c.size(), 12u);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(c[5], 1.0f);
  EXPECT_EQ(c[10], 1.0f);
  EXPECT_EQ(c[11], 128 / 255.0f);
  EXPECT_EQ(d.immediate->ambients[4], 1.0f);  // ambient follows each vertex's fill
  for (int i = 0; i < 3; i++) EXPECT_EQ(d.mesh->normals[size_t(3 * i + 2)], 1.0f);  // +z: clockwise on screen
  EXPECT_EQ(d.immediate->segmentCount(), 0);
}

TEST(Shapes, NormalCallsAreKeptPerVertex) {
  auto* r = freshSketch();
  beginShape(TRIANGLES);
  vertex(0, 0);  // before any normal(): the current one, (0, 0, 1) at a frame start
  normal(1, 0, 0);
  vertex(10, 0);
  normal(0, 2, 0);  // not normalised here (the shader does, as P3D's)
  vertex(10, 10);
  endShape();
  const auto& n = r->draws.back().mesh->normals;
  EXPECT_EQ(glm::vec3(n[0], n[1], n[2]), glm::vec3(0, 0, 1));
  EXPECT_EQ(glm::vec3(n[3], n[4], n[5]), glm::vec3(1, 0, 0));
  EXPECT_EQ(glm::vec3(n[6], n[7], n[8]), glm::vec3(0, 2, 0));
  ctx().endFrame();
  ctx().beginFrame();
  EXPECT_EQ(ctx().state.normal, glm::vec3(0, 0, 1));  // reset each frame (setGLSettings)
}

TEST(Shapes, StrokesOutlineThePolygonAndCloseIt) {
  auto* r = freshSketch();
  stroke(255, 0, 0);
  strokeWeight(3);
  beginShape();
  vertex(0, 0);
  vertex(10, 0);
  stroke(0, 0, 255);
  vertex(10, 10);
  endShape(CLOSE);
  const auto& g = *r->draws.back().immediate;
  EXPECT_EQ(g.segmentCount(), 3);
  EXPECT_EQ(g.lineWeights, (std::vector<float>(6, 3.0f)));
  EXPECT_EQ(g.lineColors[4 * 3 + 2], 1.0f);  // segment 1's far end is the blue vertex
  EXPECT_EQ(g.lineColors[4 * 3 + 0], 0.0f);
  beginShape();
  vertex(0, 0);
  vertex(10, 0);
  vertex(10, 10);
  endShape();
  EXPECT_EQ(r->draws.back().immediate->segmentCount(), 2);
}

TEST(Shapes, LinesAndPointsUseTheStroke) {
  auto* r = freshSketch();
  stroke(10, 20, 30);
  strokeWeight(4);
  line(1, 2, 3, 4);
  const auto& g = *r->draws.back().immediate;
  EXPECT_EQ(g.linePositions, (std::vector<float>{1, 2, 0, 3, 4, 0}));
  EXPECT_EQ(g.lineWeights, (std::vector<float>{4, 4}));
  EXPECT_EQ(g.lineColors[1], 20 / 255.0f);
  EXPECT_FALSE(r->draws.back().material.hasFill);
  point(5, 6, 7);
  EXPECT_EQ(r->draws.back().immediate->pointPositions, (std::vector<float>{5, 6, 7}));
  noStroke();
  size_t before = r->draws.size();
  line(0, 0, 1, 1);
  point(0, 0);
  EXPECT_EQ(r->draws.size(), before);  // all stroke: nothing to draw
}

TEST(Shapes, ApplyMatrixIsRowMajorAndEqualsTranslateRotate) {
  freshSketch();
  translate(10, 20, 30);
  rotateY(0.7f);
  rotateZ(0.3f);
  glm::mat4 ref = ctx().state.modelview;
  ctx().state.modelview = ctx().state.camera;
  // translate * rotateY * rotateZ multiplied out by hand, row by row.
  float cy = std::cos(0.7f), sy = std::sin(0.7f), cz = std::cos(0.3f), sz = std::sin(0.3f);
  applyMatrix(cy * cz, -cy * sz, sy, 10, sz, cz, 0, 20, -sy * cz, sy * sz, cy, 30, 0, 0, 0, 1);
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) EXPECT_NEAR(ctx().state.modelview[i][j], ref[i][j], 1e-4) << i << j;
}

TEST(Shapes, PushStylePopStyle) {
  freshSketch();
  fill(1, 2, 3);
  strokeWeight(5);
  pushStyle();
  strokeCap(SQUARE);
  fill(200);
  noStroke();
  strokeWeight(9);
  shininess(50);
  popStyle();
  EXPECT_EQ(ctx().state.material.fill.g, 2 / 255.0f);
  EXPECT_TRUE(ctx().state.material.hasStroke);
  EXPECT_EQ(ctx().state.strokeWeight, 5.0f);
  EXPECT_EQ(ctx().state.strokeCap, ROUND);
  EXPECT_EQ(ctx().state.material.shininess, 1.0f);
  strokeCap(99);
  EXPECT_EQ(warnCount("strokeCap:bad"), 1);
  EXPECT_EQ(ctx().state.strokeCap, ROUND);
}

TEST(Shapes, BadInputWarnsAndFallsBack) {
  auto* r = freshSketch();
  vertex(1, 1);
  EXPECT_EQ(warnCount("vertex:outside"), 1);
  endShape();
  EXPECT_EQ(warnCount("endShape:without"), 1);
  beginShape(TRIANGLES);
  vertex(0, 0);
  vertex(NAN, 0);
  vertex(1, 0);
  endShape();  // two vertices left: too few, nothing drawn
  EXPECT_EQ(warnCount("vertex:nan"), 1);
  EXPECT_EQ(warnCount("endShape:few:TRIANGLES"), 1);
  EXPECT_TRUE(r->draws.empty());
  beginShape();
  beginShape(QUADS);  // nested: the first is dropped
  EXPECT_EQ(warnCount("beginShape:nested"), 1);
  EXPECT_EQ(ctx().state.shape.kind, QUADS);
  normal(0, 0, 0);
  EXPECT_EQ(ctx().state.shape.normalCalls, 0);  // ignored: auto normals stay on
  EXPECT_EQ(warnCount("normal:zero"), 1);
  endShape();
  strokeWeight(2);
  strokeWeight(0);
  strokeWeight(-3);
  strokeWeight(NAN);
  EXPECT_EQ(ctx().state.strokeWeight, 2.0f);
  EXPECT_EQ(warnCount("strokeWeight:bad"), 3);
  strokeWeight(1e30f);
  EXPECT_EQ(ctx().state.strokeWeight, 1024.0f);
  beginShape(777);
  EXPECT_EQ(ctx().state.shape.kind, POLYGON);
  popStyle();
  EXPECT_EQ(warnCount("popStyle:underflow"), 1);
  glm::mat4 before = ctx().state.modelview;
  applyMatrix(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, INFINITY);
  EXPECT_EQ(ctx().state.modelview, before);
}

TEST(Shapes, DegenerateTrianglesDrawNoFillAndStayFinite) {
  auto* r = freshSketch();
  noStroke();
  shadingMethod(FLAT_SHADING);
  beginShape(TRIANGLES);
  vertex(0, 0);
  vertex(1, 0);
  vertex(2, 0);
  endShape();
  EXPECT_TRUE(r->draws.empty());  // the flat copy has no triangle: no draw at all
  shadingMethod(GOURAUD_SHADING);
  beginShape(TRIANGLES);
  vertex(3, 3);
  vertex(3, 3);
  vertex(3, 3);
  endShape();
  ASSERT_EQ(r->draws.size(), 1u);  // drawn (zero area: the rasteriser makes no pixel)
  for (float v : r->draws.back().mesh->normals) EXPECT_TRUE(std::isfinite(v));
}
