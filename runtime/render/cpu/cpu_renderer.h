// cpu_renderer.h - the CPU renderer: every frame the API can make, drawn without GL (contract C2).
//
// A Renderer of its own (core/renderer.h). It draws as P3D's GL path draws on llvmpipe, which
// the tests hold it to: the same coverage sample for sample, colours within a level. How a
// pixel is made, stage by stage: geometry.h (vertices to window-space triangles), raster.h
// (tiles of samples: coverage, depth, colour, blending, resolve), batch.h (shapes collected
// as P3D collects them). It never loads or calls a GL library.
#pragma once
#include <array>
#include <memory>
#include <vector>
#include <string>

#include "../../core/renderer.h"

namespace p3d {

struct CpuRendererOptions {
  bool floatTargets = false;  // colours kept as floats (P3D_FLOAT_TARGETS=1): readPixelsFloat() unrounded
  bool scalarLanes = false;   // tests: the rasteriser's plain C++ lanes instead of SSE2 (render/cpu/simd.h)
};

// A width x height renderer with `samples` per pixel (1, 2, 4 or 8; others round up, above 8
// to 8; Processing's default is 2). Past 1 GB of buffers it draws single-sampled, with the
// message the GL renderer gives. nullptr and `error` when the buffers cannot be allocated.
std::unique_ptr<Renderer> createCpuRenderer(int width, int height, int samples, const CpuRendererOptions& options,
                                            std::string& error);

// The pixel probe (probe.h, issue 20): from now on `r` keeps what makes each of `pixels`
// (sketch coordinates, y down; outside the picture: left out; none: no probe). False when r
// is not the CPU renderer.
namespace cpu { struct ProbeReport; }
bool setCpuProbes(Renderer& r, const std::vector<std::array<int, 2>>& pixels);
// Each probed pixel explained, as of the last frame (false: no probe set, or not the CPU
// renderer); brief: the overlay's shorter lines (probe.h).
bool cpuProbeReports(Renderer& r, std::vector<cpu::ProbeReport>& out, bool brief = false);

}  // namespace p3d
