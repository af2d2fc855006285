// raster.cpp - the raster stage (see raster.h): coverage, depth, colour, blending, resolve.
//
// Coverage follows llvmpipe (Debian 12's Mesa), the GL the tests hold this renderer to, so that
// the two agree sample for sample: vertices snapped to 1/256 pixel (the vertex stage does it),
// integer edge functions evaluated at the sample positions, GL's fill rule for samples exactly
// on an edge. Colour is evaluated once per pixel, at its centre, for every sample the triangle
// covers there (multisampling without sample shading, as GL does); depth per sample.
//
// How a pixel gets its colour (the chapter's I_L, I_R, I_P and GL's perspective-correct
// barycentrics): pixel_colour.h. The buffers, the resolve and updatePixels(): targets.cpp.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

#include "pixel_colour.h"
#include "probe.h"
#include "simd.h"

namespace p3d::cpu {

namespace {

constexpr uint32_t kNone = ~0u;  // a sample no deferred triangle shows in

// One edge of a clockwise triangle as an integer function of pixel (px, py) and sample s:
//   E(px, py, s) = C + A px + B py + off[s],   inside (or on an edge GL's fill rule keeps): E >= 0.
// For the edge from corner k to corner k+1 (snapped, 1/256 px) and the sample at
// Q = (256 px + sx, 256 py + sy):  E = dy (Qx - Xk) - dx (Qy - Yk) + bias, with bias = -1 for
// the edges that may not keep a sample lying exactly on them (right and bottom edges).
struct Edge {
  int64_t C, A, B;
  int64_t off[kMaxSamples];
  int64_t offMin, offMax;
  int64_t at(int px, int py) const { return C + A * px + B * py; }
};

// One triangle's coverage and depth, set up for one tile.
struct CoverSetup {
  Edge edge[3];
  bool small;              // every edge under 2048 px (|dx| + |dy|): a block's values fit in int32
  int px0, px1, py0, py1;  // the pixels it can touch (inclusive), within the tile
  float z0, zx, zy;        // depth plane: z = z0 + zx (X - ox) + zy (Y - oy)
  float zMin, zMax;        // the smallest and largest corner depth
};

template <class L, int S, bool Float>
class TileRaster {
  using F4 = typename L::F4;
  using I4 = typename L::I4;

 public:
  TileRaster(const Frame& f, Targets& t, int tile, TileScratch& scratch) : f_(f), t_(t), tile_(tile), x_(scratch) {
    x0_ = (tile % t.tilesX) * kTile, y0_ = (tile / t.tilesX) * kTile;
    for (int s = 0; s < S; s++) {
      if (Float) {
        for (int c = 0; c < 4; c++) colourF_[s][c] = t.colourFAt(tile) + (size_t(s) * 4 + size_t(c)) * t.planeSize();
      } else {
        colour8_[s] = t.colour8At(tile) + size_t(s) * t.planeSize();
      }
      depth_[s] = t.depthAt(tile) + size_t(s) * t.planeSize();
      fx_[s] = float(t.pattern.x[s]) / kSubpixel;
      fy_[s] = float(t.pattern.y[s]) / kSubpixel;
    }
    blockState_ = &t.blockState[size_t(tile) * kBlocksPerTile];
    blockZmax_ = &t.blockZmax[size_t(tile) * kBlocksPerTile];
    blockZmin_ = &t.blockZmin[size_t(tile) * kBlocksPerTile];
    if (x_.ids.size() < size_t(S) * t.planeSize()) x_.ids.assign(size_t(S) * t.planeSize(), kNone);
    for (int s = 0; s < S; s++) ids_[s] = &x_.ids[size_t(s) * t.planeSize()];
    x_.setups.clear();
    x_.planes.clear();
    if (f.probe)
      for (ProbePixel& p : f.probe->pixels)
        if (p.x >= x0_ && p.x < x0_ + kTile && p.y >= y0_ && p.y < y0_ + kTile)
          probes_.push_back({size_t(p.y - y0_) * kTile + size_t((p.x - x0_) & ~3), (p.x - x0_) & 3, &p});
  }

