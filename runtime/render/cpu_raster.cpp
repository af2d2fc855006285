// cpu_raster.cpp - see cpu_raster.h: the rasteriser's rules for one case, on the CPU.
#include "cpu_raster.h"

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstring>
#include <functional>
#include <mutex>
#include <thread>

namespace p3d {

namespace {

constexpr int kSub = 256;             // the rasteriser's subpixel grid (llvmpipe: FIXED_ORDER 8)
constexpr float kMaxWindow = 16384;   // |window x, y| the integer edge functions take (2^14 px)

// Snapped to 1/256 pixel as llvmpipe's setup does: the float product, rounded to nearest.
// (Round to nearest even by the float trick, as lrintf does, inline: |v * 256| < 2^22.)
int64_t snap(float v) {
  const float t = v * float(kSub);
  return int64_t((t + 12582912.0f) - 12582912.0f);  // 1.5 * 2^23
}

// floor() and ceil() clamped to the int range: inline (the library calls are not, on
// baseline x86-64) and safe for any double (far-off quotients of near-horizontal edges).
int64_t floorOf(double x) {
  x = std::min(std::max(x, -1e9), 1e9);
  const int64_t i = int64_t(x);
  return double(i) > x ? i - 1 : i;
}
int64_t ceilOf(double x) {
  x = std::min(std::max(x, -1e9), 1e9);
  const int64_t i = int64_t(x);
  return double(i) < x ? i + 1 : i;
}
constexpr double kNudge = 1e-10;

// A colour channel clamped to [0, 1] as a colour buffer clamps it; NaN becomes 0.
float unit(float c) { return std::min(1.0f, std::max(0.0f, c)); }  // (max(0, NaN) is 0: maxss)

uint32_t pack(float r, float g, float b, float a) {
  auto q = [](float v) { return uint32_t(unit(v) * 255.0f + 0.5f); };  // to nearest
  return q(r) | q(g) << 8 | q(b) << 16 | q(a) << 24;
}

}  // namespace

// One helper thread for the second band of a draw's rows.
class CpuRaster::Helper {
 public:
  Helper() : thread_([this] { loop(); }) {}
  ~Helper() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      quit_ = true;
    }
    wake_.notify_one();
    thread_.join();
  }
  void run(std::function<void()> job) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      job_ = std::move(job);
    }
    wake_.notify_one();
  }
  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return !job_; });
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return quit_ || job_; });
      if (quit_) return;
      lock.unlock();
      job_();
      lock.lock();
      job_ = nullptr;
      done_.notify_one();
    }
  }
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::function<void()> job_;
  bool quit_ = false;
  std::thread thread_;  // last: it starts running in the constructor
};

// The least recently used of a few entries, or a new one while there are fewer.
template <class T>
T& oldestOrNew(std::vector<T>& v, size_t most) {
  if (v.size() < most) return v.emplace_back();
  return *std::min_element(v.begin(), v.end(), [](const T& a, const T& b) { return a.lastUse < b.lastUse; });
}

