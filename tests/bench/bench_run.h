// bench_run.h - what the bench executables share: run a sketch as its own process (as a user
// runs it) with --stats --counters, read its numbers back, and take medians.
#pragma once
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace bench {

struct Run {
  double startup = 0, median = 0, p90 = 0;  // ms: process start to first frame; frame times
  long triangles = 0;
  std::string renderer;
};

// `env` is prepended to the command (e.g. "P3D_FAST=1 "). False if it failed or printed no stats.
inline bool runSketch(const std::string& env, const std::string& exe, int frames, const std::string& mouse, Run& r) {
  std::string cmd = env + "'" + exe + "' --headless --frames " + std::to_string(frames) + " --mouse " + mouse +
                    " --out /dev/null --stats --counters 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  char line[512];
  bool gotStats = false;
  while (std::fgets(line, sizeof line, p)) {
    int n = 0;
    if (std::sscanf(line, "stats: frames=%d startup_ms=%lf median_ms=%lf p90_ms=%lf", &n, &r.startup, &r.median, &r.p90) == 4)
      gotStats = true;
    char rend[256] = {};
    long draws = 0;
    if (std::sscanf(line, "counters: triangles=%ld draw_calls=%ld", &r.triangles, &draws) == 2) {
      const char* at = std::strstr(line, "renderer=\"");
      if (at && std::sscanf(at, "renderer=\"%255[^\"]", rend) == 1) r.renderer = rend;
    }
  }
  return pclose(p) == 0 && gotStats;
}

// The benches' command line: [--runs N] [--frames N] [NAME...].
struct Args {
  int runs = 5, frames = 60;
  std::vector<std::string> names;
};
inline Args parseArgs(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; i++) {
    std::string s = argv[i];
    if (s == "--runs" && i + 1 < argc) a.runs = std::max(1, std::atoi(argv[++i]));
    else if (s == "--frames" && i + 1 < argc) a.frames = std::max(2, std::atoi(argv[++i]));
    else a.names.push_back(s);
  }
  return a;
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace bench
