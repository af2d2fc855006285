// raster.h - the raster stage: one tile's triangles into its samples, then the resolve.
//
// Follow one pixel (raster.cpp, in this order):
//   rasterTriangle()    the triangle's edge functions, set up for the tile (integers: exact)
//   classifyBlock()     an 8x8 block outside an edge (skipped), inside all three (every sample
//                       covered), or on an edge (each sample tested)
//   coarseDepthTest()   a block wholly behind what is there already is skipped
//   depthTest()         per sample: GL's LEQUAL against the depth buffer
//   then, for an opaque triangle, the sample only remembers the triangle (a visibility
//   buffer); when the tile's opaque triangles are through, shadeVisible() gives each pixel
//   its colour once per triangle that shows in it:
//   interpolateColour() / phongShade() / glyphColour()   the colour at the pixel's centre
//                       (pixel_colour.h: Gouraud interpolation and per-pixel Phong)
//   writeSamples()      into each sample the triangle shows in (blended as P3D where it may be
//                       translucent: such triangles are shaded as they come, in order)
//   resolveTile()       each pixel's samples averaged into the picture (targets.cpp)
#pragma once
#include "frame.h"

namespace p3d::cpu {

// What shading one triangle's pixels needs: its corners walked clockwise, and (once a pixel
// needs them) the perspective-correct planes of its attributes.
struct ShadeSetup {
  const RasterVertex* v[3];
  const float* attr[3];
  const DrawState* state;
  bool back;              // a back face: walked with corners 1 and 2 swapped; -N under Phong
  bool planesReady = false;
  bool edgeOn = false;    // no area in the unsnapped positions: every pixel takes the mean
  float ox = 0, oy = 0;   // corner 0's window position: planes are relative to it
  uint32_t planes = 0;    // in TileScratch::planes: per attribute a (and 1/w last) four copies
                          // each of A, B, C (value/w = A qx + B qy + C), then the means
};

// A thread's working memory for the tile it draws (reused tile after tile).
struct TileScratch {
  std::vector<uint32_t> ids;      // per sample: the deferred triangle it shows, or kNone
  std::vector<ShadeSetup> setups; // the deferred triangles (ids index them)
  std::vector<float> planes;
};

// Draws tile `tile`'s list of `frame` into `targets`. `reference`: the scalar lanes (simd.h)
// instead of SSE2, for the tests.
void rasterTile(const Frame& frame, Targets& targets, int tile, TileScratch& scratch, bool reference = false);

// The tile's samples averaged into the picture, if anything changed it since the last time.
void resolveTile(Targets& targets, int tile, bool reference = false);

// updatePixels(): the picture (width x height RGBA8, rows top to bottom) into every sample of
// every pixel; depth untouched (targets.cpp).
void writePicture(Targets& targets, const uint8_t* rgba);

// Allocates the targets for width x height at `pattern` (all samples transparent black,
// depth 1). False when the memory is not there.
bool allocateTargets(Targets& t, int width, int height, const SamplePattern& pattern, bool floats);

}  // namespace p3d::cpu
