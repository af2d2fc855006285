// targets.cpp - the CPU renderer's buffers (frame.h, Targets): allocated, resolved, written
// whole by updatePixels().
#include <algorithm>
#include <cstring>
#include <new>

#include "raster.h"
#include "simd.h"

namespace p3d::cpu {

SamplePattern standardPattern(int samples) {
  // D3D's standard patterns in 1/16 pixel from the centre, as GL drivers report them
  // (llvmpipe's 4x is this 4x; its glGetMultisamplefv gives these numbers in window coordinates).
  static const int p2[][2] = {{4, 4}, {-4, -4}};
  static const int p4[][2] = {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}};
  static const int p8[][2] = {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}};
  SamplePattern p;
  p.count = samples == 8 ? 8 : samples == 4 ? 4 : samples == 2 ? 2 : 1;
  const int(*table)[2] = p.count == 8 ? p8 : p.count == 4 ? p4 : p2;
  for (int s = 0; s < p.count; s++) {
    p.x[s] = p.count == 1 ? 128 : 128 + table[s][0] * 16;
    p.y[s] = p.count == 1 ? 128 : 128 + table[s][1] * 16;
  }
  return p;
}

bool allocateTargets(Targets& t, int width, int height, const SamplePattern& pattern, bool floats) {
  try {
    t.width = width, t.height = height, t.pattern = pattern, t.floats = floats;
    t.tilesX = (width + kTile - 1) / kTile, t.tilesY = (height + kTile - 1) / kTile;
    const size_t planes = size_t(t.tiles()) * size_t(pattern.count);
    // The samples as cleared to transparent black and depth 1, lazily (see Targets).
    t.colour8.reset(floats ? nullptr : new uint32_t[planes * t.planeSize()]);
    t.colourF.reset(floats ? new float[planes * 4 * t.planeSize()] : nullptr);
    t.depth.reset(new float[planes * t.planeSize()]);
    t.blockState.assign(size_t(t.tiles()) * kBlocksPerTile, Targets::kColourCleared | Targets::kDepthCleared);
    t.blockZmax.assign(size_t(t.tiles()) * kBlocksPerTile, 1.0f);
    t.blockZmin.assign(size_t(t.tiles()) * kBlocksPerTile, 1.0f);
    t.clearColour.assign(size_t(t.tiles()), glm::vec4(0));
    t.dirty.assign(size_t(t.tiles()), 0);
    t.picture8.assign(size_t(width) * size_t(height), 0u);
    t.pictureF.assign(floats ? size_t(width) * size_t(height) * 4 : 0, 0.0f);
    return true;
  } catch (const std::bad_alloc&) {
    t = Targets{};
    return false;
  }
}

// updatePixels() (contract C4): each pixel of the top-down picture into all of its samples.
// Depth is untouched (a block's pending clear of it stays pending); the colour is no longer
// the tile's clear. The picture is written too: the mean of equal samples is the sample
// itself (to the level; float targets within a rounding), so no resolve is due.
void writePicture(Targets& t, const uint8_t* rgba) {
  const size_t plane = t.planeSize();
  // Over the tiles' whole area: their samples beyond the window's edge get transparent black,
  // as a clear would give them (a block is then no longer "cleared").
  for (int gy = 0; gy < t.tilesY * kTile; gy++) {  // GL's rows: the bottom one first
    for (int x = 0; x < t.tilesX * kTile; x++) {
      const int tile = (gy / kTile) * t.tilesX + x / kTile;
      const size_t i = size_t(gy % kTile) * kTile + size_t(x % kTile);
      const bool inside = x < t.width && gy < t.height;
      static const uint8_t kNothing[4] = {0, 0, 0, 0};
      const uint8_t* p = inside ? rgba + (size_t(t.height - 1 - gy) * size_t(t.width) + size_t(x)) * 4 : kNothing;
      const uint32_t packed = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
      if (inside) {
        const size_t pixel = size_t(gy) * size_t(t.width) + size_t(x);
        t.picture8[pixel] = packed;
        if (t.floats)
          for (int ch = 0; ch < 4; ch++) t.pictureF[pixel * 4 + size_t(ch)] = float(p[ch]) / 255.0f;
      }
      for (int s = 0; s < t.pattern.count; s++) {
        if (t.floats) {
          for (int ch = 0; ch < 4; ch++) t.colourFAt(tile)[(size_t(s) * 4 + size_t(ch)) * plane + i] = float(p[ch]) / 255.0f;
        } else {
          t.colour8At(tile)[size_t(s) * plane + i] = packed;
        }
      }
    }
  }
  for (uint8_t& b : t.blockState) b &= uint8_t(~Targets::kColourCleared);
}