  void run() {
    for (uint32_t entry : f_.bins[size_t(tile_)]) {
      if (entry & kCommand) {
        shadeVisible();
        command(f_.commands[entry & ~kCommand]);
        continue;
      }
      const Triangle& tri = f_.triangles[entry];
      const DrawState& st = f_.states[tri.state];
      // Opaque fills only record which triangle each sample shows; the rest (translucent,
      // text, round points: the colour decides what is written) are shaded as they come.
      const bool deferred = !st.blend && !st.roundPoints && st.shading != Shading::Glyph;
      if (!deferred) shadeVisible();
      else if (x_.setups.size() >= (1u << 20)) shadeVisible();
      rasterTriangle(tri, deferred);
    }
    shadeVisible();
  }

 private:
  // --- clears: nothing is written, the blocks only remember (see Targets) ---
  void command(const Command& c) {
    const uint8_t bits = c.kind == Command::ClearAll ? Targets::kColourCleared | Targets::kDepthCleared
                                                     : Targets::kDepthCleared;
    if (c.kind == Command::ClearAll) t_.clearColour[size_t(tile_)] = c.colour, t_.dirty[size_t(tile_)] = 1;
    for (int b = 0; b < kBlocksPerTile; b++) blockState_[b] |= bits, blockZmax_[b] = blockZmin_[b] = 1.0f;
  }

  // A block's cleared colour and depth written out before anything is drawn into it.
  void materialise(int block) {
    const uint8_t st = blockState_[block];
    if (!st) return;
    const int bx = (block % (kTile / kBlock)) * kBlock, by = (block / (kTile / kBlock)) * kBlock;
    const glm::vec4 c = t_.clearColour[size_t(tile_)];
    const uint32_t packed = pack8(c);
    for (int s = 0; s < S; s++)
      for (int r = 0; r < kBlock; r++) {
        const size_t i = size_t(by + r) * kTile + size_t(bx);
        if (st & Targets::kColourCleared) {
          if (Float) {
            for (int ch = 0; ch < 4; ch++) std::fill_n(colourF_[s][ch] + i, kBlock, unit(c[ch]));
          } else {
            std::fill_n(colour8_[s] + i, kBlock, packed);
          }
        }
        if (st & Targets::kDepthCleared) std::fill_n(depth_[s] + i, kBlock, 1.0f);
      }
    blockState_[block] = 0;
  }