const FrontFacets::Selection& FrontFacets::select(const Mesh& mesh, glm::vec3 eye, bool ortho) {
  ++clock_;
  for (Answer& a : answers_)
    if (a.mesh == mesh.key && a.eye == eye && a.ortho == ortho) return a.lastUse = clock_, a.selection;
  const size_t nt = mesh.triangles.size() / 3, nv = size_t(mesh.vertexCount());
  // The facets' planes, once per mesh.
  Planes* pl = nullptr;
  for (Planes& p : planes_)
    if (p.mesh == mesh.key && p.planes.size() == nt) pl = &p;
  if (!pl) {
    pl = &oldestOrNew(planes_, kKept);
    pl->mesh = mesh.key;
    pl->planes.assign(nt, glm::vec4(0));
    for (size_t t = 0; t < nt; t++) {
      glm::vec3 p[3];
      for (int k = 0; k < 3; k++) std::memcpy(&p[k], &mesh.positions[size_t(mesh.triangles[3 * t + size_t(k)]) * 3], 12);
      glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
      const float len = glm::length(n);
      if (!(len > 0.0f)) continue;  // no area: the rasteriser draws nothing of it either
      n /= len;
      if (glm::dot(n, p[0] + p[1] + p[2]) < 0.0f) n = -n;  // outward (the mesh surrounds the origin)
      pl->planes[t] = glm::vec4(n, glm::dot(n, p[0]));
    }
  }
  pl->lastUse = clock_;
  Answer& a = oldestOrNew(answers_, kKept);
  a.mesh = mesh.key, a.eye = eye, a.ortho = ortho, a.lastUse = clock_;
  std::vector<uint32_t>& vertices = a.selection.vertices;
  std::vector<uint32_t>& triangles = a.selection.triangles;
  std::vector<uint32_t>& meshTriangles = a.selection.meshTriangles;
  vertices.clear();
  triangles.clear();
  meshTriangles.clear();
  if (slot_.size() < nv) slot_.assign(nv, ~0u);
  vertices.reserve(nv), triangles.reserve(3 * nt), meshTriangles.reserve(3 * nt);
  // Keep a facet when the sine of the view ray's elevation above its plane is over -0.25:
  // dot(n, eye) - d > -0.25 |eye - corner|, with |eye| + 1 >= |eye - corner| (the mesh lies in
  // the unit sphere) standing in for the distance (a few more kept, one dot product each).
  // Ortho: the view direction's elevation, dot(n, eye) > -0.25 |eye|.
  const float margin = -0.25f * (glm::length(eye) + (ortho ? 0.0f : 1.0f));
  for (size_t t = 0; t < nt; t++) {
    const glm::vec4 p = pl->planes[t];
    const glm::vec3 n(p);
    if (n == glm::vec3(0)) continue;
    if (!(glm::dot(n, eye) - (ortho ? 0.0f : p.w) > margin)) continue;
    for (int k = 0; k < 3; k++) {
      const uint32_t v = mesh.triangles[3 * t + size_t(k)];
      if (slot_[v] == ~0u) slot_[v] = uint32_t(vertices.size()), vertices.push_back(v);
      triangles.push_back(slot_[v]);
      meshTriangles.push_back(v);
    }
  }
  for (uint32_t v : vertices) slot_[v] = ~0u;  // clean for the next call
  return a.selection;
}

void CpuRaster::forRanges(size_t n, const std::function<void(size_t, size_t)>& body) {
  constexpr size_t kMinSplit = 2048;  // a hand-off costs ~10-20 us; a vertex ~40 ns
  if (!helper_ || n < kMinSplit) return body(0, n);
  const size_t half = n / 2;
  helper_->run([&] { body(half, n); });
  body(0, half);
  helper_->wait();
}

CpuRaster::CpuRaster() = default;
CpuRaster::~CpuRaster() = default;

void CpuRaster::init(int width, int height, int samples, const float* positions, bool floatColours) {
  w_ = width;
  h_ = height;
  samples_ = samples == 4 ? 4 : 1;
  if (samples_ == 4) {
    for (int s = 0; s < 4; s++) {
      sx_[s] = int(std::lround(positions[2 * s] * kSub));
      sy_[s] = int(std::lround(positions[2 * s + 1] * kSub));
    }
  } else {
    sx_[0] = sy_[0] = kSub / 2;  // the pixel centre
  }
  float_ = floatColours;
  if (!helper_ && std::thread::hardware_concurrency() >= 2) helper_ = std::make_unique<Helper>();
  picture8_.assign(size_t(w_) * size_t(h_), 0);
  if (float_) pictureF_.assign(size_t(w_) * size_t(h_) * 4, 0.0f);
  drawn_.clear();
  filled_ = false;
}

