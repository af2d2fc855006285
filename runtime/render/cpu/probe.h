// probe.h - the numbers behind one pixel (issue 20: `--probe X,Y`, the F1 overlay).
//
// While a probe is set, the CPU renderer keeps, for one pixel, what it writes into each of its
// samples, in order: the clears, and for every triangle that shows there its draw state, its
// corners and attributes (and, for lit vertex colours, the point and normal each corner was
// lit at). explainProbe() then re-derives the pixel from that record with the shared lighting
// code (runtime/shading/lighting.h through shade.h, the functions that drew it) and says which
// shape and light, the vectors and angles, each term, the interpolation weights and each
// sample's share. Its colour is computed again, not copied from the picture, so the test
// `probe.*` can hold it to the pixel.
//
// Capturing costs nothing when no probe is set (one test of an empty list per written group
// of four pixels). Several pixels can be probed at once (the test `probe.*` probes many).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "frame.h"

namespace p3d::cpu {

// The point and normal a vertex colour was lit at (geometry.cpp), for a lit Interpolated fill.
struct ProbeVertex {
  bool known = false;  // false: unlit, or a vertex made by clipping (its colour interpolated)
  bool flat = false;   // flat shading: P is the triangle's centroid
  glm::vec3 P{0}, N{0};  // eye space; N unit, the front side's
  glm::vec4 kd{0};
  glm::vec3 ka{0};
};

// What the renderer knew of the draw a frame state came from (cpu_renderer.cpp).
struct ProbeLabel {
  std::string shape = "shape";  // "sphere()", "box()", "beginShape() shape", "text()"...
  std::string part = "fill";    // fill, stroke, point, text
  int draw = 0;                 // the draw call's number in the frame, from 1
  std::vector<std::string> lights;  // per light in DrawState::lights: its kind and its number in the sketch
};

struct ProbeWrite {
  enum Kind : uint8_t { Clear, Triangle } kind = Triangle;
  // Clear: what set the samples: "background" (a clear), "updatePixels()" (the picture
  // written), "before" (the sample as it was when the probe was set).
  const char* source = "background";
  uint32_t samples = 0;  // bit s: sample s was written
  glm::vec4 colour{0};   // Clear: the colour; Triangle: what the rasteriser computed (text only uses it)
  // Triangle:
  DrawState state;
  ProbeLabel label;
  RasterVertex v[3];     // the corners as the rasteriser walked them
  float attr[3][kMaxAttributes] = {};
  ProbeVertex lit[3];
  bool back = false;
};

// One probed pixel: what was written into its samples, oldest first (a clear starts again).
struct ProbePixel {
  int x = 0, y = 0;  // GL window coordinates (y up)
  std::vector<ProbeWrite> writes;
  // Samples set to `colour` by `source` (see ProbeWrite::source); what was there is gone.
  void noteClear(glm::vec4 colour, uint32_t samples, const char* source = "background");
};

struct ProbeCapture {
  // Per frame vertex and state of the frame being drawn (cleared with the frame).
  std::vector<ProbeVertex> vertices;
  std::vector<ProbeLabel> labels;
  std::vector<ProbePixel> pixels;
  // From the rasteriser: triangle (corners v of frame f, attributes attr, state index) wrote
  // `samples` of pixel p with `colour`.
  void noteTriangle(ProbePixel& p, const Frame& f, size_t state, const RasterVertex* const v[3],
                    const float* const attr[3], bool back, uint32_t samples, const float colour[4]) const;
};

// The probe's answer.
struct ProbeReport {
  bool covered = false;       // something was recorded for the pixel
  glm::vec3 unrounded{0};     // the pixel's colour before the final rounding, 0-255
  int rgb[3] = {0, 0, 0};     // after it (what the picture should hold)
  std::vector<std::string> lines;  // the explanation, one line each, for the terminal and the overlay
};

// The pixel re-derived from its record (x, y in sketch coordinates, y down, for the text).
// brief: shorter lines for the overlay (two decimals, Greek letters, Gouraud's terms at the
// corner that weighs most only).
ProbeReport explainProbe(const ProbePixel& pixel, const SamplePattern& pattern, bool floatTargets, int x, int y,
                         bool brief = false);

}  // namespace p3d::cpu
