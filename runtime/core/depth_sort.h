// depth_sort.h - shapes held in eye space, and hint(ENABLE_DEPTH_SORT)'s triangle order.
//
// Under hint(ENABLE_DEPTH_SORT) P3D collects the triangles of the shapes it draws and, when it
// flushes them, sorts them back to front (PGraphicsOpenGL.DepthSorter) so that see-through
// shapes blend in the right order. Context does the same with these functions: each shape is
// appended to one batch in eye space (while the uniforms allow), and the batch's triangles are
// reordered by depthSortTriangles() before the batch goes to the renderer as one DrawCall.
// GL-free; the GL renderer batches its immediate shapes with appendEyeSpace() too.
#pragma once
#include <glm/glm.hpp>

#include "renderer.h"

namespace p3d {

// Appends g moved to eye space by (mv, nm) to the batch b: positions (and flat-shading
// centroids) by mv, normals by nm, triangles renumbered; the fill only when `withFill`.
void appendEyeSpace(ImmediateGeometry& b, const ImmediateGeometry& g, bool withFill, const glm::mat4& mv,
                    const glm::mat3& nm);

// Appends a sphere() or box() DrawCall (dc.mesh, dc.strokeMesh) to the batch b in eye space,
// every vertex in the draw's fill and ambient colour, its edges in the stroke colour (1 pixel,
// as the GL renderer draws mesh edges).
void appendMeshEyeSpace(ImmediateGeometry& b, const DrawCall& dc);

// True when two draws can share one batch: the same material uniforms (everything but the
// per-vertex fill and ambient), lights, projection, depth flags and point shape.
bool sameUniforms(const DrawCall& a, const DrawCall& b);

// PGraphicsOpenGL.DepthSorter.sort: fill's triangles reordered back to front. Vertices go to
// the screen through `projection`; triangles are sorted by their nearest depth, then each one
// is checked against the later ones it overlaps on screen and moved behind those that are
// behind it (by which side of each other's plane they lie), as Processing does (float
// arithmetic in its order; its limits too: cycles of interlocked triangles stay as found).
void depthSortTriangles(Mesh& fill, const glm::mat4& projection);

}  // namespace p3d
