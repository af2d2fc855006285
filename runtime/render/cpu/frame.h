// frame.h - what the CPU renderer's two stages hand each other.
//
//   draw() ──vertex stage (geometry.cpp)──> Frame: window-space vertices, triangles, per-tile lists
//   flush  ──raster stage (raster.cpp), one 64x64 tile at a time on two threads──> Targets
//
// A frame's triangles wait in the Frame until something needs the picture (endFrame(),
// loadPixels(), save()); then every tile draws its own list, in draw order, with its colour and
// depth samples in cache, and resolves them into the picture.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "../../core/renderer.h"
#include "../../shading/shade.h"

namespace p3d::cpu {

constexpr int kTile = 64;          // pixels a side of a tile
constexpr int kBlock = 8;          // pixels a side of a block (accepted, rejected, depth-tested whole)
constexpr int kBlocksPerTile = (kTile / kBlock) * (kTile / kBlock);
constexpr int kSubpixel = 256;     // window positions are snapped to 1/256 pixel (llvmpipe's 8 bits)
constexpr int kMaxSamples = 8;
constexpr int kMaxAttributes = 16;

// Where a pixel's samples lie: 1/256 pixel from its lower-left corner, GL window coordinates
// (y up). The standard patterns (D3D's, which GL drivers report through glGetMultisamplefv):
// 1 sample at the centre; 2 at (0.75, 0.75), (0.25, 0.25); 4 at llvmpipe's (0.375, 0.125),
// (0.875, 0.375), (0.125, 0.625), (0.625, 0.875); 8 at the standard eight.
struct SamplePattern {
  int count = 1;
  int x[kMaxSamples] = {128}, y[kMaxSamples] = {128};
};
SamplePattern standardPattern(int samples);  // samples: 1, 2, 4 or 8

// A vertex in window space, as the rasteriser reads it.
struct RasterVertex {
  float x = 0, y = 0;    // window position in pixels (y up), unsnapped: the colour planes use these
  float z = 0;           // window depth, 0 (near) .. 1 (far)
  float invW = 1;        // 1 / w_clip: perspective-correct interpolation
  int32_t sx = 0, sy = 0;  // x, y snapped to 1/256 pixel: coverage uses only these
  uint32_t attr = 0;     // its attributes: Frame::attributes[attr ...], front set then back set
};

// How a triangle's pixels get their colour (raster.cpp has one function for each).
enum class Shading : uint8_t {
  Interpolated,  // rgba per vertex (unlit, flat, Gouraud, strokes, points): interpolateColour()
  PerPixel,      // eye-space P and N per vertex, lit at every pixel (Phong shading): phongShade()
  Glyph,         // atlas u, v per vertex; the colour's alpha times the coverage: glyphColour()
};

// What one draw's triangles share.
struct DrawState {
  Shading shading = Shading::Interpolated;
  int attributes = 4;        // floats per vertex and side
  bool twoSided = false;     // the vertices carry a back set (Gouraud: lit with -N)
  bool blend = false;        // some pixel may have alpha < 1 (else a plain store is the same)
  bool depthTest = true, depthWrite = true;
  bool roundPoints = false;  // point(): attributes 4, 5 are the corner; outside the disc is discarded
  // PerPixel: the lighting (C1), with k_d and k_a per vertex for beginShape() shapes.
  bool vertexColours = false;
  bool orthographic = false;
  shading::MaterialParams material;
  shading::LightParams lights[kMaxLights];
  int lightCount = 0;
  // Glyph
  const GlyphAtlas* atlas = nullptr;
  glm::vec4 colour{1};
};

struct Triangle {
  uint32_t v[3];    // into Frame::vertices
  uint32_t state;   // into Frame::states
  bool back;        // seen from behind (counter-clockwise on screen): the back set, -N
};

// A frame's work since the last flush. Each tile's list holds, in draw order, triangle indices
// and (with kCommand set) indices of commands (clears).
struct Command {
  enum Kind : uint8_t { ClearAll, ClearDepth } kind = ClearAll;
  glm::vec4 colour{0};
};
constexpr uint32_t kCommand = 0x80000000u;

struct ProbeCapture;  // probe.h

struct Frame {
  ProbeCapture* probe = nullptr;  // set while a pixel is probed (probe.h); the stages note what they make of it
  std::vector<RasterVertex> vertices;
  std::vector<float> attributes;
  std::vector<Triangle> triangles;
  std::vector<DrawState> states;
  std::vector<Command> commands;
  std::vector<std::vector<uint32_t>> bins;  // per tile
  bool empty() const { return triangles.empty() && commands.empty(); }
  void reset() {
    vertices.clear(), attributes.clear(), triangles.clear(), states.clear(), commands.clear();
    for (auto& b : bins) b.clear();
  }
};

// A colour channel as a colour buffer stores it: clamped to [0, 1], NaN as 0; packed as RGBA8.
inline float unit(float c) { return std::min(1.0f, std::max(0.0f, c)); }
inline uint32_t pack8(glm::vec4 c) {
  auto q = [](float v) { return uint32_t(unit(v) * 255.0f + 0.5f); };
  return q(c.r) | q(c.g) << 8 | q(c.b) << 16 | q(c.a) << 24;
}

// The multisampled colour and depth buffers, tile by tile, and the resolved picture.
// In a tile, sample s of pixel (x, y) is at plane s, index y * kTile + x (tile coordinates,
// y up). Colour: RGBA8 (r in the low byte), or with float targets four float planes (r, g, b,
// a) per sample. A block whose colour (depth) is still its tile's last clear is not written
// until something draws there (blockState): a clear costs nothing where nothing is drawn.
struct Targets {
  int width = 0, height = 0, tilesX = 0, tilesY = 0;
  SamplePattern pattern;
  bool floats = false;
  // Not initialised when allocated: every block starts as cleared (blockState), so no sample
  // is read before a clear or a draw writes it (zero-filling them was a third of a blank
  // sketch's start-up: page faults, by perf).
  std::unique_ptr<uint32_t[]> colour8;  // tiles x samples x kTile^2
  std::unique_ptr<float[]> colourF;     // tiles x samples x 4 x kTile^2
  std::unique_ptr<float[]> depth;       // tiles x samples x kTile^2
  enum : uint8_t { kColourCleared = 1, kDepthCleared = 2 };
  std::vector<uint8_t> blockState;  // tiles x kBlocksPerTile
  std::vector<float> blockZmax;     // tiles x kBlocksPerTile: no depth in the block is larger
  std::vector<float> blockZmin;     // tiles x kBlocksPerTile: no depth in the block is smaller
  std::vector<glm::vec4> clearColour;  // per tile: its last clear
  std::vector<uint8_t> dirty;          // per tile: changed since its last resolve
  // The resolved picture, GL rows (bottom first): RGBA8, and RGBA floats with float targets.
  std::vector<uint32_t> picture8;
  std::vector<float> pictureF;

  int tiles() const { return tilesX * tilesY; }
  size_t planeSize() const { return size_t(kTile) * kTile; }
  uint32_t* colour8At(int tile) { return &colour8[size_t(tile) * size_t(pattern.count) * planeSize()]; }
  float* colourFAt(int tile) { return &colourF[size_t(tile) * size_t(pattern.count) * 4 * planeSize()]; }
  float* depthAt(int tile) { return &depth[size_t(tile) * size_t(pattern.count) * planeSize()]; }
};

}  // namespace p3d::cpu
