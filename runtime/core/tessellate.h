// tessellate.h - what endShape() makes of its vertices: triangles, edges, automatic normals.
//
// Pure CPU and GL-free, so the unit tests check it directly. Index orders follow
// PGraphicsOpenGL's Tessellator and InGeometry (tessellateTriangleStrip, calcQuadsNormals, ...)
// because the order decides the winding, and the winding decides which side of the two-sided
// lighting a pixel gets (front = clockwise on the y-down screen, as in P3D).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "immediate.h"

namespace p3d {

// The fewest vertices beginShape(kind) needs to draw anything: POINTS 1, LINES 2, POLYGON,
// TRIANGLES, TRIANGLE_FAN and TRIANGLE_STRIP 3, QUADS and QUAD_STRIP 4 (0 for an unknown kind).
int minimumVertices(int kind);

// The fill triangles of beginShape(kind) over `pos`, three indices each, in Processing's order:
// TRIANGLES (3i, 3i+1, 3i+2); TRIANGLE_FAN (0, i, i+1); TRIANGLE_STRIP (i-1, i, i+1) for odd i
// and (i, i-1, i+1) for even i; QUADS (4i, 4i+1, 4i+2), (4i+2, 4i+3, 4i); QUAD_STRIP
// (2i-2, 2i-1, 2i), (2i, 2i-1, 2i+1); POLYGON by triangulatePolygon(). Vertices left over
// (a 4th for TRIANGLES) are ignored, as in Processing. POINTS and LINES have none.
std::vector<uint32_t> shapeTriangles(int kind, const std::vector<glm::vec3>& pos);

// The edges stroked for beginShape(kind), two indices each (PGraphicsOpenGL.InGeometry
// add*Edges): POLYGON consecutive vertices, closed back to the first by endShape(CLOSE);
// LINES the pairs; every triangle's three edges for TRIANGLES, fans and strips; every quad's
// four for QUADS and QUAD_STRIP. POINTS has none.
std::vector<uint32_t> shapeEdges(int kind, int n, bool close);

// Newell's normal of a polygon (twice its vector area): its direction is the right-hand normal
// of the winding, its length twice the area for a planar polygon; zero when it has no area.
glm::vec3 newellNormal(const std::vector<glm::vec3>& pos);

// Ear clipping in the polygon's own plane (the plane of its Newell normal). Triangles keep the
// input winding. A simple polygon of n vertices, no three consecutive ones collinear, gives
// n - 2 triangles; collinear and repeated vertices are cut away without a triangle; a polygon
// with no area gives none. Self-intersecting input still terminates (some triangles may then
// overlap). Convex polygons are fanned; concave ones of any size are ear-clipped (ear_clip.h).
std::vector<uint32_t> triangulatePolygon(const std::vector<glm::vec3>& pos);

// Processing's automatic normals (normal() not called in the shape; InGeometry.calc*Normals):
// each triangle's unit right-hand normal (p1 - p0) x (p2 - p0) is written to its three vertices,
// in triangle order, so a vertex shared by several triangles keeps the last one's. Processing
// divides by the length unguarded (NaN for a degenerate triangle): here degenerate triangles
// write nothing, and a vertex no triangle wrote gets `fallback`.
std::vector<glm::vec3> autoNormals(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& triangles,
                                   glm::vec3 fallback);

// Replaces g.fill by its FLAT_SHADING copy: three unshared vertices per non-degenerate
// triangle, each with the face normal, the centroid and the triangle's mean colour and ambient.
void makeFlatCopy(ImmediateGeometry& g);

}  // namespace p3d
