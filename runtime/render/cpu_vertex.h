// cpu_vertex.h - the mesh path's vertex shader, in C++: what a CPU frame (cpu_raster.h) needs
// from each vertex, without a GL context.
//
// p3d_light.vert (Gouraud: the lighting of runtime/shading/lighting.h, which the shader
// compiles too) and p3d_unlit.vert, for the draws a CPU frame takes (no per-vertex colours,
// no flat or Phong shading). Same terms (shading::lightFlags),
// same guards, same order of float operations for the position, so the window positions are
// the ones llvmpipe computes from the GLSL, bit for bit (tests/raycast checks this against the
// GL pass over many scenes), and the colours agree to float rounding.
//
// Why not GL's own vertex pass: opening OSMesa costs ~100 ms (loading LLVM and creating a
// context), most of the start-up time of a sketch whose frames need no GL at all.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "../core/renderer.h"
#include "cpu_raster.h"

namespace p3d {

// True where cpuVertexPass handles the draw (a mesh, no per-vertex colours, Gouraud or unlit).
bool cpuVertexPassTakes(const DrawCall& dc);

// Runs body(begin, end) over all of [0, n), perhaps in parts on several threads
// (CpuRaster::forRanges).
using ForRanges = std::function<void(size_t n, const std::function<void(size_t begin, size_t end)>& body)>;

// Every vertex of dc.mesh, or the listed ones in that order, into `out`: lit colour (alpha the
// fill's), window position (x, y in pixels, y up; depth; 1/w) for a width x height viewport.
void cpuVertexPass(const DrawCall& dc, int width, int height, const std::vector<uint32_t>* ids,
                   std::vector<PassVertex>& out, const ForRanges& forRanges = {});

}  // namespace p3d
