// bench_fast.cpp - the ray caster (P3D_FAST=1) against the mesh path (P3D_FAST=0), and what a
// user gets by default (P3D_FAST unset: the runtime picks per sphere): each chapter sketch
// headless at 400x300 at three mouse positions, and the floor (bench_floor: a frame that only
// clears; the frame time includes glFinish, as every sketch's does).
//
// A benchmark, not a test: it prints a table and asserts nothing. Each cell is the median
// over the runs of each run's median (p90) frame time; runs alternate between the two paths
// so that machine noise hits both alike. "startup" is process start to the first finished
// frame (shader compilation included).
//
//   build/bin/bench_fast [--runs N] [--frames N] [SKETCH...]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_run.h"

namespace {
using bench::median;
using bench::Run;

// `fast`: "0", "1", or "" for the default (the variable unset).
bool runOnce(const std::string& exe, int frames, const char* mouse, const char* fast, Run& r) {
  return bench::runSketch(*fast ? std::string("P3D_FAST=") + fast + " " : std::string("env -u P3D_FAST "), exe, frames,
                          mouse, r);
}
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args = bench::parseArgs(argc, argv);
  const int runs = args.runs, frames = args.frames;
  std::vector<std::string> sketches = args.names;
  if (sketches.empty()) sketches = {"ambient", "specular", "shininess", "emissive"};
  std::string dir = argv[0];
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  const char* mice[] = {"0,150", "200,150", "399,150"};

  std::vector<double> floorMed, floorP90;
  for (int r = 0; r < runs; r++) {
    Run f;
    if (!runOnce(dir + "bench_floor", frames, "0,0", "1", f)) {
      std::fprintf(stderr, "bench_fast: bench_floor failed to run\n");
      return 1;
    }
    floorMed.push_back(f.median);
    floorP90.push_back(f.p90);
  }
  std::printf("Headless 400x300, %d runs x %d frames each; floor (clear + finish only): median %.2f ms, p90 %.2f ms\n",
              runs, frames, median(floorMed), median(floorP90));
  std::printf("| sketch    | mouse   | mesh median | mesh p90 | fast median | fast p90 | mesh/fast | default median | startup mesh | startup fast |\n");
  std::printf("|-----------|---------|-------------|----------|-------------|----------|-----------|----------------|--------------|--------------|\n");
  for (const std::string& name : sketches)
    for (const char* mouse : mice) {
      std::vector<double> mm, mp, ms, fm, fp, fs, dm;
      for (int r = 0; r < runs; r++) {
        Run mesh, fast, def;
        if (!runOnce(dir + name, frames, mouse, "0", mesh) || !runOnce(dir + name, frames, mouse, "1", fast) ||
            !runOnce(dir + name, frames, mouse, "", def)) {
          std::fprintf(stderr, "bench_fast: %s failed to run\n", name.c_str());
          return 1;
        }
        mm.push_back(mesh.median), mp.push_back(mesh.p90), ms.push_back(mesh.startup);
        fm.push_back(fast.median), fp.push_back(fast.p90), fs.push_back(fast.startup);
        dm.push_back(def.median);
      }
      std::printf("| %-9s | %-7s | %11.2f | %8.2f | %11.2f | %8.2f | %9.2f | %14.2f | %12.1f | %12.1f |\n", name.c_str(),
                  mouse, median(mm), median(mp), median(fm), median(fp), median(mm) / std::max(median(fm), 1e-9), median(dm),
                  median(ms), median(fs));
    }
  return 0;
}
