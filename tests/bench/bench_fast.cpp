// bench_fast.cpp - the fast path (P3D_FAST unset, what a user gets: frames of spheres drawn on
// the CPU, render/cpu_raster.h) against the mesh path (P3D_FAST=0), and the ray caster
// (P3D_FAST=1) beside them: each chapter sketch headless at 400x300 at three mouse positions,
// against the goal (a tenth of processing.js on SwiftShader: 46 ms shininess, 62 ms
// specular, 6 ms ambient, 5 ms emissive), and the floors (bench_floor: a frame that only
// clears; on GL the frame time includes glFinish, as every sketch's does).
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

  // The floor: a frame that only clears, on GL (P3D_FAST=0) and by default (on the CPU).
  std::vector<double> floorMed, floorP90, cpuFloorMed, cpuFloorP90;
  for (int r = 0; r < runs; r++) {
    Run f, c;
    if (!runOnce(dir + "bench_floor", frames, "0,0", "0", f) || !runOnce(dir + "bench_floor", frames, "0,0", "", c)) {
      std::fprintf(stderr, "bench_fast: bench_floor failed to run\n");
      return 1;
    }
    floorMed.push_back(f.median), floorP90.push_back(f.p90);
    cpuFloorMed.push_back(c.median), cpuFloorP90.push_back(c.p90);
  }
  // (--stats prints frame times to 0.01 ms: a CPU frame that only clears reads 0.00.)
  auto msText = [](double v) {
    char b[32];
    if (v < 0.01) std::snprintf(b, sizeof b, "< 0.01 ms");
    else std::snprintf(b, sizeof b, "%.2f ms", v);
    return std::string(b);
  };
  std::printf("Headless 400x300, %d runs x %d frames each; floor (clear + finish only): GL median %s, p90 %s; "
              "default (a CPU frame) median %s, p90 %s\n",
              runs, frames, msText(median(floorMed)).c_str(), msText(median(floorP90)).c_str(),
              msText(median(cpuFloorMed)).c_str(), msText(median(cpuFloorP90)).c_str());
  std::printf("| sketch    | mouse   | goal ms | mesh median | mesh p90 | fast median | fast p90 | mesh/fast | ray-cast median | startup mesh | startup fast |\n");
  std::printf("|-----------|---------|---------|-------------|----------|-------------|----------|-----------|-----------------|--------------|--------------|\n");
  for (const std::string& name : sketches)
    for (const char* mouse : mice) {
      std::vector<double> mm, mp, ms, fm, fp, fs, rm;
      for (int r = 0; r < runs; r++) {
        Run mesh, fast, ray;
        if (!runOnce(dir + name, frames, mouse, "0", mesh) || !runOnce(dir + name, frames, mouse, "", fast) ||
            !runOnce(dir + name, frames, mouse, "1", ray)) {
          std::fprintf(stderr, "bench_fast: %s failed to run\n", name.c_str());
          return 1;
        }
        mm.push_back(mesh.median), mp.push_back(mesh.p90), ms.push_back(mesh.startup);
        fm.push_back(fast.median), fp.push_back(fast.p90), fs.push_back(fast.startup);
        rm.push_back(ray.median);
      }
      const double goal = name == "shininess" ? 4.6 : name == "specular" ? 6.2 : name == "ambient" ? 0.6 : name == "emissive" ? 0.5 : 0.0;
      char goalText[16] = "-";
      if (goal > 0) std::snprintf(goalText, sizeof goalText, "%.1f", goal);
      std::printf("| %-9s | %-7s | %7s | %11.2f | %8.2f | %11.2f | %8.2f | %9.1f | %15.2f | %12.1f | %12.1f |\n",
                  name.c_str(), mouse, goalText, median(mm), median(mp), median(fm), median(fp),
                  median(mm) / std::max(median(fm), 1e-9), median(rm), median(ms), median(fs));
    }
  return 0;
}