  // --- rasterisation: the triangle's edge functions for this tile ---
  void rasterTriangle(const Triangle& tri, bool deferred) {
    ShadeSetup ss;
    const DrawState& st = f_.states[tri.state];
    ss.state = &st;
    ss.back = tri.back;
    const uint32_t side = tri.back && st.twoSided ? uint32_t(st.attributes) : 0;
    int order[3] = {0, 1, 2};
    if (tri.back) std::swap(order[1], order[2]);  // counter-clockwise: walk it the other way
    for (int k = 0; k < 3; k++) {
      ss.v[k] = &f_.vertices[tri.v[order[k]]];
      ss.attr[k] = &f_.attributes[ss.v[k]->attr + side];
    }
    ss.ox = ss.v[0]->x, ss.oy = ss.v[0]->y;

    CoverSetup cs;
    int64_t X[3], Y[3];
    for (int k = 0; k < 3; k++) X[k] = ss.v[k]->sx, Y[k] = ss.v[k]->sy;
    // The pixels whose samples can be inside: rows py with a sample between the lowest and
    // highest corner (py * 256 + sy in [minY, maxY]), likewise columns; an arithmetic shift
    // is a floor.
    const SamplePattern& pat = t_.pattern;
    int minSx = kSubpixel, maxSx = 0, minSy = kSubpixel, maxSy = 0;
    for (int s = 0; s < S; s++)
      minSx = std::min(minSx, pat.x[s]), maxSx = std::max(maxSx, pat.x[s]), minSy = std::min(minSy, pat.y[s]),
      maxSy = std::max(maxSy, pat.y[s]);
    const int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
    const int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
    cs.px0 = int(std::max<int64_t>(x0_, -((maxSx - minX) >> 8)));
    cs.px1 = int(std::min<int64_t>(std::min(x0_ + kTile, t_.width) - 1, (maxX - minSx) >> 8));
    cs.py0 = int(std::max<int64_t>(y0_, -((maxSy - minY) >> 8)));
    cs.py1 = int(std::min<int64_t>(std::min(y0_ + kTile, t_.height) - 1, (maxY - minSy) >> 8));
    if (cs.px0 > cs.px1 || cs.py0 > cs.py1) return;

    cs.small = true;
    for (int k = 0; k < 3; k++) {
      const int j = (k + 1) % 3;
      const int64_t dx = X[j] - X[k], dy = Y[j] - Y[k];
      // GL's fill rule (as llvmpipe applies it, y up): a sample exactly on an edge belongs to
      // the triangle for a left edge (going up, dy > 0) or a top edge (horizontal, going right).
      const int64_t bias = (dy > 0 || (dy == 0 && dx > 0)) ? 0 : -1;
      Edge& e = cs.edge[k];
      e.A = dy * kSubpixel;
      e.B = -dx * kSubpixel;
      e.C = -dy * X[k] + dx * Y[k] + bias;
      e.offMin = INT64_MAX, e.offMax = INT64_MIN;
      for (int s = 0; s < S; s++) {
        e.off[s] = dy * pat.x[s] - dx * pat.y[s];
        e.offMin = std::min(e.offMin, e.off[s]), e.offMax = std::max(e.offMax, e.off[s]);
      }
      if (std::abs(dx) + std::abs(dy) >= (int64_t(1) << 19)) cs.small = false;
    }
    // A triangle over a few pixels often covers none of their samples (a sphere at detail 200
    // has triangles of a third of a pixel): tested here, before the rest of the setup, with
    // the walk's own edge functions. Measured on specular at mouse 399,299 (two such spheres,
    // 2x): 40% of its triangle-tile pairs end here; its frame 3.5-5.7% faster (11 alternating
    // runs, load ~5). Nothing else changes: the walk would have written nothing.
    if ((cs.px1 - cs.px0 + 1) * (cs.py1 - cs.py0 + 1) <= 4 && !coversASample(cs)) return;

    // Depth: window z is linear in screen space (no perspective division), a plane through
    // the three corners, evaluated at each sample.
    {
      const RasterVertex &a = *ss.v[0], &b = *ss.v[1], &c = *ss.v[2];
      const double ux = double(b.x) - a.x, uy = double(b.y) - a.y, wx = double(c.x) - a.x, wy = double(c.y) - a.y;
      const double det = ux * wy - uy * wx;
      const double dzb = double(b.z) - a.z, dzc = double(c.z) - a.z;
      cs.z0 = a.z;
      cs.zx = det != 0.0 ? float((dzb * wy - dzc * uy) / det) : 0.0f;
      cs.zy = det != 0.0 ? float((dzc * ux - dzb * wx) / det) : 0.0f;
      cs.zMin = std::min({a.z, b.z, c.z}), cs.zMax = std::max({a.z, b.z, c.z});
    }

    uint32_t id = kNone;
    if (deferred) {
      id = uint32_t(x_.setups.size());
      x_.setups.push_back(ss);
    }
    // The blocks over the triangle's pixels: per edge, E at each block's corner (stepping by
    // 8A, 8B) and its smallest and largest offsets over a whole block's samples; the depth
    // plane likewise, with a margin for its float evaluation.
    const int bx0 = (cs.px0 - x0_) / kBlock, bx1 = (cs.px1 - x0_) / kBlock;
    const int by0 = (cs.py0 - y0_) / kBlock, by1 = (cs.py1 - y0_) / kBlock;
    BlockStep b;
    for (int k = 0; k < 3; k++) {
      const Edge& e = cs.edge[k];
      b.hiOff[k] = e.offMax + std::max<int64_t>(0, 7 * e.A) + std::max<int64_t>(0, 7 * e.B);
      b.loOff[k] = e.offMin + std::min<int64_t>(0, 7 * e.A) + std::min<int64_t>(0, 7 * e.B);
    }
    const double zx = cs.zx, zy = cs.zy;
    b.zLo = std::min(0.0, 8 * zx) + std::min(0.0, 8 * zy), b.zHi = std::max(0.0, 8 * zx) + std::max(0.0, 8 * zy);
    const double spanX = std::max(std::fabs(cs.px0 - double(ss.ox)), std::fabs(cs.px1 + 8.0 - ss.ox));
    const double spanY = std::max(std::fabs(cs.py0 - double(ss.oy)), std::fabs(cs.py1 + 8.0 - ss.oy));
    b.zMargin = 1e-6 * (std::fabs(double(cs.z0)) + std::fabs(zx) * spanX + std::fabs(zy) * spanY);
    for (int by = by0; by <= by1; by++) {
      const int pyb = y0_ + by * kBlock;
      for (int k = 0; k < 3; k++) b.E[k] = cs.edge[k].at(x0_ + bx0 * kBlock, pyb);
      b.z = cs.z0 + zx * (x0_ + bx0 * kBlock - double(ss.ox)) + zy * (pyb - double(ss.oy));
      for (int bx = bx0; bx <= bx1; bx++) {
        rasterBlock(cs, ss, id, bx, by, b);
        for (int k = 0; k < 3; k++) b.E[k] += kBlock * cs.edge[k].A;
        b.z += kBlock * zx;
      }
    }
  }

