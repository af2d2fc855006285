// raster.cpp - the raster stage (see raster.h): coverage, depth, colour, blending, resolve.
//
// Coverage follows llvmpipe (Debian 12's Mesa), the GL the tests hold this renderer to, so that
// the two agree sample for sample: vertices snapped to 1/256 pixel (the vertex stage does it),
// integer edge functions evaluated at the sample positions, GL's fill rule for samples exactly
// on an edge. Colour is evaluated once per pixel, at its centre, for every sample the triangle
// covers there (multisampling without sample shading, as GL does); depth per sample.
//
// The chapter's smooth shading walks a scanline: along each edge the intensity is interpolated
// to I_L and I_R, then across the span I_P = I_L + (I_R - I_L) t (linear in screen space). A GPU
// computes the same thing per pixel in one step, as barycentric weights of the triangle's three
// vertex values: the weights are planes in screen space (linear in x and y, so the scanline's
// two lerps and the plane agree exactly for a screen-space interpolation). GL interpolates
// perspective-correctly instead: it interpolates value/w and 1/w with those planes and divides,
// which is what the eye sees of a value linear over the triangle in 3D. interpolateColour() does
// that. (Under ortho() w = 1 and it is the chapter's I_P exactly.)
#include "raster.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <cstdlib>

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
    t.colour8.assign(floats ? 0 : planes * t.planeSize(), 0u);
    t.colourF.assign(floats ? planes * 4 * t.planeSize() : 0, 0.0f);
    t.depth.assign(planes * t.planeSize(), 1.0f);
    t.blockState.assign(size_t(t.tiles()) * kBlocksPerTile, 0);
    t.blockZmax.assign(size_t(t.tiles()) * kBlocksPerTile, 1.0f);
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

namespace {

float unit(float c) { return std::min(1.0f, std::max(0.0f, c)); }  // NaN -> 0, as a colour buffer stores it
uint32_t pack8(glm::vec4 c) {
  auto q = [](float v) { return uint32_t(unit(v) * 255.0f + 0.5f); };
  return q(c.r) | q(c.g) << 8 | q(c.b) << 16 | q(c.a) << 24;
}

// One edge of a clockwise triangle as an integer function of pixel (px, py) and sample s:
//   E(px, py, s) = C + A px + B py + off[s],   inside (or on an edge GL's fill rule keeps): E >= 0.
// For the edge from corner k to corner k+1 (snapped, 1/256 px) and the sample at
// Q = (256 px + sx, 256 py + sy):  E = dy (Qx - Xk) - dx (Qy - Yk) + bias, with bias = -1 for
// the edges that may not keep a sample lying exactly on them (right and bottom edges).
struct Edge {
  int64_t C = 0, A = 0, B = 0;
  int64_t off[kMaxSamples] = {};
  int64_t offMin = 0, offMax = 0;
  int64_t at(int px, int py) const { return C + A * px + B * py; }
};

// One triangle set up for one tile.
struct Setup {
  const RasterVertex* v[3];
  const float* attr[3];
  const DrawState* state;
  Edge edge[3];
  bool back;                  // a back face (walked with corners 1 and 2 swapped)
  bool small;                 // every edge under 2048 px (|dx| + |dy|): a block's values fit in int32
  int px0, px1, py0, py1;     // the pixels it can touch (inclusive), within the tile
  float ox, oy;               // corner 0's window position: planes are relative to it
  float z0, zx, zy;           // depth plane: z = z0 + zx (X - ox) + zy (Y - oy)
  float zMin;                 // the smallest corner depth
  // The perspective-correct planes (set up when the first pixel needs a colour): per
  // attribute a, a/w as plane[a]; 1/w as plane[n]. See interpolate().
  bool planesReady = false;
  bool edgeOn = false;        // no area in the unsnapped positions: every pixel takes the mean
  float pa[kMaxAttributes + 1], pb[kMaxAttributes + 1], pc[kMaxAttributes + 1];
  float mean[kMaxAttributes];
};

template <class L, int S, bool Float>
class TileRaster {
  using F4 = typename L::F4;
  using I4 = typename L::I4;

 public:
  TileRaster(const Frame& f, Targets& t, int tile) : f_(f), t_(t), tile_(tile) {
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
  }