void CpuRaster::fill(const PixelRect& r) {
  const glm::vec4 c = background_;
  const uint32_t p = pack(c.r, c.g, c.b, c.a);
  for (int y = r.y0; y < r.y1; y++) {
    std::fill_n(&picture8_[size_t(y) * size_t(w_) + size_t(r.x0)], size_t(r.x1 - r.x0), p);
    if (float_)
      for (int x = r.x0; x < r.x1; x++) {
        float* f = &pictureF_[(size_t(y) * size_t(w_) + size_t(x)) * 4];
        f[0] = unit(c.r), f[1] = unit(c.g), f[2] = unit(c.b), f[3] = unit(c.a);
      }
  }
}

void CpuRaster::clear(glm::vec4 colour) {
  // A frame usually clears to the colour of the last one: then only what was drawn since
  // needs refilling (a 400x300 RGBA8 fill is ~30 us; a sphere's rectangle a fraction of it).
  if (filled_ && colour == background_) {
    for (const PixelRect& r : drawn_) fill(r);
  } else {
    background_ = colour;
    fill(PixelRect{0, 0, w_, h_});
    filled_ = true;
  }
  drawn_.clear();
}

bool CpuRaster::bounds(const std::vector<PassVertex>& v, PixelRect& out) const {
  if (v.empty()) return false;
  float x0 = kMaxWindow, y0 = kMaxWindow, x1 = -kMaxWindow, y1 = -kMaxWindow;
  for (const PassVertex& p : v) {
    const float x = p.window.x, y = p.window.y;
    // Not finite, or beyond the fixed-point range: the caller draws it with GL.
    if (!(std::fabs(x) < kMaxWindow && std::fabs(y) < kMaxWindow)) return false;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  }
  out.x0 = std::clamp(int(std::floor(x0)) - 1, 0, w_);
  out.y0 = std::clamp(int(std::floor(y0)) - 1, 0, h_);
  out.x1 = std::clamp(int(std::floor(x1)) + 2, 0, w_);
  out.y1 = std::clamp(int(std::floor(y1)) + 2, 0, h_);
  return true;
}