  // Whether some sample of the triangle's pixels is inside all three edges (as exactCoverage()).
  static bool coversASample(const CoverSetup& cs) {
    for (int py = cs.py0; py <= cs.py1; py++)
      for (int px = cs.px0; px <= cs.px1; px++)
        for (int s = 0; s < S; s++) {
          bool in = true;
          for (int k = 0; k < 3; k++) in = in && cs.edge[k].at(px, py) + cs.edge[k].off[s] >= 0;
          if (in) return true;
        }
    return false;
  }

  // Per edge, E at the current block's lower-left pixel (sample offset 0) and its extremes over
  // a block; the depth plane there and its extremes.
  struct BlockStep {
    int64_t E[3], hiOff[3], loOff[3];
    double z, zLo, zHi, zMargin;
  };

  // --- one 8x8 block: accepted, rejected, or tested sample by sample ---
  enum class Cover { Outside, Inside, Partial };
  // Per edge, the smallest and largest E over the block's samples (E is linear, so its
  // extremes lie at the block's corners).
  static Cover classifyBlock(const BlockStep& b, bool straddles[3]) {
    bool inside = true;
    for (int k = 0; k < 3; k++) {
      if (b.E[k] + b.hiOff[k] < 0) return Cover::Outside;  // every sample outside this edge
      straddles[k] = b.E[k] + b.loOff[k] < 0;
      inside = inside && !straddles[k];
    }
    return inside ? Cover::Inside : Cover::Partial;
  }

  // The coarse depth tests. The triangle's depth over the block lies between its plane's
  // extremes at the block's corners (and its own corners' depths), less or more a margin for
  // float rounding. Strictly behind the block's farthest stored depth: no sample can pass
  // LEQUAL (the block is skipped). No farther than the nearest stored depth: every sample it
  // covers passes (no depth need be read).
  enum class Depth { Behind, Test, InFront };
  struct DepthBounds {
    float nearest, farthest;
  };
  static DepthBounds depthBounds(const CoverSetup& cs, const BlockStep& b) {
    return {float(std::max(b.z + b.zLo, double(cs.zMin)) - b.zMargin),
            float(std::min(b.z + b.zHi, double(cs.zMax)) + b.zMargin)};
  }
  Depth coarseDepthTest(const DepthBounds& z, int block) const {
    if (z.nearest > blockZmax_[block]) return Depth::Behind;
    if (z.farthest <= blockZmin_[block]) return Depth::InFront;
    return Depth::Test;
  }