  void run() {
    for (uint32_t entry : f_.bins[size_t(tile_)]) {
      if (entry & kCommand) command(f_.commands[entry & ~kCommand]);
      else rasterTriangle(f_.triangles[entry]);
    }
  }

 private:
  // --- clears: nothing is written, the blocks only remember (see Targets) ---
  void command(const Command& c) {
    const uint8_t bits = c.kind == Command::ClearAll ? Targets::kColourCleared | Targets::kDepthCleared
                                                     : Targets::kDepthCleared;
    if (c.kind == Command::ClearAll) t_.clearColour[size_t(tile_)] = c.colour, t_.dirty[size_t(tile_)] = 1;
    for (int b = 0; b < kBlocksPerTile; b++) blockState_[b] |= bits, blockZmax_[b] = 1.0f;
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
  void rasterTriangle(const Triangle& tri) {
    Setup su;
    const DrawState& st = f_.states[tri.state];
    su.state = &st;
    su.back = tri.back;
    const uint32_t side = tri.back && st.twoSided ? uint32_t(st.attributes) : 0;
    int order[3] = {0, 1, 2};
    if (tri.back) std::swap(order[1], order[2]);  // counter-clockwise: walk it the other way
    for (int k = 0; k < 3; k++) {
      su.v[k] = &f_.vertices[tri.v[order[k]]];
      su.attr[k] = &f_.attributes[su.v[k]->attr + side];
    }
    int64_t X[3], Y[3];
    for (int k = 0; k < 3; k++) X[k] = su.v[k]->sx, Y[k] = su.v[k]->sy;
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
    su.px0 = int(std::max<int64_t>(x0_, -((maxSx - minX) >> 8)));
    su.px1 = int(std::min<int64_t>(std::min(x0_ + kTile, t_.width) - 1, (maxX - minSx) >> 8));
    su.py0 = int(std::max<int64_t>(y0_, -((maxSy - minY) >> 8)));
    su.py1 = int(std::min<int64_t>(std::min(y0_ + kTile, t_.height) - 1, (maxY - minSy) >> 8));
    if (su.px0 > su.px1 || su.py0 > su.py1) return;

    su.small = true;
    for (int k = 0; k < 3; k++) {
      const int j = (k + 1) % 3;
      const int64_t dx = X[j] - X[k], dy = Y[j] - Y[k];
      // GL's fill rule (as llvmpipe applies it, y up): a sample exactly on an edge belongs to
      // the triangle for a left edge (going up, dy > 0) or a top edge (horizontal, going right).
      const int64_t bias = (dy > 0 || (dy == 0 && dx > 0)) ? 0 : -1;
      Edge& e = su.edge[k];
      e.A = dy * kSubpixel;
      e.B = -dx * kSubpixel;
      e.C = -dy * X[k] + dx * Y[k] + bias;
      e.offMin = INT64_MAX, e.offMax = INT64_MIN;
      for (int s = 0; s < S; s++) {
        e.off[s] = dy * pat.x[s] - dx * pat.y[s];
        e.offMin = std::min(e.offMin, e.off[s]), e.offMax = std::max(e.offMax, e.off[s]);
      }
      if (std::abs(dx) + std::abs(dy) >= (int64_t(1) << 19)) su.small = false;
    }

    // Depth: window z is linear in screen space (no perspective division), a plane through
    // the three corners, evaluated at each sample.
    const RasterVertex &a = *su.v[0], &b = *su.v[1], &c = *su.v[2];
    su.ox = a.x, su.oy = a.y;
    {
      const double ux = double(b.x) - a.x, uy = double(b.y) - a.y, wx = double(c.x) - a.x, wy = double(c.y) - a.y;
      const double det = ux * wy - uy * wx;
      const double dzb = double(b.z) - a.z, dzc = double(c.z) - a.z;
      su.z0 = a.z;
      su.zx = det != 0.0 ? float((dzb * wy - dzc * uy) / det) : 0.0f;
      su.zy = det != 0.0 ? float((dzc * ux - dzb * wx) / det) : 0.0f;
      su.zMin = std::min({a.z, b.z, c.z});
    }

    const int bx0 = (su.px0 - x0_) / kBlock, bx1 = (su.px1 - x0_) / kBlock;
    const int by0 = (su.py0 - y0_) / kBlock, by1 = (su.py1 - y0_) / kBlock;
    for (int by = by0; by <= by1; by++)
      for (int bx = bx0; bx <= bx1; bx++) rasterBlock(su, bx, by);
  }

  // --- one 8x8 block: accepted, rejected, or tested sample by sample ---
  enum class Cover { Outside, Inside, Partial };
  // Per edge, the smallest and largest E over the block's rectangle of pixels [c0, c1] x
  // [r0, r1] and every sample: E is linear, so its extremes lie at the rectangle's corners.
  Cover classifyBlock(const Setup& su, int c0, int c1, int r0, int r1, bool straddles[3]) const {
    bool inside = true;
    for (int k = 0; k < 3; k++) {
      const Edge& e = su.edge[k];
      const int64_t base = e.at(c0, r0);
      const int64_t ax = e.A * (c1 - c0), by = e.B * (r1 - r0);
      const int64_t hi = base + e.offMax + std::max<int64_t>(0, ax) + std::max<int64_t>(0, by);
      const int64_t lo = base + e.offMin + std::min<int64_t>(0, ax) + std::min<int64_t>(0, by);
      if (hi < 0) return Cover::Outside;  // every sample outside this edge
      straddles[k] = lo < 0;
      inside = inside && !straddles[k];
    }
    return inside ? Cover::Inside : Cover::Partial;
  }

  // The coarse depth test: the triangle's nearest depth over the block (its plane at the
  // rectangle's corners, no nearer than its nearest corner, less a margin for float rounding)
  // against the block's farthest stored depth. Strictly behind: no sample can pass LEQUAL.
  bool coarseDepthTest(const Setup& su, int c0, int c1, int r0, int r1, int block) const {
    const double X0 = c0 - su.ox, X1 = c1 + 1.0 - su.ox, Y0 = r0 - su.oy, Y1 = r1 + 1.0 - su.oy;
    const double zx = su.zx, zy = su.zy;
    const double nearest = su.z0 + std::min(zx * X0, zx * X1) + std::min(zy * Y0, zy * Y1);
    const double margin = 1e-6 * (std::fabs(double(su.z0)) + std::max(std::fabs(zx * X0), std::fabs(zx * X1)) +
                                  std::max(std::fabs(zy * Y0), std::fabs(zy * Y1)));
    const double zmin = std::max(nearest, double(su.zMin)) - margin;
    return !(zmin > blockZmax_[block]);
  }

  void rasterBlock(Setup& su, int bx, int by) {
    const DrawState& st = *su.state;
    // The block's pixels the triangle can touch, widened to whole groups of 4 columns.
    const int pxb = x0_ + bx * kBlock, pyb = y0_ + by * kBlock;
    const int c0 = std::max(su.px0, pxb) & ~3, c1 = std::min(su.px1, pxb + kBlock - 1) | 3;
    const int r0 = std::max(su.py0, pyb), r1 = std::min(su.py1, pyb + kBlock - 1);
    bool straddles[3];
    const Cover cover = classifyBlock(su, c0, c1, r0, r1, straddles);
    if (cover == Cover::Outside) return;
    const int block = by * (kTile / kBlock) + bx;
    if (!getenv("NOCOARSE") && st.depthTest && !(blockState_[block] & Targets::kDepthCleared) && !coarseDepthTest(su, c0, c1, r0, r1, block))
      return;
    materialise(block);
    t_.dirty[size_t(tile_)] = 1;

    // Straddling edges as 32-bit lanes: at lane j of the group at column c, row r, sample s:
    //   E = rowE[k][s] + A (c - c0 + j), stepping by 4A a group, B a row. Edges the whole block
    // is inside contribute 0 (their values may not fit in 32 bits; they cannot say "outside").
    I4 rowE[3][S], groupStep[3], rowStep[3];
    const bool lanes32 = cover == Cover::Partial && su.small;
    for (int k = 0; k < 3; k++) {
      const Edge& e = su.edge[k];
      const bool used = lanes32 && straddles[k];
      const int64_t base = used ? e.at(c0, r0) : 0, A = used ? e.A : 0;
      for (int s = 0; s < S; s++) {
        const int64_t o = used ? base + e.off[s] : 0;
        rowE[k][s] = L::lanesI(int32_t(o), int32_t(o + A), int32_t(o + 2 * A), int32_t(o + 3 * A));
      }
      groupStep[k] = L::splatI(int32_t(4 * A));
      rowStep[k] = L::splatI(used ? int32_t(e.B) : 0);
    }
    const bool full = cover == Cover::Inside && c0 == pxb && c1 == pxb + kBlock - 1 && r0 == pyb &&
                      r1 == pyb + kBlock - 1;
    bool allWritten = full && st.depthWrite && st.depthTest && !st.roundPoints && st.shading != Shading::Glyph;
    float writtenMax = 0.0f;

    for (int py = r0; py <= r1; py++) {
      I4 e[3][S];
      for (int k = 0; k < 3; k++)
        for (int s = 0; s < S; s++) e[k][s] = rowE[k][s];
      for (int px = c0; px <= c1; px += 4) {
        I4 covered[S];
        if (cover == Cover::Inside) {
          for (int s = 0; s < S; s++) covered[s] = L::splatI(-1);
        } else if (lanes32) {
          for (int s = 0; s < S; s++) {
            covered[s] = andNot(negative(e[0][s] | e[1][s] | e[2][s]), L::splatI(-1));
            for (int k = 0; k < 3; k++) e[k][s] = e[k][s] + groupStep[k];
          }
        } else {
          exactCoverage(su, px, py, covered);
        }
        const bool wrote = shadeGroup(su, px, py, covered, full ? &writtenMax : nullptr);
        allWritten = allWritten && wrote;
      }
      for (int k = 0; k < 3; k++)
        for (int s = 0; s < S; s++) rowE[k][s] = rowE[k][s] + rowStep[k];
    }
    // Every sample of the block now holds this triangle's depth: its largest is the block's.
    if (allWritten) blockZmax_[block] = writtenMax;
  }

  // Coverage of a group from 64-bit edge functions (triangles too large for 32-bit lanes).
  void exactCoverage(const Setup& su, int px, int py, I4 covered[S]) const {
    for (int s = 0; s < S; s++) {
      int32_t m[4];
      for (int j = 0; j < 4; j++) {
        bool in = true;
        for (int k = 0; k < 3; k++) in = in && su.edge[k].at(px + j, py) + su.edge[k].off[s] >= 0;
        m[j] = in ? -1 : 0;
      }
      covered[s] = L::lanesI(m[0], m[1], m[2], m[3]);
    }
  }

  // --- the four pixels (px .. px+3, py): depth test, colour, write ---
  // Returns whether every sample of all four was written (for the block's depth bound).
  bool shadeGroup(Setup& su, int px, int py, const I4 covered[S], float* writtenMax) {
    const DrawState& st = *su.state;
    const size_t idx = size_t(py - y0_) * kTile + size_t(px - x0_);
    const F4 dxLane = L::splat(float(px) - su.ox) + L::lanes(0, 1, 2, 3);
    const float dyRow = float(py) - su.oy;
    I4 pass[S], any = L::splatI(0);
    F4 z[S];
    for (int s = 0; s < S; s++) {
      z[s] = L::splat(su.z0 + su.zy * (dyRow + fy_[s])) + L::splat(su.zx) * (dxLane + L::splat(fx_[s]));
      pass[s] = st.depthTest ? depthTest(z[s], L::load(depth_[s] + idx), covered[s]) : covered[s];
      any = any | pass[s];
    }
    if (!bits(any)) return false;

    F4 rgba[4];
    I4 keep = L::splatI(-1);
    if (st.shading == Shading::Interpolated) {
      interpolateColour(su, px, py, rgba, keep);
    } else if (st.shading == Shading::PerPixel) {
      phongShade(su, px, py, rgba, bits(any));
    } else {
      glyphColour(su, px, py, rgba, bits(any));
    }
    bool all = true;
    for (int s = 0; s < S; s++) {
      const I4 m = pass[s] & keep;
      const int mb = bits(m);
      all = all && mb == 15;
      if (!mb) continue;
      writeSamples(st, s, idx, m, rgba);
      if (st.depthWrite && st.depthTest) {
        const F4 old = L::load(depth_[s] + idx);
        store(depth_[s] + idx, select(m, z[s], old));
      }
      if (writtenMax) *writtenMax = std::max(*writtenMax, maxLane(z[s]));
    }
    return all;
  }

  // GL's depth test as P3D sets it (glDepthFunc(GL_LEQUAL)): a sample passes when its depth
  // is no farther than the stored one, so a surface drawn again at the same depth shows.
  static I4 depthTest(F4 z, F4 stored, I4 covered) { return covered & (z <= stored); }

  // --- colour ---
  // The perspective-correct planes of the triangle's attributes (see the top of this file):
  // with l_i(q) the edge function opposite corner i on the unsnapped positions (the
  // barycentric weight of corner i up to a common factor, which cancels),
  //   value(q) = sum_i l_i(q) w_i^-1 value_i / sum_i l_i(q) w_i^-1,
  // numerator and denominator both planes in q, set up in double about corner 0.
  void setupPlanes(Setup& su) const {
    const int n = su.state->attributes;
    double ux[3], uy[3];
    for (int k = 0; k < 3; k++) ux[k] = double(su.v[k]->x) - su.ox, uy[k] = double(su.v[k]->y) - su.oy;
    double la[3], lb[3], ld[3], lsum = 0;
    for (int i = 0; i < 3; i++) {
      const int p = (i + 1) % 3, q = (i + 2) % 3;
      const double ex = ux[q] - ux[p], ey = uy[q] - uy[p];
      la[i] = -ey, lb[i] = ex, ld[i] = ey * ux[p] - ex * uy[p];
      lsum += ld[i];  // twice the signed area
    }
    su.edgeOn = !(std::fabs(lsum) > 0.0);
    double A[kMaxAttributes + 1] = {}, B[kMaxAttributes + 1] = {}, C[kMaxAttributes + 1] = {};
    for (int i = 0; i < 3; i++) {
      const double iw = su.v[i]->invW;
      for (int a = 0; a <= n; a++) {
        const double val = a < n ? double(su.attr[i][a]) : 1.0;
        A[a] += la[i] * iw * val, B[a] += lb[i] * iw * val, C[a] += ld[i] * iw * val;
      }
    }
    for (int a = 0; a <= n; a++) su.pa[a] = float(A[a]), su.pb[a] = float(B[a]), su.pc[a] = float(C[a]);
    for (int a = 0; a < n; a++) su.mean[a] = (su.attr[0][a] + su.attr[1][a] + su.attr[2][a]) / 3.0f;
    su.planesReady = true;
  }

  // Attribute `a` at the centres of pixels px .. px+3 of row py (`inv`: 1 / the 1/w plane).
  F4 interpolate(const Setup& su, int a, F4 qx, F4 qy, F4 inv) const {
    if (su.edgeOn) return L::splat(su.mean[a]);
    return (L::splat(su.pa[a]) * qx + L::splat(su.pb[a]) * qy + L::splat(su.pc[a])) * inv;
  }
  void pixelCentres(Setup& su, int px, int py, F4& qx, F4& qy, F4& inv) const {
    if (!su.planesReady) setupPlanes(su);
    const int n = su.state->attributes;
    qx = L::splat(float(px) + 0.5f - su.ox) + L::lanes(0, 1, 2, 3);
    qy = L::splat(float(py) + 0.5f - su.oy);
    inv = L::splat(1.0f) / (L::splat(su.pa[n]) * qx + L::splat(su.pb[n]) * qy + L::splat(su.pc[n]));
  }

  // Gouraud shading (and unlit fills, flat shading's equal corners, strokes, points): the
  // vertex colours interpolated. A round point's corner (attributes 4, 5) outside the unit
  // disc is discarded, as P3D's point shader does.
  void interpolateColour(Setup& su, int px, int py, F4 rgba[4], I4& keep) const {
    F4 qx, qy, inv;
    pixelCentres(su, px, py, qx, qy, inv);
    for (int ch = 0; ch < 4; ch++) rgba[ch] = interpolate(su, ch, qx, qy, inv);
    if (su.state->roundPoints) {
      const F4 cx = interpolate(su, 4, qx, qy, inv), cy = interpolate(su, 5, qx, qy, inv);
      keep = cx * cx + cy * cy <= L::splat(1.0f);
    }
  }

  // Phong shading: the eye-space position and normal interpolated, the normal renormalised
  // (and negated on a back face: two-sided lighting), the lighting evaluated per pixel (C1).
  // Interpolated unit normals are shorter than 1 inside a triangle and vanish where the
  // vertex normals are opposite: then the normal facing the eye stands in (as the GLSL does).
  void phongShade(Setup& su, int px, int py, F4 rgba[4], int lanesNeeded) const {
    const DrawState& st = *su.state;
    F4 qx, qy, inv;
    pixelCentres(su, px, py, qx, qy, inv);
    F4 v[13];
    const int n = st.attributes;
    for (int a = 0; a < n; a++) v[a] = interpolate(su, a, qx, qy, inv);
    float out[4][4] = {};
    shading::MaterialParams m = st.material;
    const bool back = su.back;
    for (int j = 0; j < 4; j++) {
      if (!(lanesNeeded >> j & 1)) continue;
      const glm::vec3 P(lane(v[0], j), lane(v[1], j), lane(v[2], j));
      const glm::vec3 raw(lane(v[3], j), lane(v[4], j), lane(v[5], j));
      const float len = glm::length(raw), plen = glm::length(P);
      const glm::vec3 toEye = plen > 0.0f ? -P / plen : glm::vec3(0, 0, 1);
      glm::vec3 N = len > 1e-6f ? raw / len : toEye;
      if (back) N = -N;
      if (st.vertexColours) {
        m.kd = glm::vec4(lane(v[6], j), lane(v[7], j), lane(v[8], j), lane(v[9], j));
        m.ka = glm::vec3(lane(v[10], j), lane(v[11], j), lane(v[12], j));
      }
      const glm::vec3 c = shading::shadePoint(m, st.lights, st.lightCount, st.orthographic, P, N);
      out[0][j] = c.r, out[1][j] = c.g, out[2][j] = c.b, out[3][j] = m.kd.a;
    }
    for (int ch = 0; ch < 4; ch++) rgba[ch] = L::load(out[ch]);
  }
  // text(): the glyph atlas sampled as GL_LINEAR with GL_CLAMP_TO_EDGE (the four texels
  // around the point, weighted by its distance to their centres), times the fill's alpha.
  void glyphColour(Setup& su, int px, int py, F4 rgba[4], int lanesNeeded) const {
    const DrawState& st = *su.state;
    F4 qx, qy, inv;
    pixelCentres(su, px, py, qx, qy, inv);
    const F4 u = interpolate(su, 0, qx, qy, inv), v = interpolate(su, 1, qx, qy, inv);
    const GlyphAtlas& at = *st.atlas;
    float alpha[4] = {};
    for (int j = 0; j < 4; j++) {
      if (!(lanesNeeded >> j & 1)) continue;
      const float s = lane(u, j) * float(at.width) - 0.5f, t = lane(v, j) * float(at.height) - 0.5f;
      const float fs = std::floor(s), ft = std::floor(t);
      if (!std::isfinite(fs) || !std::isfinite(ft)) continue;
      const float a = s - fs, b = t - ft;
      auto texel = [&](float x, float y) {
        const int ix = std::clamp(int(std::clamp(x, -1.0f, 1e6f)), 0, at.width - 1);
        const int iy = std::clamp(int(std::clamp(y, -1.0f, 1e6f)), 0, at.height - 1);
        return float(at.alpha[size_t(iy) * size_t(at.width) + size_t(ix)]) / 255.0f;
      };
      const float top = texel(fs, ft) * (1 - a) + texel(fs + 1, ft) * a;
      const float bottom = texel(fs, ft + 1) * (1 - a) + texel(fs + 1, ft + 1) * a;
      alpha[j] = st.colour.a * (top * (1 - b) + bottom * b);
    }
    for (int ch = 0; ch < 3; ch++) rgba[ch] = L::splat(st.colour[ch]);
    rgba[3] = L::load(alpha);
  }

  // --- the write: P3D's BLEND (contract C4), rgb = src a + dst (1 - a), alpha = src.a + dst.a ---
  // Colours are clamped to [0, 1] as GL clamps them for a fixed-point buffer (and P3D's fill
  // shaders do for float ones); RGBA8 rounds each sample to the nearest level.
  static F4 clamp01(F4 c) { return min(max(c, L::splat(0.0f)), L::splat(1.0f)); }
  static I4 level(F4 c) { return truncate(clamp01(c) * L::splat(255.0f) + L::splat(0.5f)); }
  static F4 channel(I4 packed, int ch) {
    return toFloat(shiftRight(packed, 8 * ch) & L::splatI(255)) * L::splat(1.0f / 255.0f);
  }
  void writeSamples(const DrawState& st, int s, size_t idx, I4 m, const F4 src[4]) {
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
    const I4 old = L::loadI(plane + idx);
    I4 packed;
    if (st.blend) {
      F4 out[4];
      for (int ch = 0; ch < 3; ch++) out[ch] = clamp01(src[ch]) * a + channel(old, ch) * (one - a);
      out[3] = a + channel(old, 3);
      packed = level(out[0]) | shiftLeft(level(out[1]), 8) | shiftLeft(level(out[2]), 16) | shiftLeft(level(out[3]), 24);
    } else {
      packed = level(src[0]) | shiftLeft(level(src[1]), 8) | shiftLeft(level(src[2]), 16) | L::splatI(int32_t(0xff000000u));
    }
    storeI(plane + idx, select(m, packed, old));
  }

  const Frame& f_;
  Targets& t_;
  int tile_, x0_ = 0, y0_ = 0;
  uint32_t* colour8_[S] = {};
  float* colourF_[S][4] = {};
  float* depth_[S] = {};
  float fx_[S], fy_[S];
  uint8_t* blockState_ = nullptr;
  float* blockZmax_ = nullptr;
};

// --- the resolve: each pixel's samples averaged (RGBA8: to the nearest level, halves up) ---
template <class L, int S, bool Float>
void resolveTileT(Targets& t, int tile) {
  using F4 = typename L::F4;
  using I4 = typename L::I4;
  const int x0 = (tile % t.tilesX) * kTile, y0 = (tile / t.tilesX) * kTile;
  const int w = std::min(kTile, t.width - x0), h = std::min(kTile, t.height - y0);
  const uint8_t* state = &t.blockState[size_t(tile) * kBlocksPerTile];
  const glm::vec4 clear = t.clearColour[size_t(tile)];
  const uint32_t clear8 = pack8(clear);
  int shift = 0;
  while ((1 << shift) < S) shift++;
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
        for (int s = 0; s < S; s++) samples[s] = L::loadI(t.colour8At(tile) + size_t(s) * t.planeSize() + i);
        I4 out = L::splatI(0);
        for (int ch = 0; ch < 4; ch++) {
          I4 acc = L::splatI(S / 2);
          for (int s = 0; s < S; s++) acc = acc + (shiftRight(samples[s], 8 * ch) & L::splatI(255));
          out = out | shiftLeft(shiftRight(acc, shift), 8 * ch);
        }
        storeI(px8, out);
      }
      for (int j = 0; j < n; j++) {
        out8[lx + j] = px8[j];
        if (Float)
          for (int ch = 0; ch < 4; ch++) outF[size_t(lx + j) * 4 + size_t(ch)] = pxF[ch][j];
      }
    }
  }
}

