// ear_clip.cpp - see ear_clip.h.
#include "ear_clip.h"

#include <algorithm>
#include <cmath>

namespace p3d {

namespace {

// Twice the signed area of the 2D triangle (a, b, c): > 0 when counter-clockwise.
double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// q inside or on the counter-clockwise triangle (a, b, c).
bool inTriangle(const glm::dvec2& q, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return cross2(a, b, q) >= 0 && cross2(b, c, q) >= 0 && cross2(c, a, q) >= 0;
}

// The polygon as a ring of vertices that are cut one by one, and the grid of its reflex or
// collinear ones (the only vertices that can block an ear).
class Ring {
 public:
  Ring(const std::vector<glm::dvec2>& p, double eps) : p_(p), eps_(eps), next_(p.size()), prev_(p.size()),
                                                         alive_(p.size(), 1), inGrid_(p.size(), 0) {
    const size_t n = p.size();
    for (size_t i = 0; i < n; i++) {
      next_[i] = uint32_t((i + 1) % n);
      prev_[i] = uint32_t((i + n - 1) % n);
    }
    glm::dvec2 lo = p[0], hi = p[0];
    for (const glm::dvec2& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
    // The grid's rows run along the polygon's longer side (its x and y swapped if need be):
    // a test walks the rows a triangle crosses and skips empty cells within a row fast.
    swap_ = hi.y - lo.y > hi.x - lo.x;
    lo_ = grid(lo), hi_ = grid(hi);
    // About one cell per vertex, square cells (a long comb gets a long row of them), at most
    // 2^20 cells: a cell then holds a few vertices.
    const glm::dvec2 size = hi_ - lo_;
    const double cellCount = std::min(double(n), double(1 << 20));
    const double aspect = size.x > 0 && size.y > 0 ? size.x / size.y : 1;
    cells_.x = int(std::clamp(std::round(std::sqrt(cellCount * aspect)), 1.0, cellCount));
    cells_.y = int(std::clamp(std::round(cellCount / cells_.x), 1.0, cellCount));
    scale_ = {size.x > 0 ? cells_.x / size.x : 0, size.y > 0 ? cells_.y / size.y : 0};
    grid_.resize(size_t(cells_.x) * size_t(cells_.y));
    words_ = (cells_.x + 63) / 64;
    occupied_.assign(size_t(words_) * size_t(cells_.y), 0);
    for (size_t i = 0; i < n; i++) noteCorner(uint32_t(i));
  }

  uint32_t next(uint32_t i) const { return next_[i]; }
  uint32_t prev(uint32_t i) const { return prev_[i]; }
  double corner(uint32_t i) const { return cross2(p_[prev_[i]], p_[i], p_[next_[i]]); }

  // Takes i out of the ring; its neighbours' corners change (a reflex one may turn convex,
  // and after a degenerate or forced cut a convex one reflex: it then joins the grid).
  void remove(uint32_t i) {
    const uint32_t a = prev_[i], c = next_[i];
    next_[a] = c;
    prev_[c] = a;
    alive_[i] = 0;
    noteCorner(a);
    noteCorner(c);
  }

  // Whether a remaining reflex or collinear vertex other than a, i, c (or one at their very
  // positions: a polygon may touch itself there) lies in the triangle (a, i, c).
  bool blocked(uint32_t a, uint32_t i, uint32_t c) {
    const glm::dvec2 &pa = p_[a], &pi = p_[i], &pc = p_[c];
    const glm::dvec2 ga = grid(pa), gi = grid(pi), gc = grid(pc);
    const glm::ivec2 from = cell(glm::min(ga, glm::min(gi, gc))), to = cell(glm::max(ga, glm::max(gi, gc)));
    for (int y = from.y; y <= to.y; y++) {
      // Only the cells of this row the triangle crosses: a long thin diagonal ear (a star's
      // spike) has a bounding box of many cells but crosses few of them.
      double x0, x1;
      rowSpan(ga, gi, gc, lo_.y + y / scale_.y, lo_.y + (y + 1) / scale_.y, x0, x1);
      const int cx0 = std::max(from.x, cell({x0, lo_.y}).x), cx1 = std::min(to.x, cell({x1, lo_.y}).x);
      for (int x = nextOccupied(y, cx0, cx1); x >= 0; x = nextOccupied(y, x + 1, cx1)) {
        std::vector<uint32_t>& list = grid_[size_t(y) * size_t(cells_.x) + size_t(x)];
        for (size_t k = 0; k < list.size();) {
          const uint32_t q = list[k];
          // Entries that are cut, or convex now, leave the grid as they are met.
          if (!alive_[q] || corner(q) > eps_) {
            inGrid_[q] = 0;
            list[k] = list.back();
            list.pop_back();
            continue;
          }
          k++;
          if (q == a || q == i || q == c) continue;
          const glm::dvec2& pq = p_[q];
          if (pq == pa || pq == pi || pq == pc) continue;
          if (inTriangle(pq, pa, pi, pc)) return true;
        }
        if (list.empty()) occupied_[size_t(y) * size_t(words_) + size_t(x / 64)] &= ~(uint64_t(1) << (x % 64));
      }
    }
    return false;
  }

 private:
  glm::dvec2 grid(const glm::dvec2& q) const { return swap_ ? glm::dvec2(q.y, q.x) : q; }
  // The cell of a point in grid coordinates (grid()).
  glm::ivec2 cell(const glm::dvec2& q) const {
    glm::dvec2 f = (q - lo_) * scale_;
    return glm::clamp(glm::ivec2(int(f.x), int(f.y)), glm::ivec2(0), cells_ - 1);
  }
  // The x extent of the triangle's part within the strip ya <= y <= yb (widened a little
  // for rounding; the whole row when the grid has no height).
  void rowSpan(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, double ya, double yb, double& x0,
               double& x1) const {
    if (!(scale_.y > 0)) {
      x0 = lo_.x, x1 = hi_.x;
      return;
    }
    x0 = hi_.x, x1 = lo_.x;
    auto take = [&](double x) { x0 = std::min(x0, x), x1 = std::max(x1, x); };
    for (const glm::dvec2* v : {&a, &b, &c})
      if (v->y >= ya && v->y <= yb) take(v->x);
    const glm::dvec2* e[3][2] = {{&a, &b}, {&b, &c}, {&c, &a}};
    for (auto& edge : e) {
      const glm::dvec2 &p = *edge[0], &q = *edge[1];
      for (double y : {ya, yb})
        if ((p.y - y) * (q.y - y) < 0) take(p.x + (q.x - p.x) * (y - p.y) / (q.y - p.y));
    }
    const double pad = 1e-9 * (hi_.x - lo_.x);
    x0 -= pad, x1 += pad;
  }
  // The first cell x0 <= x <= x1 of row y that holds candidates, or -1: long rows of empty
  // cells (a comb's long base) are skipped 64 at a time.
  int nextOccupied(int y, int x0, int x1) const {
    const uint64_t* row = &occupied_[size_t(y) * size_t(words_)];
    for (int x = x0; x <= x1;) {
      uint64_t bits = row[x / 64] >> (x % 64);
      if (bits) {
        x += __builtin_ctzll(bits);
        return x <= x1 ? x : -1;
      }
      x = (x / 64 + 1) * 64;
    }
    return -1;
  }
  void noteCorner(uint32_t i) {
    if (inGrid_[i] || !alive_[i] || corner(i) > eps_) return;
    glm::ivec2 c = cell(grid(p_[i]));
    grid_[size_t(c.y) * size_t(cells_.x) + size_t(c.x)].push_back(i);
    occupied_[size_t(c.y) * size_t(words_) + size_t(c.x / 64)] |= uint64_t(1) << (c.x % 64);
    inGrid_[i] = 1;
  }

  const std::vector<glm::dvec2>& p_;
  const double eps_;
  std::vector<uint32_t> next_, prev_;
  std::vector<uint8_t> alive_, inGrid_;
  bool swap_ = false;
  glm::dvec2 lo_, hi_, scale_;  // the bounds and cells per unit, in grid coordinates
  glm::ivec2 cells_{1, 1};
  std::vector<std::vector<uint32_t>> grid_;
  int words_ = 1;                   // 64-bit words per row of occupied_
  std::vector<uint64_t> occupied_;  // one bit per cell: it holds candidates
};

}  // namespace

void earClip(const std::vector<glm::dvec2>& p, double eps, std::vector<uint32_t>& out) {
  const size_t n = p.size();
  if (n < 3) return;
  Ring ring(p, eps);
  size_t left = n, misses = 0;
  uint32_t i = 0;
  while (left > 3) {
    uint32_t a = ring.prev(i), c = ring.next(i);
    const double area = ring.corner(i);
    if (std::fabs(area) <= eps) {  // collinear or repeated: cut without a triangle
      ring.remove(i);
      left--, misses = 0, i = c;
      continue;
    }
    bool ear = area > 0 && !ring.blocked(a, i, c);
    if (!ear && ++misses > left) {
      // No ear in a whole turn (self-intersecting input, or rounding): cut the corner with
      // the largest positive area, or drop one when nothing convex is left.
      uint32_t best = i;
      double bestArea = -1;
      for (size_t k = 0, v = i; k < left; k++, v = ring.next(uint32_t(v)))
        if (double ar = ring.corner(uint32_t(v)); ar > bestArea) bestArea = ar, best = uint32_t(v);
      i = best, a = ring.prev(i), c = ring.next(i);
      if (!(bestArea > eps)) {
        ring.remove(i);
        left--, misses = 0, i = c;
        continue;
      }
      ear = true;
    }
    if (ear) {
      out.insert(out.end(), {a, i, c});
      ring.remove(i);
      left--, misses = 0;
    }
    i = c;
  }
  if (ring.corner(i) > eps) out.insert(out.end(), {ring.prev(i), i, ring.next(i)});
}

}  // namespace p3d