template <int S>
long CpuRaster::drawFacets(const std::vector<PassVertex>& v, const std::vector<uint32_t>& triangles,
                           const PixelRect& rect, int band0, int band1, std::vector<uint32_t>& touched) {
  int minSx = kSub, maxSx = 0, minSy = kSub, maxSy = 0;
  for (int s = 0; s < S; s++)
    minSx = std::min(minSx, sx_[s]), maxSx = std::max(maxSx, sx_[s]), minSy = std::min(minSy, sy_[s]),
    maxSy = std::max(maxSy, sy_[s]);
  // A sample's value in levels (0..255): rounded to 8 bits as the colour buffer stores it.
  const bool round8 = !float_;
  long drawn = 0;
  const size_t nv = v.size();

  for (size_t t = 0; t + 2 < triangles.size(); t += 3) {
    const uint32_t i0 = triangles[t], i1 = triangles[t + 1], i2 = triangles[t + 2];
    if (i0 >= nv || i1 >= nv || i2 >= nv) continue;
    const uint32_t I[3] = {i0, i1, i2};
    int64_t X[3], Y[3];
    for (int k = 0; k < 3; k++) Y[k] = snapped_[2 * size_t(I[k]) + 1];
    // The rows the facet can touch, within the draw's rectangle and this band (checked
    // first: both bands walk every facet).
    const int64_t minY = std::min({Y[0], Y[1], Y[2]}), maxY = std::max({Y[0], Y[1], Y[2]});
    // (Row py holds samples at py * 256 + sy: the rows from ceil((minY - maxSy) / 256) to
    // floor((maxY - minSy) / 256), exactly: an arithmetic shift is a floor.)
    const int py0 = int(std::max<int64_t>(rect.y0, -((maxSy - minY) >> 8)));
    const int py1 = int(std::min<int64_t>(rect.y1 - 1, (maxY - minSy) >> 8));
    if (py1 < band0 || py0 >= band1) continue;
    for (int k = 0; k < 3; k++) X[k] = snapped_[2 * size_t(I[k])];
    // P3D's front faces wind clockwise on screen (glFrontFace(GL_CW), y up): negative area.
    // Zero area is culled too, as the rasteriser does.
    const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
    if (area >= 0) continue;
    if (py0 >= band0 || band0 == rect.y0) drawn++;  // counted once, in its first band
    // The pixels the facet can touch, within the draw's rectangle (none: no setup).
    const int64_t minX = std::min({X[0], X[1], X[2]}), maxX = std::max({X[0], X[1], X[2]});
    const int px0 = int(std::max<int64_t>(rect.x0, -((maxSx - minX) >> 8)));
    const int px1 = int(std::min<int64_t>(rect.x1 - 1, (maxX - minSx) >> 8));
    if (px0 > px1 || py0 > py1) continue;
    const PassVertex* P[3] = {&v[i0], &v[i1], &v[i2]};

    // Edge k runs from corner k to corner k+1; the inside is to its right (clockwise), where
    //   E_k(Q) = dy (Qx - Xk) - dx (Qy - Yk) >= 0.
    // A sample exactly on an edge is kept for a left edge (inward normal (dy, -dx) pointing to
    // +x) or a horizontal top edge (inward normal pointing to -y): E_k + bias_k >= 0.
    // At sample s of pixel (px, py): E = c[k][s] + stepX[k] px + stepY[k] py, exactly.
    int64_t c[3][4], stepX[3], stepY[3];
    for (int k = 0; k < 3; k++) {
      const int j = (k + 1) % 3;
      const int64_t dx = X[j] - X[k], dy = Y[j] - Y[k];
      const int64_t bias = (dy > 0 || (dy == 0 && dx > 0)) ? 0 : -1;
      stepX[k] = dy * kSub;
      stepY[k] = -dx * kSub;
      for (int s = 0; s < S; s++) c[k][s] = dy * (sx_[s] - X[k]) - dx * (sy_[s] - Y[k]) + bias;
    }

    // The colour at the pixel centre q: the rasteriser's perspective-correct interpolation,
    //   colour(q) = sum_i l_i(q) w_i^-1 c_i / sum_i l_i(q) w_i^-1,
    // l_i(q) the edge function of the edge opposite corner i on the unsnapped positions (the
    // screen-space barycentrics up to a common factor, which cancels). All linear in q: the
    // numerator per channel and the denominator are planes, set up in double about corner 0.
    const double ox = P[0]->window.x, oy = P[0]->window.y;
    double ux[3], uy[3];
    for (int k = 0; k < 3; k++) ux[k] = double(P[k]->window.x) - ox, uy[k] = double(P[k]->window.y) - oy;
    // l_i(q) = cross(u_{i+2} - u_{i+1}, q - u_{i+1}) (clockwise: its sign is the area's, the
    // same for all three, so it cancels too): = a_i qx + b_i qy + d_i.
    double la[3], lb[3], ld[3];
    for (int i = 0; i < 3; i++) {
      const int p = (i + 1) % 3, q = (i + 2) % 3;
      const double ex = ux[q] - ux[p], ey = uy[q] - uy[p];
      la[i] = -ey, lb[i] = ex, ld[i] = ey * ux[p] - ex * uy[p];
    }
    double plane[4][3] = {};  // r, g, b numerators and the denominator: (a, b, d)
    double lsum = 0;
    for (int i = 0; i < 3; i++) lsum += ld[i];  // sum of l_i is constant: twice the signed area
    const bool flatColour = !(std::fabs(lsum) > 0.0);  // an edge-on facet: its middle (no NaN)
    for (int i = 0; i < 3; i++) {
      const double iw = P[i]->window.w;
      const double wa = flatColour ? 0.0 : la[i] * iw, wb = flatColour ? 0.0 : lb[i] * iw,
                   wd = flatColour ? iw : ld[i] * iw;
      for (int ch = 0; ch < 3; ch++) {
        const double col = P[i]->colour[ch];
        plane[ch][0] += wa * col, plane[ch][1] += wb * col, plane[ch][2] += wd * col;
      }
      plane[3][0] += wa, plane[3][1] += wb, plane[3][2] += wd;
    }
    // Evaluated in float along a row, one step per pixel (as the rasteriser's planes are).
    const float stepN[4] = {float(plane[0][0]), float(plane[1][0]), float(plane[2][0]), float(plane[3][0])};
    const glm::vec3 mean = (glm::vec3(P[0]->colour) + glm::vec3(P[1]->colour) + glm::vec3(P[2]->colour)) / 3.0f;

    double invStep[3];
    // A facet a few pixels wide is tested pixel by pixel: no spans (and no divisions).
    const bool narrow = px1 - px0 <= 3;
    if (!narrow)
      for (int k = 0; k < 3; k++) invStep[k] = stepX[k] != 0 ? 1.0 / double(stepX[k]) : 0.0;
    // Per edge, the samples' largest and smallest offsets (a row's extremes follow).
    int64_t cHi[3], cLo[3];
    for (int k = 0; k < 3; k++) {
      cHi[k] = c[k][0], cLo[k] = c[k][0];
      for (int s = 1; s < S; s++) cHi[k] = std::max(cHi[k], c[k][s]), cLo[k] = std::min(cLo[k], c[k][s]);
    }
    for (int py = std::max(py0, band0); py <= std::min(py1, band1 - 1); py++) {
      // Per edge at this row: the samples' values at px = 0; their largest and smallest.
      int64_t r[3][4], hi[3], lo[3];
      for (int k = 0; k < 3; k++) {
        const int64_t row = stepY[k] * py;
        for (int s = 0; s < S; s++) r[k][s] = c[k][s] + row;
        hi[k] = cHi[k] + row, lo[k] = cLo[k] + row;
      }
      // Where along the row some sample is inside (outer span) and where all are (inner
      // span): for an edge whose E grows with px, px >= -r / stepX, else px <= -r / stepX,
      // with r the row's largest sample value (outer) or smallest (inner). The quotient is
      // computed in double to within 1e-11 for |quotient| < 2^15, and a true quotient that
      // is not a whole number lies at least 1 / |stepX| >= 2^-30 from one, so nudging by
      // 1e-10 before the ceil / floor gives the exact span in both cases.
      int64_t outer0 = px0, outer1 = px1, inner0 = px0, inner1 = px1;
      bool innerEmpty = narrow;
      for (int k = 0; k < 3 && !narrow; k++) {
        if (stepX[k] > 0) {
          outer0 = std::max(outer0, ceilOf(-double(hi[k]) * invStep[k] - kNudge));
          inner0 = std::max(inner0, ceilOf(-double(lo[k]) * invStep[k] - kNudge));
        } else if (stepX[k] < 0) {
          outer1 = std::min(outer1, floorOf(-double(hi[k]) * invStep[k] + kNudge));
          inner1 = std::min(inner1, floorOf(-double(lo[k]) * invStep[k] + kNudge));
        } else {
          if (hi[k] < 0) outer1 = -1;  // a horizontal edge with the whole row outside
          if (lo[k] < 0) innerEmpty = true;
        }
      }
      const int a = int(std::max<int64_t>(outer0, px0)), b = int(std::min<int64_t>(outer1, px1));
      if (a > b) continue;
      int ia = int(std::max<int64_t>(inner0, a)), ib = int(std::min<int64_t>(inner1, b));
      if (innerEmpty || ia > ib) ia = b + 1, ib = b;
      // The planes at a pixel's centre, relative to corner 0.
      const double qy = py + 0.5 - oy;
      auto planesAt = [&](int px, float N[4]) {
        const double qx = px + 0.5 - ox;
        for (int ch = 0; ch < 4; ch++) N[ch] = float(plane[ch][0] * qx + plane[ch][1] * qy + plane[ch][2]);
      };
      auto colour = [&](const float N[4], float col[3]) {
        const float inv = N[3] != 0.0f ? 1.0f / N[3] : 0.0f;
        for (int ch = 0; ch < 3; ch++) {
          col[ch] = unit(N[3] != 0.0f ? N[ch] * inv : mean[ch]) * 255.0f;
          if (round8) col[ch] = float(int(col[ch] + 0.5f));
        }
      };
      const size_t rowBase = size_t(py) * size_t(w_);
      // Pixels partly covered (or not at all) by this facet: the exact test per sample, the
      // covered samples added to the pixel's sums (resolved after the whole mesh).
      auto exact = [&](int from, int to) {
        if (from > to) return;
        int64_t e[3][4];
        for (int k = 0; k < 3; k++)
          for (int s = 0; s < S; s++) e[k][s] = r[k][s] + stepX[k] * from;
        float N[4], col[3];
        planesAt(from, N);
        for (int px = from; px <= to; px++) {
          int n = 0;
          for (int s = 0; s < S; s++) n += (e[0][s] >= 0) & (e[1][s] >= 0) & (e[2][s] >= 0);
          if (n > 0) {
            colour(N, col);
            const size_t i = rowBase + size_t(px);
            if (count_[i] == 0) touched.push_back(uint32_t(i));
            count_[i] = uint8_t(count_[i] + n);
            float* sp = &sum_[i * 3];
            sp[0] += float(n) * col[0], sp[1] += float(n) * col[1], sp[2] += float(n) * col[2];
          }
          for (int k = 0; k < 3; k++)
            for (int s = 0; s < 4; s++) e[k][s] += stepX[k];
          for (int ch = 0; ch < 4; ch++) N[ch] += stepN[ch];
        }
      };
      exact(a, std::min(b, ia - 1));
      if (ia <= ib) {
        // Every sample inside all three edges: no other facet touches the pixel, and its
        // resolved colour is the facet's, written straight into the picture.
        float N[4], col[3];
        planesAt(ia, N);
        for (int px = ia; px <= ib; px++) {
          colour(N, col);
          const size_t i = rowBase + size_t(px);
          if (round8) {
            picture8_[i] = uint32_t(col[0]) | uint32_t(col[1]) << 8 | uint32_t(col[2]) << 16 | 0xff000000u;
          } else {
            picture8_[i] = pack(col[0] / 255.0f, col[1] / 255.0f, col[2] / 255.0f, 1.0f);
            float* f = &pictureF_[i * 4];
            f[0] = col[0] / 255.0f, f[1] = col[1] / 255.0f, f[2] = col[2] / 255.0f, f[3] = 1.0f;
          }
          for (int ch = 0; ch < 4; ch++) N[ch] += stepN[ch];
        }
      }
      exact(std::max(a, ib + 1), b);
    }
  }

  return drawn;
}

