// bench_sketches.cpp - the speed table of the README: each chapter sketch headless at
// 400x300 with the mouse at the centre.
//
// A benchmark, not a test: it prints numbers and asserts nothing. Each sketch runs as its
// own process (as a user runs it) with --stats --counters; the table shows the median over
// the runs of each run's median and p90 frame time, and of the start-up time.
// "one shader" is the same sketch with P3D_PLAIN=shader: one shader that does all (every term
// of every light, the specular model chosen at run time); "plain" is P3D_PLAIN=1, Processing's
// way (one shader and no back-face culling). Runs alternate so machine noise hits all alike.
//
//   build/bin/bench_sketches [--runs N] [--frames N] [SKETCH...]
// Without SKETCH names: the four chapter sketches and the all_models and metals examples
// (the chapter's specular models under Phong shading).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_run.h"

namespace {
using bench::median;
using bench::Run;

// P3D_PLAIN=<plain> (or nothing), the mouse at the centre.
bool runOnce(const std::string& exe, int frames, const char* plain, Run& r) {
  return bench::runSketch(plain ? std::string("P3D_PLAIN=") + plain + " " : "", exe, frames, "200,150", r);
}
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args = bench::parseArgs(argc, argv);
  const int runs = args.runs, frames = args.frames;
  std::vector<std::string> sketches = args.names;
  if (sketches.empty())
    sketches = {"ambient", "specular", "shininess", "emissive", "all_models", "fig13_05_cook_torrance_metals"};
  std::string dir = argv[0];
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  std::printf("Headless, mouse at (200,150): %d runs x %d frames each\n", runs, frames);
  std::printf("| sketch                        | median ms | p90 ms | one shader ms | plain ms | plain/specialised | triangles/frame | startup ms |\n");
  std::printf("|-------------------------------|-----------|--------|---------------|----------|-------------------|-----------------|------------|\n");
  std::string renderer;
  for (const std::string& name : sketches) {
    const char* s = name.c_str();
    std::vector<double> med, p90, start, uberMed, plainMed;
    long tris = 0;
    for (int r = 0; r < runs; r++) {
      Run run, uber, plain;
      if (!runOnce(dir + s, frames, nullptr, run) || !runOnce(dir + s, frames, "shader", uber) ||
          !runOnce(dir + s, frames, "1", plain)) {
        std::fprintf(stderr, "bench_sketches: %s failed to run\n", s);
        return 1;
      }
      med.push_back(run.median);
      p90.push_back(run.p90);
      start.push_back(run.startup);
      uberMed.push_back(uber.median);
      plainMed.push_back(plain.median);
      tris = run.triangles;
      renderer = run.renderer;
    }
    std::printf("| %-29s | %9.2f | %6.2f | %13.2f | %8.2f | %17.2f | %15ld | %10.1f |\n", s, median(med), median(p90),
                median(uberMed), median(plainMed), median(plainMed) / median(med), tris, median(start));
  }
  std::printf("renderer: %s\n", renderer.c_str());
  return 0;
}
