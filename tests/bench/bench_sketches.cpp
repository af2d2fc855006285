// bench_sketches.cpp - the speed table of the README: each chapter sketch headless at
// 400x300 with the mouse at the centre.
//
// A benchmark, not a test: it prints numbers and asserts nothing. Each sketch runs as its
// own process (as a user runs it) with --stats --counters; the table shows the median over
// the runs of each run's median and p90 frame time, and of the start-up time.
// "plain" is the same sketch with P3D_PLAIN=1: Processing's way (one shader evaluating every
// term of every light, both sides, no back-face culling); runs alternate between the two so
// machine noise hits both alike.
//
//   build/bin/bench_sketches [--runs N] [--frames N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Run {
  double startup = 0, median = 0, p90 = 0;
  long triangles = 0;
  std::string renderer;
};

bool runOnce(const std::string& exe, int frames, bool plain, Run& r) {
  std::string cmd = std::string(plain ? "P3D_PLAIN=1 " : "") + "'" + exe + "' --headless --frames " + std::to_string(frames) +
                    " --mouse 200,150 --out /dev/null --stats --counters 2>/dev/null";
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
    if (std::sscanf(line, "counters: triangles=%ld draw_calls=%ld renderer=\"%255[^\"]", &r.triangles, &draws, rend) >= 2)
      r.renderer = rend;
  }
  return pclose(p) == 0 && gotStats;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5, frames = 60;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--frames") frames = std::max(2, std::atoi(argv[i + 1]));
  }
  std::string dir = argv[0];
  dir = dir.substr(0, dir.find_last_of('/') + 1);
  const char* sketches[] = {"ambient", "specular", "shininess", "emissive"};
  std::printf("Chapter sketches, headless 400x300, mouse at (200,150): %d runs x %d frames each\n", runs, frames);
  std::printf("| sketch    | median ms | p90 ms | plain median ms | plain/specialised | triangles/frame | startup ms |\n");
  std::printf("|-----------|-----------|--------|-----------------|-------------------|-----------------|------------|\n");
  std::string renderer;
  for (const char* s : sketches) {
    std::vector<double> med, p90, start, plainMed;
    long tris = 0;
    for (int r = 0; r < runs; r++) {
      Run run, plain;
      if (!runOnce(dir + s, frames, false, run) || !runOnce(dir + s, frames, true, plain)) {
        std::fprintf(stderr, "bench_sketches: %s failed to run\n", s);
        return 1;
      }
      med.push_back(run.median);
      p90.push_back(run.p90);
      start.push_back(run.startup);
      plainMed.push_back(plain.median);
      tris = run.triangles;
      renderer = run.renderer;
    }
    std::printf("| %-9s | %9.2f | %6.2f | %15.2f | %17.2f | %15ld | %10.1f |\n", s, median(med), median(p90),
                median(plainMed), median(plainMed) / median(med), tris, median(start));
  }
  std::printf("renderer: %s\n", renderer.c_str());
  return 0;
}
