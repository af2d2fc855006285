// ear_clip.h - ear clipping of one counter-clockwise 2D polygon of any size, fast enough for
// tens of thousands of vertices (tessellate.cpp's triangulatePolygon calls it for concave
// polygons).
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace p3d {

// Appends triangles (indices into p, three each, counter-clockwise) covering the polygon
// p[0], p[1], ..., which is counter-clockwise (positive area). `eps` is the |twice area| under
// which a corner counts as collinear: such a corner is cut away without a triangle. A simple
// polygon with no collinear corners gives n - 2 triangles; self-intersecting input still ends
// (after at most n cuts), some triangles then overlapping.
//
// The method is the classic one: cut a convex corner (an "ear") whose triangle holds no other
// vertex, walking round the polygon. What keeps it fast: only reflex or collinear vertices
// can lie inside an ear of a simple polygon (if any vertex does, a reflex one does), and
// those are looked up in a uniform grid over the polygon's bounds, so one ear test costs the
// few candidates near the triangle instead of every vertex. (The loop it replaced tested every
// vertex and erased from a vector: 62 ms for a 5,000-vertex star and 274 ms for 10,000, where
// this takes 2 and 9 ms; tests/bench/bench_tessellate prints the table.) The grid's rows run
// along the polygon's longer side and empty cells are skipped 64 at a time, so a long comb's
// long ears cost little too.
void earClip(const std::vector<glm::dvec2>& p, double eps, std::vector<uint32_t>& out);

}  // namespace p3d