  void rasterBlock(const CoverSetup& cs, ShadeSetup& ss, uint32_t id, int bx, int by, const BlockStep& b) {
    const DrawState& st = *ss.state;
    bool straddles[3];
    const Cover cover = classifyBlock(b, straddles);
    if (cover == Cover::Outside) return;
    const int block = by * (kTile / kBlock) + bx;
    const DepthBounds bounds = depthBounds(cs, b);
    const Depth depth = st.depthTest ? coarseDepthTest(bounds, block) : Depth::InFront;
    if (depth == Depth::Behind) return;
    const bool testEach = depth == Depth::Test;
    materialise(block);
    t_.dirty[size_t(tile_)] = 1;
    // The block's pixels the triangle can touch, widened to whole groups of 4 columns.
    const int pxb = x0_ + bx * kBlock, pyb = y0_ + by * kBlock;
    const int c0 = std::max(cs.px0, pxb) & ~3, c1 = std::min(cs.px1, pxb + kBlock - 1) | 3;
    const int r0 = std::max(cs.py0, pyb), r1 = std::min(cs.py1, pyb + kBlock - 1);
    // Straddling edges as 32-bit lanes: at lane j of the group at column c, row r, sample s:
    //   E = rowE[k][s] + A (c - c0 + j), stepping by 4A a group, B a row. Edges the whole block
    // is inside contribute 0 (their values may not fit in 32 bits; they cannot say "outside").
    Walk w;
    w.c0 = c0, w.c1 = c1, w.r0 = r0, w.r1 = r1;
    w.lanes32 = cover == Cover::Inside || cs.small;  // inside: no edge used, every lane covered
    for (int k = 0; k < 3; k++) {
      const Edge& e = cs.edge[k];
      const bool used = w.lanes32 && straddles[k];
      const int64_t base = used ? b.E[k] + e.A * (c0 - pxb) + e.B * (r0 - pyb) : 0, A = used ? e.A : 0;
      for (int s = 0; s < S; s++) {
        const int64_t o = used ? base + e.off[s] : 0;
        w.rowE[k][s] = L::lanesI(int32_t(o), int32_t(o + A), int32_t(o + 2 * A), int32_t(o + 3 * A));
      }
      w.groupStep[k] = L::splatI(int32_t(4 * A));
      w.rowStep[k] = L::splatI(used ? int32_t(e.B) : 0);
    }
    if (id != kNone) {
      dirtyX0_ = std::min(dirtyX0_, c0 - x0_), dirtyX1_ = std::max(dirtyX1_, c1 - x0_);
      dirtyY0_ = std::min(dirtyY0_, r0 - y0_), dirtyY1_ = std::max(dirtyY1_, r1 - y0_);
    }
    const bool inside = cover == Cover::Inside, writeDepth = st.depthWrite && st.depthTest;
    bool all;  // every sample of the rectangle passed
    if (id == kNone) all = testEach ? walkRows<false, false, true, false>(cs, ss, id, w, writeDepth)
                                    : walkRows<false, false, false, false>(cs, ss, id, w, writeDepth);
    else if (inside && !testEach) all = writeDepth ? walkRows<true, true, false, true>(cs, ss, id, w, true)
                                                   : walkRows<true, true, false, false>(cs, ss, id, w, false);
    else if (inside) all = walkRows<true, true, true, true>(cs, ss, id, w, writeDepth);
    else if (testEach) all = walkRows<true, false, true, true>(cs, ss, id, w, writeDepth);
    else all = walkRows<true, false, false, true>(cs, ss, id, w, writeDepth);  // no depth test (C4)
    // The block's depth bounds: what was written lies within the triangle's. Where every
    // sample of the block now holds this triangle's depth, its bound is the block's.
    const bool full = inside && c0 == pxb && c1 == pxb + kBlock - 1 && r0 == pyb && r1 == pyb + kBlock - 1;
    if (writeDepth) {
      if (full && all && id != kNone) blockZmax_[block] = std::min(blockZmax_[block], bounds.farthest);
      blockZmin_[block] = std::min(blockZmin_[block], bounds.nearest);
    }
  }

  // What rasterBlock() hands the walk over its rectangle's groups.
  struct Walk {
    int c0, c1, r0, r1;
    bool lanes32;
    I4 rowE[3][S], groupStep[3], rowStep[3];
  };

