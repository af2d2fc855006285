// immediate.h - geometry made by one beginShape()/endShape(), line() or point() call.
//
// Unlike sphere() and box(), whose meshes are cached by detail, this geometry exists once: the
// renderer uploads it into a buffer of its own for this draw (llvmpipe runs fragment work late,
// at flush, so a buffer rewritten between two draws of one frame would feed both draws its last
// contents). Positions are in object space; the DrawCall's modelview places them, as in P3D.
#pragma once
#include <vector>

#include "mesh.h"

namespace p3d {

struct ImmediateGeometry {
  // The fill: positions, normals and triangles as in Mesh (key 0: never cached), plus per
  // vertex the fill colour k_d (RGBA) and the ambient k_a (RGB), both taken at vertex().
  // Under FLAT_SHADING the triangles are unshared copies with `centroids` and face normals,
  // and each copy carries its triangle's mean colour.
  Mesh fill;
  std::vector<float> colors;    // rgba per fill vertex
  std::vector<float> ambients;  // rgb per fill vertex

  // Strokes (never lit): segments as pairs of endpoints, each endpoint with its own colour and
  // weight (pixels), drawn as screen-space quads of that width, as P3D's line shader does.
  std::vector<float> linePositions;  // xyz per endpoint, 2 endpoints per segment
  std::vector<float> lineColors;     // rgba per endpoint
  std::vector<float> lineWeights;    // per endpoint

  // Points (never lit): screen-space squares of side strokeWeight, or discs of that diameter.
  std::vector<float> pointPositions;  // xyz per point
  std::vector<float> pointColors;     // rgba per point
  std::vector<float> pointWeights;    // per point
  bool roundPoints = true;            // strokeCap(ROUND), Processing's default

  int segmentCount() const { return int(linePositions.size() / 6); }
  int pointCount() const { return int(pointPositions.size() / 3); }
};

}  // namespace p3d