namespace {

// --- the resolve: each pixel's samples averaged ---
// RGBA8 as llvmpipe's resolve computes it (measured: it agrees to the level over the 87
// comparison scenes, where an integer average differs in one pixel of nine): each sample
// as a float (level / 255), summed in order, times 1 / S, back to a level halves-to-even.
template <class L>
typename L::F4 channel(typename L::I4 packed, int ch) {
  return toFloat(shiftRight(packed, 8 * ch) & L::splatI(255)) * L::splat(1.0f / 255.0f);
}
template <class L, int S>
typename L::I4 mean8(const typename L::I4 samples[S]) {
  typename L::I4 out = L::splatI(0);
  for (int ch = 0; ch < 4; ch++) {
    typename L::F4 acc = channel<L>(samples[0], ch);
    for (int s = 1; s < S; s++) acc = acc + channel<L>(samples[s], ch);
    out = out | shiftLeft(roundToInt(acc * L::splat(1.0f / float(S)) * L::splat(255.0f)), 8 * ch);
  }
  return out;
}
template <class L, int S, bool Float>
void resolveTileT(Targets& t, int tile) {
  using F4 = typename L::F4;
  using I4 = typename L::I4;
  const int x0 = (tile % t.tilesX) * kTile, y0 = (tile / t.tilesX) * kTile;
  const int w = std::min(kTile, t.width - x0), h = std::min(kTile, t.height - y0);
  const uint8_t* state = &t.blockState[size_t(tile) * kBlocksPerTile];
  const glm::vec4 clear = t.clearColour[size_t(tile)];
  const uint32_t clear8 = pack8(clear);
  for (int ly = 0; ly < h; ly++) {
    uint32_t* out8 = &t.picture8[size_t(y0 + ly) * size_t(t.width) + size_t(x0)];
    float* outF = Float ? &t.pictureF[(size_t(y0 + ly) * size_t(t.width) + size_t(x0)) * 4] : nullptr;
    for (int lx = 0; lx < w; lx += 4) {
      const int n = std::min(4, w - lx);
      const size_t i = size_t(ly) * kTile + size_t(lx);
      uint32_t px8[4];
      float pxF[4][4];
      if (state[(ly / kBlock) * (kTile / kBlock) + lx / kBlock] & Targets::kColourCleared) {
        for (int j = 0; j < 4; j++) {
          px8[j] = clear8;
          for (int ch = 0; ch < 4; ch++) pxF[ch][j] = unit(clear[ch]);
        }
      } else if (Float) {
        F4 avg[4];
        for (int ch = 0; ch < 4; ch++) {
          F4 acc = L::load(t.colourFAt(tile) + (size_t(0) * 4 + size_t(ch)) * t.planeSize() + i);
          for (int s = 1; s < S; s++) acc = acc + L::load(t.colourFAt(tile) + (size_t(s) * 4 + size_t(ch)) * t.planeSize() + i);
          avg[ch] = acc * L::splat(1.0f / float(S));
          store(pxF[ch], avg[ch]);
        }
        auto level = [](F4 c) {
          return truncate(min(max(c, L::splat(0.0f)), L::splat(1.0f)) * L::splat(255.0f) + L::splat(0.5f));
        };
        storeI(px8, level(avg[0]) | shiftLeft(level(avg[1]), 8) | shiftLeft(level(avg[2]), 16) |
                        shiftLeft(level(avg[3]), 24));
      } else if (S == 1) {
        storeI(px8, L::loadI(t.colour8At(tile) + i));
      } else {
        I4 samples[S];
        I4 same = L::splatI(-1);
        for (int s = 0; s < S; s++) {
          samples[s] = L::loadI(t.colour8At(tile) + size_t(s) * t.planeSize() + i);
          same = same & (samples[s] == samples[0]);
        }
        // Four pixels whose samples are all equal (inside a triangle, or the background beside
        // it: most of a frame) are their samples: the mean gives back every level v from v/255
        // summed S times (S = 2, 4, 8; all 256 levels checked by the test
        // CpuRaster.ResolveOfEqualSamplesIsTheSample). Skipping it: ambient's resolve (2x,
        // 400x300, --stats' resolve_ms) 0.067 -> 0.048 ms a frame, 3.5% of its frame.
        storeI(px8, bits(same) == 15 ? samples[0] : mean8<L, S>(samples));
      }
      if (n == 4) std::memcpy(out8 + lx, px8, 16);
      else std::memcpy(out8 + lx, px8, size_t(n) * 4);
      if (Float)
        for (int j = 0; j < n; j++)
          for (int ch = 0; ch < 4; ch++) outF[size_t(lx + j) * 4 + size_t(ch)] = pxF[ch][j];
    }
  }
}

template <class L>
void resolveTileWith(Targets& t, int tile) {
  switch (t.pattern.count * 2 + (t.floats ? 1 : 0)) {
    case 2: return resolveTileT<L, 1, false>(t, tile);
    case 3: return resolveTileT<L, 1, true>(t, tile);
    case 4: return resolveTileT<L, 2, false>(t, tile);
    case 5: return resolveTileT<L, 2, true>(t, tile);
    case 8: return resolveTileT<L, 4, false>(t, tile);
    case 9: return resolveTileT<L, 4, true>(t, tile);
    case 16: return resolveTileT<L, 8, false>(t, tile);
    default: return resolveTileT<L, 8, true>(t, tile);
  }
}

}  // namespace

void resolveTile(Targets& targets, int tile, bool reference) {
  if (!targets.dirty[size_t(tile)]) return;
  if (reference) resolveTileWith<Scalar>(targets, tile);
  else resolveTileWith<Lanes>(targets, tile);
  targets.dirty[size_t(tile)] = 0;
}

}  // namespace p3d::cpu