template <class L>
void rasterTileWith(const Frame& f, Targets& t, int tile) {
  switch (t.pattern.count * 2 + (t.floats ? 1 : 0)) {
    case 2: return TileRaster<L, 1, false>(f, t, tile).run();
    case 3: return TileRaster<L, 1, true>(f, t, tile).run();
    case 4: return TileRaster<L, 2, false>(f, t, tile).run();
    case 5: return TileRaster<L, 2, true>(f, t, tile).run();
    case 8: return TileRaster<L, 4, false>(f, t, tile).run();
    case 9: return TileRaster<L, 4, true>(f, t, tile).run();
    case 16: return TileRaster<L, 8, false>(f, t, tile).run();
    default: return TileRaster<L, 8, true>(f, t, tile).run();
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

void rasterTile(const Frame& frame, Targets& targets, int tile, bool reference) {
  if (reference) rasterTileWith<Scalar>(frame, targets, tile);
  else rasterTileWith<Lanes>(frame, targets, tile);
}

void resolveTile(Targets& targets, int tile, bool reference) {
  if (!targets.dirty[size_t(tile)]) return;
  if (reference) resolveTileWith<Scalar>(targets, tile);
  else resolveTileWith<Lanes>(targets, tile);
  targets.dirty[size_t(tile)] = 0;
}

}  // namespace p3d::cpu