long CpuRaster::drawConvex(const std::vector<PassVertex>& v, const std::vector<uint32_t>& triangles,
                           const PixelRect& rect) {
  if (rect.empty()) return 0;
  // Per pixel (whole picture, kept zero between draws): partly covered pixels' sample sums.
  if (sum_.size() != size_t(w_) * size_t(h_) * 3) {
    sum_.assign(size_t(w_) * size_t(h_) * 3, 0.0f);
    count_.assign(size_t(w_) * size_t(h_), 0);
  }
  // Every vertex snapped once (a vertex is shared by about six facets, and both bands read
  // them): 8 bytes a vertex where the facet tests look first.
  // (bounds() has refused any draw with a vertex beyond kMaxWindow or not finite; such a
  // vertex is put at 0 here all the same, so that no conversion can overflow.)
  snapped_.resize(2 * v.size());
  auto inRange = [](float c) { return std::fabs(c) < kMaxWindow ? c : 0.0f; };
  for (size_t i = 0; i < v.size(); i++) {
    snapped_[2 * i] = int32_t(snap(inRange(v[i].window.x)));
    snapped_[2 * i + 1] = int32_t(snap(inRange(v[i].window.y)));
  }
  // Two bands of rows, one on the helper thread: they write disjoint pixels. Small draws
  // are not worth the hand-off (~10 us).
  const int split = helper_ && rect.y1 - rect.y0 >= 32 && triangles.size() >= 3 * 256 ? (rect.y0 + rect.y1) / 2 : rect.y1;
  long drawn[2] = {0, 0};
  auto band = [&](int b) {
    const int y0 = b == 0 ? rect.y0 : split, y1 = b == 0 ? split : rect.y1;
    // The list on this thread's own stack while it grows (the two lists' headers share a
    // cache line: pushing to both from two threads made each thread wait on the other).
    std::vector<uint32_t> touched;
    touched.swap(touched_[b]);
    touched.clear();
    const long n = samples_ == 4 ? drawFacets<4>(v, triangles, rect, y0, y1, touched)
                                 : drawFacets<1>(v, triangles, rect, y0, y1, touched);
    resolve(touched);
    touched.swap(touched_[b]);
    drawn[b] = n;
  };
  if (split < rect.y1) helper_->run([&] { band(1); });
  band(0);
  if (split < rect.y1) helper_->wait();
  drawn_.push_back(rect);
  return drawn[0] + drawn[1];
}

