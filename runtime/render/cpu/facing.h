// facing.h - the facets of a sphere that can face the eye, chosen in object space, so that the
// vertex stage transforms, lights and sets up only about half of a culled sphere.
//
// A sphere whose back faces are culled (DrawCall::cullBackFaces: the eye is outside it) shows
// only facets facing the eye. Which those are is decided in object space with a margin (a
// facet within ~15 degrees of edge-on is kept: the snapped area decides those, as for every
// triangle), so no facet the rasteriser would draw is left out. A sphere of detail 200 is
// 80,000 triangles: the selection costs one dot product a facet, and a still scene asks the
// same question every frame, so the last few answers are kept.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "../../core/mesh.h"

namespace p3d::cpu {

class FrontFacets {
 public:
  struct Selection {
    std::vector<uint32_t> vertices;   // mesh vertex ids, in the order the vertex stage runs them
    std::vector<uint32_t> triangles;  // 3 indices into `vertices` a facet, the mesh's winding
  };
  // `eye`: the eye in object space, or with `ortho` the direction toward it. Valid until the
  // next call.
  const Selection& select(const Mesh& mesh, glm::vec3 eye, bool ortho);

 private:
  static constexpr size_t kKept = 8;
  struct Planes {  // per facet of a mesh: outward unit normal, and its distance (w)
    uint64_t mesh = 0;
    long lastUse = 0;
    std::vector<glm::vec4> planes;
  };
  struct Answer {
    uint64_t mesh = 0;
    glm::vec3 eye{0};
    bool ortho = false;
    long lastUse = 0;
    Selection selection;
  };
  std::vector<Planes> planes_;
  std::vector<Answer> answers_;
  std::vector<uint32_t> slot_;  // per mesh vertex: its index in `vertices`, or ~0 (scratch)
  long clock_ = 0;
};

}  // namespace p3d::cpu