  // The rectangle's groups of four pixels, row by row: coverage, depth, and the write (the
  // deferred triangle's id, or the colour now). The cases as compile-time flags, so that each
  // loop has only its own work: `Inside` (every sample covered), `TestEach` (the depth test
  // per sample; else every covered sample passes), `Deferred`, `WriteDepth`. Returns whether
  // every sample passed.
  template <bool Deferred, bool Inside, bool TestEach, bool WriteDepth>
  bool walkRows(const CoverSetup& cs, ShadeSetup& ss, uint32_t id, Walk& w, bool writeDepth) {
    const DrawState& st = *ss.state;
    const F4 zx = L::splat(cs.zx), lane = L::lanes(0, 1, 2, 3);
    F4 sampleX[S];
    for (int s = 0; s < S; s++) sampleX[s] = L::splat(fx_[s]) + lane;
    const I4 idLanes = L::splatI(int32_t(id)), ones = L::splatI(-1);
    bool all = true;
    for (int py = w.r0; py <= w.r1; py++) {
      I4 e[3][S];
      if (!Inside)
        for (int k = 0; k < 3; k++)
          for (int s = 0; s < S; s++) e[k][s] = w.rowE[k][s];
      F4 rowZ[S];
      const float dyRow = float(py) - ss.oy;
      for (int s = 0; s < S; s++) rowZ[s] = L::splat(cs.z0 + cs.zy * (dyRow + fy_[s]));
      const size_t rowIdx = size_t(py - y0_) * kTile - size_t(x0_);
      for (int px = w.c0; px <= w.c1; px += 4) {
        I4 covered[S];
        if (Inside) {
          for (int s = 0; s < S; s++) covered[s] = ones;
        } else {
          I4 anyCovered = L::splatI(0);
          if (w.lanes32) {
            for (int s = 0; s < S; s++) {
              covered[s] = andNot(negative(e[0][s] | e[1][s] | e[2][s]), ones);
              for (int k = 0; k < 3; k++) e[k][s] = e[k][s] + w.groupStep[k];
              anyCovered = anyCovered | covered[s];
            }
          } else {
            exactCoverage(cs, px, py, covered);
            for (int s = 0; s < S; s++) anyCovered = anyCovered | covered[s];
          }
          if (!bits(anyCovered)) {
            all = false;
            continue;
          }
        }
        const size_t idx = rowIdx + size_t(px);
        const F4 dx = L::splat(float(px) - ss.ox);
        F4 z[S];
        I4 pass[S], any = L::splatI(0);
        for (int s = 0; s < S; s++) {
          z[s] = rowZ[s] + zx * (dx + sampleX[s]);
          pass[s] = TestEach ? depthTest(z[s], L::load(depth_[s] + idx), covered[s]) : covered[s];
          if (TestEach || !Inside) any = any | pass[s];
        }
        if ((TestEach || !Inside) && !bits(any)) {
          all = false;
          continue;
        }
        if (Deferred) {  // the samples remember the triangle
          for (int s = 0; s < S; s++) {
            if (Inside && !TestEach) {
              storeI(ids_[s] + idx, idLanes);
              if (WriteDepth && writeDepth) store(depth_[s] + idx, z[s]);
              continue;
            }
            if (bits(pass[s]) != 15) all = false;
            storeI(ids_[s] + idx, select(pass[s], idLanes, L::loadI(ids_[s] + idx)));
            // (WriteDepth: the instantiation may write; writeDepth: this draw does, C4's mask)
            if (WriteDepth && writeDepth) store(depth_[s] + idx, select(pass[s], z[s], L::load(depth_[s] + idx)));
          }
          continue;
        }
        // Shaded now (translucent, text, round points): in draw order, blended.
        F4 rgba[4];
        I4 keep = ones;
        colourAt(ss, px, py, bits(any), rgba, &keep);
        const I4 packed = Float ? L::splatI(0) : pack(rgba);
        I4 written[S];
        for (int s = 0; s < S; s++) {
          const I4 m = written[s] = pass[s] & keep;
          if (bits(m) != 15) all = false;
          if (!bits(m)) continue;
          writeSamples(st, s, idx, m, rgba, packed);
          if (writeDepth) store(depth_[s] + idx, select(m, z[s], L::load(depth_[s] + idx)));
        }
        if (!probes_.empty()) probeNote(ss, idx, written, rgba);
      }
      if (!Inside)
        for (int k = 0; k < 3; k++)
          for (int s = 0; s < S; s++) w.rowE[k][s] = w.rowE[k][s] + w.rowStep[k];
    }
    return all;
  }

  // Coverage of a group from 64-bit edge functions (triangles too large for 32-bit lanes).
  void exactCoverage(const CoverSetup& cs, int px, int py, I4 covered[S]) const {
    for (int s = 0; s < S; s++) {
      int32_t m[4];
      for (int j = 0; j < 4; j++) {
        bool in = true;
        for (int k = 0; k < 3; k++) in = in && cs.edge[k].at(px + j, py) + cs.edge[k].off[s] >= 0;
        m[j] = in ? -1 : 0;
      }
      covered[s] = L::lanesI(m[0], m[1], m[2], m[3]);
    }
  }

  // GL's depth test as P3D sets it (glDepthFunc(GL_LEQUAL)): a sample passes when its depth
  // is no farther than the stored one, so a surface drawn again at the same depth shows.
  static I4 depthTest(F4 z, F4 stored, I4 covered) { return covered & (z <= stored); }

