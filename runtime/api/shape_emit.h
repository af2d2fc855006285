// shape_emit.h - how the API files hand a finished shape to the renderer (vertex_shapes.cpp).
#pragma once
#include <cstdint>
#include <vector>

#include "../core/state.h"

namespace p3d::api {

// A vertex at (x, y, z) with the fill, stroke, ambient, stroke weight and normal current now.
State::ShapeVertex currentVertex(float x, float y, float z);

// Draws one shape of beginShape() kind `kind` in one DrawCall with the state of this moment:
// its fill (if filled) triangulated as the kind says, lit with each triangle's own normal when
// `autoNormals` (no normal() in the shape) or else each vertex's; its outline along `edges`
// (pairs of indices), or the kind's own edges (closed by `close`) when `edges` is null.
void emitShape(const std::vector<State::ShapeVertex>& vs, int kind, bool autoNormals, bool close,
               const std::vector<uint32_t>* edges);

}  // namespace p3d::api