// The resolve: the average of the pixel's samples, those no facet covers the background.
// (Covered samples are opaque: alpha 1 after P3D's blend.)
void CpuRaster::resolve(std::vector<uint32_t>& touched) {
  const int S = samples_;
  const glm::vec4 bg = glm::clamp(background_, 0.0f, 1.0f) * 255.0f;
  const glm::vec4 bgLevels = float_ ? bg : glm::floor(bg + 0.5f);
  const float inv = 1.0f / float(S);
  for (uint32_t i : touched) {
    const int n = count_[i];
    const float rest = float(S - n);
    float* sp = &sum_[size_t(i) * 3];
    const float r = (sp[0] + rest * bgLevels.r) * inv, g = (sp[1] + rest * bgLevels.g) * inv,
                b = (sp[2] + rest * bgLevels.b) * inv, al = (float(n) * 255.0f + rest * bgLevels.a) * inv;
    picture8_[i] = pack(r / 255.0f, g / 255.0f, b / 255.0f, al / 255.0f);
    if (float_) {
      float* f = &pictureF_[size_t(i) * 4];
      f[0] = r / 255.0f, f[1] = g / 255.0f, f[2] = b / 255.0f, f[3] = al / 255.0f;
    }
    sp[0] = sp[1] = sp[2] = 0.0f;  // zero again for the next draw
    count_[i] = 0;
  }
}

