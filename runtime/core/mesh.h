// mesh.h - the shapes P3D draws, built exactly as Processing 4 builds them.
//
// Positions are for a unit shape (radius 1, or a 1x1x1 box); the draw call scales them.
// Vertex order and triangle index order follow PGraphicsOpenGL.InGeometry.addSphere/addBox,
// because the order decides gl_FrontFacing and so which side of the two-sided lighting a
// pixel gets (Processing 4's InGeometry, processing/processing4).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace p3d {

struct Mesh {
  uint64_t key = 0;                // identifies the mesh for GPU caching (kind + detail)
  std::vector<float> positions;    // xyz per vertex (unit shape)
  std::vector<float> normals;      // xyz per vertex (not renormalised, as in Processing)
  std::vector<uint32_t> triangles; // 3 indices per triangle, Processing's order
  std::vector<uint32_t> lines;     // 2 indices per stroke edge
  std::vector<float> centroids;    // flat-shading copies only: xyz of each vertex's triangle centroid
  bool closedConvex = false;       // true for sphere and box: back faces are hidden from outside
  int sphereU = 0, sphereV = 0;    // spheres: the (clamped) detail, for the ray caster's grid
  int vertexCount() const { return int(positions.size() / 3); }
  int triangleCount() const { return int(triangles.size() / 3); }
};

// Processing's 720-entry sine/cosine tables (0.5 degree steps, float32), PGraphics static init:
// sphere(), ellipse(), arc() and noise() read them.
constexpr int kSinCosLength = 720;  // PGraphics.SINCOS_LENGTH
float sinLUT(int i);
float cosLUT(int i);

// The clamped detail Processing uses: ures >= 3, vres >= 2.
struct SphereDetail {
  int u = 30, v = 30;
};
SphereDetail clampSphereDetail(int ures, int vres);

// How many sphere details stay built (CPU here, GPU in the renderer): least recently used
// ones are dropped beyond this (a 200x200 sphere is about 3 MB on each side).
constexpr size_t kMeshCacheSize = 8;

// The entry of a cache map (non-empty) with the smallest lastUse(entry): the one to drop.
// Shared by the CPU mesh caches here and the GPU ones in the renderer and the ray caster.
template <class Map, class LastUse>
typename Map::iterator leastRecentlyUsed(Map& cache, LastUse lastUse) {
  auto oldest = cache.begin();
  for (auto it = cache.begin(); it != cache.end(); ++it)
    if (lastUse(it->second) < lastUse(oldest->second)) oldest = it;
  return oldest;
}

// The unit sphere for a (clamped) detail, cached: built once per detail and kept while it is
// among the kMeshCacheSize most recently used. The reference is valid until the next call.
const Mesh& sphereMesh(int ures, int vres);
// Builds without caching (tests).
Mesh buildSphereMesh(int ures, int vres);

// Flat (constant) shading copy of a mesh: three vertices per non-degenerate triangle, each
// with the face normal (right-hand rule, outward for sphere and box) and the centroid, so a
// triangle is lit once. Cached like sphereMesh(); valid until the next call.
const Mesh& flatMesh(const Mesh& smooth);
Mesh buildFlatMesh(const Mesh& smooth);

// The unit box (box(1)); box(w, h, d) scales it.
const Mesh& boxMesh();

}  // namespace p3d
