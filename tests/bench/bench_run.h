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
  std::string renderer;  // "cpu" or "gl" (--counters)
  std::string device;    // the renderer's own words ("llvmpipe (LLVM 15.0.6, 256 bits), 4x MSAA")
  // The CPU renderer's stages (--stats' "stages:" line, contract C5), medians; -1 if absent.
  double apiMs = -1, vertexMs = -1, rasterMs = -1, resolveMs = -1;
};

// `flags` go after the executable's name (e.g. "--renderer gl"). False if it failed or
// printed no stats.
inline bool runSketch(const std::string& flags, const std::string& exe, int frames, const std::string& mouse, Run& r) {
  std::string cmd = "'" + exe + "' --headless " + flags + " --frames " + std::to_string(frames) + " --mouse " + mouse +
                    " --out /dev/null --stats --counters 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  char line[512];
  bool gotStats = false;
  while (std::fgets(line, sizeof line, p)) {
    int n = 0;
    if (std::sscanf(line, "stats: frames=%d startup_ms=%lf median_ms=%lf p90_ms=%lf", &n, &r.startup, &r.median, &r.p90) == 4)
      gotStats = true;
    char word[256] = {};
    long draws = 0;
    if (std::sscanf(line, "counters: triangles=%ld draw_calls=%ld renderer=%255s", &r.triangles, &draws, word) == 3) {
      r.renderer = word;
      const char* at = std::strstr(line, "device=\"");
      if (at && std::sscanf(at, "device=\"%255[^\"]", word) == 1) r.device = word;
    }
    std::sscanf(line, "stages: api_ms=%lf vertex_ms=%lf raster_ms=%lf resolve_ms=%lf", &r.apiMs, &r.vertexMs,
                &r.rasterMs, &r.resolveMs);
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
