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
    lo_ = hi_ = p[0];
    for (const glm::dvec2& q : p) lo_ = glm::min(lo_, q), hi_ = glm::max(hi_, q);
    // About one cell per vertex (at most 1024 x 1024): a cell then holds a few vertices.
    cells_ = int(std::clamp(std::ceil(std::sqrt(double(n))), 1.0, 1024.0));
    glm::dvec2 size = hi_ - lo_;
    scale_ = {size.x > 0 ? cells_ / size.x : 0, size.y > 0 ? cells_ / size.y : 0};
    grid_.resize(size_t(cells_) * size_t(cells_));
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
    const glm::ivec2 from = cell(glm::min(pa, glm::min(pi, pc))), to = cell(glm::max(pa, glm::max(pi, pc)));
    for (int y = from.y; y <= to.y; y++)
      for (int x = from.x; x <= to.x; x++) {
        std::vector<uint32_t>& list = grid_[size_t(y) * size_t(cells_) + size_t(x)];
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
      }
    return false;
  }

 private:
  glm::ivec2 cell(const glm::dvec2& q) const {
    glm::dvec2 f = (q - lo_) * scale_;
    return glm::clamp(glm::ivec2(int(f.x), int(f.y)), glm::ivec2(0), glm::ivec2(cells_ - 1));
  }
  void noteCorner(uint32_t i) {
    if (inGrid_[i] || !alive_[i] || corner(i) > eps_) return;
    glm::ivec2 c = cell(p_[i]);
    grid_[size_t(c.y) * size_t(cells_) + size_t(c.x)].push_back(i);
    inGrid_[i] = 1;
  }

  const std::vector<glm::dvec2>& p_;
  const double eps_;
  std::vector<uint32_t> next_, prev_;
  std::vector<uint8_t> alive_, inGrid_;
  glm::dvec2 lo_, hi_, scale_;
  int cells_ = 1;
  std::vector<std::vector<uint32_t>> grid_;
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
