// silhouette.h - the proxy geometry the sphere ray caster draws: two convex polygons around
// the sphere's outline on screen, so that each pixel runs the cheapest shader that is exact
// for it.
//
//   outer polygon   contains the whole outline (the mesh is inscribed in the unit sphere);
//   inner polygon   lies inside it (inscribed in the outline of a sphere that lies inside
//                   the mesh, radius `inner`), away from the rim by the ring width.
//
// The annulus between the two (triangles [0, innerStart)) is drawn by the variant that finds
// every sample's facet and decides itself which samples the mesh covers; the inner polygon
// ([innerStart, end)) by the one that needs neither (every sample there is covered, and
// facets are large enough that a sample is in the centre's facet or one next to it).
//
// Why polygons of a few dozen vertices and not the mesh's own rim: llvmpipe shades every 4x4
// pixel block a triangle touches, so hundreds of rim-sized triangles cost several times the
// pixels they cover (measured: the ring alone cost more than the whole rest of the frame).
//
// Each polygon is the picture of a circle on the sphere of radius r where the eye's tangent
// cone touches it: for the eye at E (object space, |E| > r), the circle has centre
// E r^2 / |E|^2 and radius r sqrt(1 - r^2 / |E|^2) in the plane normal to E; for parallel
// projection (view direction e) it is the great circle normal to e. A K-gon on that circle
// projects to a K-gon inscribed in the sphere's outline. No GL here (unit-tested).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace p3d {

struct SphereProxy {
  std::vector<float> positions;   // xyz per vertex (object space of the unit sphere)
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from the eye
  size_t innerStart = 0;          // the inner polygon's triangles start here
};

// `eye`: the eye in object space (perspective) or the direction toward the eye (ortho).
// `inner` <= 0: no inner polygon (the annulus variant draws everything). `outer` is the
// circumscribing sphere's radius, inflated so that the K-gon contains its outline.
// False when the eye is too close for the outer polygon (then draw the mesh).
bool sphereProxy(glm::dvec3 eye, bool ortho, double inner, double outer, int K, SphereProxy& out);

}  // namespace p3d
