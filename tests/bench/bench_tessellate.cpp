// bench_tessellate.cpp - endShape()'s triangulation of large concave polygons (ear_clip.h):
// stars of 1,000 to 100,000 vertices (the thin spikes make most vertices reflex) and a comb
// (a long base with teeth), timed in-process. A benchmark, not a test: it prints a table and
// asserts nothing; each cell is the median of --runs runs.
//
//   build/bin/bench_tessellate [--runs N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/tessellate.h"

void draw() {}  // the runtime declares the sketch callbacks; this is not a sketch

namespace {

std::vector<glm::vec3> star(int vertices) {  // outer radius 100, inner 40
  std::vector<glm::vec3> p;
  const int k = vertices / 2;
  for (int i = 0; i < 2 * k; i++) {
    double a = i * M_PI / k, r = i % 2 ? 40 : 100;
    p.push_back({float(r * std::cos(a)), float(r * std::sin(a)), 0});
  }
  return p;
}

std::vector<glm::vec3> comb(int vertices) {  // teeth 1 wide, 5 tall, on a base 1 tall
  const int teeth = (vertices - 4) / 4;
  std::vector<glm::vec3> p = {{0, 0, 0}, {float(2 * teeth + 1), 0, 0}};
  for (int t = teeth - 1; t >= 0; t--) {
    float x = float(2 * t + 1);
    p.push_back({x + 1, 1, 0});
    p.push_back({x + 1, 6, 0});
    p.push_back({x, 6, 0});
    p.push_back({x, 1, 0});
  }
  p.push_back({0, 1, 0});
  return p;
}

double timeMs(const std::vector<glm::vec3>& p, size_t& triangles) {
  auto t0 = std::chrono::steady_clock::now();
  triangles = p3d::triangulatePolygon(p).size() / 3;
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  for (int i = 1; i + 1 < argc; i++)
    if (std::strcmp(argv[i], "--runs") == 0) runs = std::max(1, std::atoi(argv[i + 1]));
  std::printf("| polygon | vertices | triangles | median ms | ms per 1000 vertices |\n|---|---|---|---|---|\n");
  for (const char* kind : {"star", "comb"})
    for (int n : {1000, 5000, 20000, 100000}) {
      std::vector<glm::vec3> p = std::strcmp(kind, "star") == 0 ? star(n) : comb(n);
      std::vector<double> ms;
      size_t tris = 0;
      for (int r = 0; r < runs; r++) ms.push_back(timeMs(p, tris));
      std::sort(ms.begin(), ms.end());
      const double med = ms[ms.size() / 2];
      std::printf("| %s | %zu | %zu | %.2f | %.3f |\n", kind, p.size(), tris, med, med * 1000.0 / double(p.size()));
    }
  return 0;
}