  // --- the deferred triangles' colours, once per pixel and triangle ---
  // Every group of four pixels the tile's opaque triangles reached: for each triangle that
  // shows in some of its samples, the colour at the four centres, into those samples.
  void shadeVisible() {
    if (x_.setups.empty()) return;
    const I4 none = L::splatI(int32_t(kNone)), ones = L::splatI(-1);
    for (int ly = dirtyY0_; ly <= dirtyY1_; ly++)
      for (int lx = dirtyX0_ & ~3; lx <= dirtyX1_; lx += 4) {
        const size_t idx = size_t(ly) * kTile + size_t(lx);
        I4 ids[S];
        for (int s = 0; s < S; s++) ids[s] = L::loadI(ids_[s] + idx);
        // Inside a triangle every sample of the four pixels shows it: one colour, plain stores.
        const int32_t one = first(ids[0]);
        I4 same = ones;
        for (int s = 0; s < S; s++) same = same & (ids[s] == L::splatI(one));
        if (bits(same) == 15) {
          if (uint32_t(one) == kNone) continue;
          ShadeSetup& ss = x_.setups[uint32_t(one)];
          F4 rgba[4];
          colourAt(ss, x0_ + lx, y0_ + ly, 15, rgba, nullptr);
          const I4 packed = Float ? L::splatI(0) : pack(rgba);
          for (int s = 0; s < S; s++) {
            writeSamples(*ss.state, s, idx, ones, rgba, packed, true);
            storeI(ids_[s] + idx, none);
          }
          if (!probes_.empty()) probeNote(ss, idx, nullptr, rgba);
          continue;
        }
        // On an edge: each triangle that shows, in turn.
        alignas(16) uint32_t list[S][4];
        for (int s = 0; s < S; s++) storeI(list[s], ids[s]);
        for (int s0 = 0; s0 < S; s0++)
          for (int j0 = 0; j0 < 4; j0++) {
            const uint32_t id = list[s0][j0];
            if (id == kNone) continue;
            const I4 mine = L::splatI(int32_t(id));
            I4 m[S], anyLane = L::splatI(0);
            for (int s = 0; s < S; s++) m[s] = ids[s] == mine, anyLane = anyLane | m[s];
            ShadeSetup& ss = x_.setups[id];
            F4 rgba[4];
            colourAt(ss, x0_ + lx, y0_ + ly, bits(anyLane), rgba, nullptr);
            const I4 packed = Float ? L::splatI(0) : pack(rgba);
            for (int s = 0; s < S; s++) {
              if (!bits(m[s])) continue;
              writeSamples(*ss.state, s, idx, m[s], rgba, packed);
              ids[s] = select(m[s], none, ids[s]);
              storeI(list[s], ids[s]);
            }
            if (!probes_.empty()) probeNote(ss, idx, m, rgba);
          }
        for (int s = 0; s < S; s++) storeI(ids_[s] + idx, none);
      }
    x_.setups.clear();
    x_.planes.clear();
    dirtyX0_ = dirtyY0_ = kTile, dirtyX1_ = dirtyY1_ = -1;
  }

  // The pixel probe (probe.h): triangle ss wrote the samples `masks` selects (null: all) of
  // the group at idx, which holds the probed pixel, with colours rgba.
  void probeNote(const ShadeSetup& ss, size_t idx, const I4* masks, const F4 rgba[4]) {
    for (const ProbeAt& at : probes_) {
      if (at.idx != idx) continue;
      uint32_t samples = 0;
      for (int s = 0; s < S; s++)
        if (!masks || (bits(masks[s]) >> at.lane & 1)) samples |= 1u << s;
      if (!samples) continue;
      const float colour[4] = {lane(rgba[0], at.lane), lane(rgba[1], at.lane), lane(rgba[2], at.lane),
                               lane(rgba[3], at.lane)};
      f_.probe->noteTriangle(*at.pixel, f_, size_t(ss.state - f_.states.data()), ss.v, ss.attr, ss.back, samples,
                             colour);
    }
  }

  // --- colour: pixel_colour.h (interpolation, Gouraud, Phong, text) ---
  void colourAt(ShadeSetup& ss, int px, int py, int lanesNeeded, F4 rgba[4], I4* keep) {
    PixelColour<L, S>(x_.planes).colourAt(ss, px, py, lanesNeeded, rgba, keep);
  }

