// bench_fast.cpp - the two renderers side by side: the CPU renderer (what a headless sketch
// gets by default) and GL (--renderer gl: llvmpipe here), each chapter sketch headless at
// 400x300 at three mouse positions, and the floors (bench_floor: a frame that only clears; on
// GL the frame time includes glFinish, as every sketch's does).
//
// A benchmark, not a test: it prints a table and asserts nothing. Each cell is the median
// over the runs of each run's median (p90) frame time; runs alternate between the two
// renderers so that machine noise hits both alike. "startup" is process start to the first
// finished frame (for GL: loading llvmpipe and compiling the shaders included). A renderer
// that cannot run here (a build without the CPU renderer) shows "-".
//
//   build/bin/bench_fast [--runs N] [--frames N] [SKETCH...]
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "bench_run.h"

namespace {
using bench::median;
using bench::Run;

struct Cells {
  std::vector<double> med, p90, start;
  bool ran = true;
  void add(bool ok, const Run& r) {
    ran = ran && ok;
    med.push_back(r.median), p90.push_back(r.p90), start.push_back(r.startup);
  }
  // The median with `decimals` places; "< 0.01" below --stats' resolution; "-" if it did not run.
  std::string ms(const std::vector<double>& v, int decimals = 2) const {
    if (!ran) return "-";
    const double m = median(v);
    if (decimals == 2 && m < 0.01) return "< 0.01";
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", decimals, m);
    return b;
  }
};
}  // namespace

int main(int argc, char** argv) {
  const bench::Args args = bench::parseArgs(argc, argv);
  const int runs = args.runs, frames = args.frames;
  std::vector<std::string> sketches = args.names;
  if (sketches.empty()) sketches = {"ambient", "specular", "shininess", "emissive"};
  std::string dir = argv[0];
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  const char* mice[] = {"0,150", "200,150", "399,150"};

  Cells floorCpu, floorGl;
  for (int r = 0; r < runs; r++) {
    Run c, g;
    floorCpu.add(bench::runSketch("--renderer cpu", dir + "bench_floor", frames, "0,0", c), c);
    floorGl.add(bench::runSketch("--renderer gl", dir + "bench_floor", frames, "0,0", g), g);
  }
  std::printf("Headless 400x300, %d runs x %d frames each; floor (clear only): CPU median %s ms, p90 %s; "
              "GL (clear + finish) median %s ms, p90 %s\n",
              runs, frames, floorCpu.ms(floorCpu.med).c_str(), floorCpu.ms(floorCpu.p90).c_str(),
              floorGl.ms(floorGl.med).c_str(), floorGl.ms(floorGl.p90).c_str());
  std::printf("| sketch    | mouse   | cpu median | cpu p90 | gl median | gl p90 | gl/cpu | startup cpu | startup gl |\n");
  std::printf("|-----------|---------|------------|---------|-----------|--------|--------|-------------|------------|\n");
  for (const std::string& name : sketches)
    for (const char* mouse : mice) {
      Cells cpu, gl;
      for (int r = 0; r < runs; r++) {
        Run c, g;
        cpu.add(bench::runSketch("--renderer cpu", dir + name, frames, mouse, c), c);
        gl.add(bench::runSketch("--renderer gl", dir + name, frames, mouse, g), g);
      }
      std::string ratio = "-";
      if (cpu.ran && gl.ran) {
        char b[32];
        std::snprintf(b, sizeof b, "%.1f", median(gl.med) / std::max(median(cpu.med), 1e-9));
        ratio = b;
      }
      std::printf("| %-9s | %-7s | %10s | %7s | %9s | %6s | %6s | %11s | %10s |\n", name.c_str(), mouse,
                  cpu.ms(cpu.med).c_str(), cpu.ms(cpu.p90).c_str(), gl.ms(gl.med).c_str(), gl.ms(gl.p90).c_str(),
                  ratio.c_str(), cpu.ms(cpu.start, 1).c_str(), gl.ms(gl.start, 1).c_str());
    }
  return 0;
}
