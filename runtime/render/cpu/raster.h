// raster.h - the raster stage: one tile's triangles into its samples, then the resolve.
//
// Follow one pixel (raster.cpp, in this order):
//   rasterTriangle()   the triangle's edge functions, set up for the tile (integers: exact)
//   classifyBlock()    an 8x8 block outside an edge (skipped), inside all three (every sample
//                      covered), or on an edge (each sample tested)
//   coarseDepthTest()  a block wholly behind what is there already is skipped
//   depthTest()        per sample: GL's LEQUAL against the depth buffer
//   interpolateColour() / phongShade() / glyphColour()   the pixel's colour, once per pixel
//   writeSamples()     the colour into each covered sample that passed (blended as P3D)
//   resolveTile()      each pixel's samples averaged into the picture
#pragma once
#include "frame.h"

namespace p3d::cpu {

// Draws tile `tile`'s list of `frame` into `targets`. `reference`: the scalar lanes (simd.h)
// instead of SSE2, for the tests.
void rasterTile(const Frame& frame, Targets& targets, int tile, bool reference = false);

// The tile's samples averaged into the picture, if anything changed it since the last time.
void resolveTile(Targets& targets, int tile, bool reference = false);

// Allocates the targets for width x height at `pattern` (all samples transparent black,
// depth 1). False when the memory is not there.
bool allocateTargets(Targets& t, int width, int height, const SamplePattern& pattern, bool floats);

}  // namespace p3d::cpu