void CpuRaster::read(Image& out) const {
  out.width = w_;
  out.height = h_;
  out.rgba.resize(size_t(w_) * size_t(h_) * 4);
  for (int y = 0; y < h_; y++)  // GL rows are bottom-up; images are top-down
    std::memcpy(&out.rgba[size_t(y) * size_t(w_) * 4], &picture8_[size_t(h_ - 1 - y) * size_t(w_)], size_t(w_) * 4);
}

void CpuRaster::readFloat(FloatImage& out) const {
  out.width = w_;
  out.height = h_;
  out.rgb.resize(size_t(w_) * size_t(h_) * 3);
  for (int y = 0; y < h_; y++)
    for (int x = 0; x < w_; x++) {
      const size_t src = size_t(h_ - 1 - y) * size_t(w_) + size_t(x), dst = size_t(y) * size_t(w_) + size_t(x);
      if (float_) {
        for (int ch = 0; ch < 3; ch++) out.rgb[dst * 3 + size_t(ch)] = pictureF_[src * 4 + size_t(ch)];
      } else {
        for (int ch = 0; ch < 3; ch++) out.rgb[dst * 3 + size_t(ch)] = float((picture8_[src] >> (8 * ch)) & 255) / 255.0f;
      }
    }
}

}  // namespace p3d
