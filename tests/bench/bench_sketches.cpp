// bench_sketches.cpp - the speed table of the README: each chapter sketch (and the examples of
// the chapter's models) headless at 400x300 with the mouse at the centre, as a user runs it
// (the default renderer: the CPU renderer headless).
//
// A benchmark, not a test: it prints numbers and asserts nothing. Each sketch runs as its
// own process with --stats --counters; the table shows the median over the runs of each
// run's median and p90 frame time, and of the start-up time.
//
//   build/bin/bench_sketches [--runs N] [--frames N] [SKETCH...]
// Without SKETCH names: the four chapter sketches and the all_models and metals examples
// (the chapter's specular models under Phong shading).
#include <cstdio>
#include <string>
#include <vector>

#include "bench_run.h"

int main(int argc, char** argv) {
  const bench::Args args = bench::parseArgs(argc, argv);
  const int runs = args.runs, frames = args.frames;
  std::vector<std::string> sketches = args.names;
  if (sketches.empty())
    sketches = {"ambient", "specular", "shininess", "emissive", "all_models", "fig13_05_cook_torrance_metals"};
  std::string dir = argv[0];
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  std::printf("Headless, mouse at (200,150): %d runs x %d frames each\n", runs, frames);
  std::printf("| sketch                        | renderer | median ms | p90 ms | triangles/frame | startup ms |\n");
  std::printf("|-------------------------------|----------|-----------|--------|-----------------|------------|\n");
  std::string device;
  for (const std::string& name : sketches) {
    std::vector<double> med, p90, start;
    bench::Run run;
    for (int r = 0; r < runs; r++) {
      if (!bench::runSketch("", dir + name, frames, "200,150", run)) {
        std::fprintf(stderr, "bench_sketches: %s failed to run\n", name.c_str());
        return 1;
      }
      med.push_back(run.median);
      p90.push_back(run.p90);
      start.push_back(run.startup);
    }
    device = run.device;
    std::printf("| %-29s | %-8s | %9.2f | %6.2f | %15ld | %10.1f |\n", name.c_str(), run.renderer.c_str(),
                bench::median(med), bench::median(p90), run.triangles, bench::median(start));
  }
  std::printf("device: %s\n", device.c_str());
  return 0;
}