  // --- the write: P3D's BLEND (contract C4), rgb = src a + dst (1 - a), alpha = src.a + dst.a ---
  // Colours are clamped to [0, 1] as GL clamps them for a fixed-point buffer (and P3D's fill
  // shaders do for float ones); RGBA8 rounds each sample to the nearest level.
  static F4 clamp01(F4 c) { return min(max(c, L::splat(0.0f)), L::splat(1.0f)); }
  static I4 level(F4 c) { return roundToInt(min(max(c * L::splat(255.0f), L::splat(0.0f)), L::splat(255.0f))); }
  static I4 pack(const F4 c[4]) {
    return level(c[0]) | shiftLeft(level(c[1]), 8) | shiftLeft(level(c[2]), 16) | shiftLeft(level(c[3]), 24);
  }
  static F4 channel(I4 packed, int ch) {
    return toFloat(shiftRight(packed, 8 * ch) & L::splatI(255)) * L::splat(1.0f / 255.0f);
  }
  void writeSamples(const DrawState& st, int s, size_t idx, I4 m, const F4 src[4], I4 packed, bool whole = false) {
    const F4 a = clamp01(src[3]), one = L::splat(1.0f);
    if (Float) {
      float* const* plane = colourF_[s];
      F4 out[4];
      for (int ch = 0; ch < 4; ch++) out[ch] = clamp01(src[ch]);
      if (st.blend) {
        for (int ch = 0; ch < 3; ch++) out[ch] = out[ch] * a + L::load(plane[ch] + idx) * (one - a);
        out[3] = min(a + L::load(plane[3] + idx), one);
      }
      for (int ch = 0; ch < 4; ch++) store(plane[ch] + idx, select(m, out[ch], L::load(plane[ch] + idx)));
      return;
    }
    uint32_t* plane = colour8_[s];
    if (whole && !st.blend) return storeI(plane + idx, packed);
    const I4 old = L::loadI(plane + idx);
    if (st.blend) {
      F4 out[4];
      for (int ch = 0; ch < 3; ch++) out[ch] = clamp01(src[ch]) * a + channel(old, ch) * (one - a);
      out[3] = a + channel(old, 3);
      packed = pack(out);
    }
    storeI(plane + idx, select(m, packed, old));
  }

  const Frame& f_;
  Targets& t_;
  int tile_, x0_ = 0, y0_ = 0;
  TileScratch& x_;
  uint32_t* colour8_[S] = {};
  float* colourF_[S][4] = {};
  float* depth_[S] = {};
  uint32_t* ids_[S] = {};
  float fx_[S], fy_[S];
  uint8_t* blockState_ = nullptr;
  float* blockZmax_ = nullptr;
  float* blockZmin_ = nullptr;
  int dirtyX0_ = kTile, dirtyX1_ = -1, dirtyY0_ = kTile, dirtyY1_ = -1;  // pixels with deferred samples
  struct ProbeAt {     // a probed pixel in this tile: its group of four, its lane there
    size_t idx;
    int lane;
    ProbePixel* pixel;
  };
  std::vector<ProbeAt> probes_;  // (empty, no allocation, when nothing is probed here)
};

template <class L>
void rasterTileWith(const Frame& f, Targets& t, int tile, TileScratch& x) {
  switch (t.pattern.count * 2 + (t.floats ? 1 : 0)) {
    case 2: return TileRaster<L, 1, false>(f, t, tile, x).run();
    case 3: return TileRaster<L, 1, true>(f, t, tile, x).run();
    case 4: return TileRaster<L, 2, false>(f, t, tile, x).run();
    case 5: return TileRaster<L, 2, true>(f, t, tile, x).run();
    case 8: return TileRaster<L, 4, false>(f, t, tile, x).run();
    case 9: return TileRaster<L, 4, true>(f, t, tile, x).run();
    case 16: return TileRaster<L, 8, false>(f, t, tile, x).run();
    default: return TileRaster<L, 8, true>(f, t, tile, x).run();
  }
}

}  // namespace

void rasterTile(const Frame& frame, Targets& targets, int tile, TileScratch& scratch, bool reference) {
  if (reference) rasterTileWith<Scalar>(frame, targets, tile, scratch);
  else rasterTileWith<Lanes>(frame, targets, tile, scratch);
}

}  // namespace p3d::cpu
