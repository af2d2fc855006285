// speed_vs_error.cpp - build/bin/speed-vs-error: speed against error for the chapter scenes.
//
//   build/bin/speed-vs-error --out DIR [--quick] [--frames N]
//
// One headless GL context in this process. For each chapter scene (mouse at the centre),
// reflection model, shading method and sphere detail (and once with sphereDetailAuto()), it
// draws the scene for a warm-up frame and N timed frames (each frame timed from the start of
// draw() to the end of the GPU work, as the runner's --stats), in 3 passes over the whole sweep
// (the median of the passes' medians is reported), reads the first pass's picture back, draws
// the same geometry unlit to get its coverage, and compares with the ray-cast reference
// (raycast_reference.h). Output: DIR/results.csv, DIR/<scene>-<model>.svg, DIR/summary.md
// (docs/speed-vs-error.md explains them). Exit codes: 0 done, 1 runtime failure (no GL
// context, unwritable DIR), 2 bad usage.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/auto_detail.h"
#include "core/context.h"
#include "core/message.h"
#include "core/png_io.h"
#include "platform/platform.h"
#include "processing.h"
#include "raycast_reference.h"
#include "render/gl_renderer.h"
#include "sve_report.h"
#include "sve_scenes.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;
using namespace p3d;

const char* const kUsage =
    "usage: speed-vs-error --out DIR [--quick] [--frames N]\n"
    "\n"
    "Renders the four chapter scenes (ambient, specular, shininess, emissive; mouse at the\n"
    "centre) headless with every specular model (processing, phong, blinn, cook-torrance)\n"
    "under every shading method (flat, gouraud, phong) at sphere details 3..256 and with\n"
    "sphereDetailAuto(), times each, and compares each picture with a double-precision\n"
    "ray-cast reference of the true spheres. Writes DIR/results.csv, DIR/<scene>-<model>.svg\n"
    "(error against time, Pareto front marked) and DIR/summary.md. Progress goes to stderr.\n"
    "\n"
    "  --out DIR    where to write (created if missing)\n"
    "  --quick      a small sweep (details 6..96 and 256, 1 pass of 1 timed frame), for tests\n"
    "  --frames N   timed frames per configuration and pass (default 5 in each of 3 passes;\n"
    "               --quick: 1 in 1 pass)\n"
    "  --help       this text\n"
    "\n"
    "Exit codes: 0 done, 1 runtime failure (no GL context, unwritable DIR), 2 bad usage.\n";

struct Options {
  std::string out;
  bool quick = false;
  int frames = -1;
};

int usageError(const std::string& message) {
  std::fprintf(stderr, "speed-vs-error: %s (see speed-vs-error --help)\n", message.c_str());
  return 2;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = size_t(p * double(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// The errors of one picture against the reference (sve_report.h Row).
void compare(const Image& gl, const Image& mask, const raycast::Image& ref, sve::Row& row) {
  const int W = ref.width, H = ref.height;
  auto glCovers = [&](int x, int y) { return mask.rgba[(size_t(y) * W + x) * 4] > 127; };
  auto refCovers = [&](int x, int y) { return ref.sphereAt(x, y) >= 0; };
  double sumI = 0, sumR = 0;
  long nI = 0, nR = 0, gt1 = 0, gt2 = 0, mismatch = 0;
  row.maxInterior = row.maxRim = 0;
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      const bool a = glCovers(x, y), b = refCovers(x, y);
      if (a != b) mismatch++;
      if (!a || !b) continue;
      // Rim: within 1.5 px of either silhouette = one of the 8 neighbours (or the image edge)
      // is background in either picture.
      bool rim = false;
      for (int dy = -1; dy <= 1 && !rim; dy++)
        for (int dx = -1; dx <= 1 && !rim; dx++) {
          const int nx = x + dx, ny = y + dy;
          rim = nx < 0 || ny < 0 || nx >= W || ny >= H || !glCovers(nx, ny) || !refCovers(nx, ny);
        }
      double e = 0;
      const uint8_t* p = &gl.rgba[(size_t(y) * W + x) * 4];
      for (int k = 0; k < 3; k++) e = std::max(e, std::abs(double(p[k]) - ref.at(x, y)[k]));
      if (rim) {
        sumR += e * e, nR++;
        row.maxRim = std::max(row.maxRim, e);
      } else {
        sumI += e * e, nI++;
        row.maxInterior = std::max(row.maxInterior, e);
        if (e > 1) gt1++;
        if (e > 2) gt2++;
      }
    }
  }
  row.rmseInterior = nI ? std::sqrt(sumI / nI) : 0;
  row.rmseRim = nR ? std::sqrt(sumR / nR) : 0;
  row.coverageMismatch = mismatch;
  row.fracGt1 = nI ? double(gt1) / nI : 0;
  row.fracGt2 = nI ? double(gt2) / nI : 0;
}

std::string minutes(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%dm%02ds", int(s) / 60, int(s) % 60);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; i++) {
    const std::string a = argv[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= argc) return false;
      v = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--quick") {
      opt.quick = true;
    } else if (a == "--out") {
      if (!value(opt.out) || opt.out.empty()) return usageError("--out needs a directory");
    } else if (a == "--frames") {
      std::string v;
      if (!value(v)) return usageError("--frames needs a number");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (v.empty() || *end || n < 1 || n > 1000) return usageError("--frames must be 1..1000, got '" + v + "'");
      opt.frames = int(n);
    } else {
      return usageError("unknown option '" + a + "'");
    }
  }
  if (opt.out.empty()) return usageError("--out DIR is required");
  const int frames = opt.frames > 0 ? opt.frames : (opt.quick ? 1 : 5);

  // The output directory, checked before any work.
  std::error_code ec;
  fs::create_directories(opt.out, ec);
  const std::string probe = (fs::path(opt.out) / ".speed-vs-error-probe").string();
  if (FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    fs::remove(probe, ec);
  } else {
    std::fprintf(stderr, "speed-vs-error: cannot write to '%s'%s\n", opt.out.c_str(),
                 ec ? (": " + ec.message()).c_str() : "");
    return 1;
  }

  // One headless GL context for the whole sweep, single-sampled: every pixel is sampled once
  // at its centre, exactly where the reference casts its ray.
  std::string message;
  std::unique_ptr<Platform> platform = createHeadlessPlatform("", message);
  if (!message.empty()) notice("speed-vs-error: " + message);
  if (!platform) return 1;
  Context& c = ctx();
  c.sketchName = "speed-vs-error";
  c.openSurface = [&](int w, int h, int samples) -> std::unique_ptr<Renderer> {
    std::string err;
    if (!platform->open(w, h, "speed-vs-error", err) || !loadGl(*platform, err)) {
      notice("speed-vs-error: " + err);
      return nullptr;
    }
    GlRendererOptions options;  // (no program cache: every run compiles its programs)
    options.contextName = platform->name();
    auto r = createGLRenderer(w, h, samples, options, err);  // it times the GL rasteriser
    if (!r) notice("speed-vs-error: " + err);
    return r;
  };
  c.millisSource = [] { return 0; };
  size(400, 300, P3D);
  noSmooth();
  noStroke();
  c.openIfNeeded();
  const std::string device = c.renderer->description();

  const std::vector<int> details = opt.quick ? std::vector<int>{6, 8, 12, 16, 24, 32, 48, 64, 96, 256}
                                             : std::vector<int>{3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 200, 256};
  const float autoTarget = 0.5f;
  const auto scenes = sve::chapterScenes();
  const size_t groups = scenes.size() * sve::models().size();
  // The machine may be shared: the sweep runs `passes` times, and a configuration's median is
  // the median of its passes' medians (as bench_sketches does with its runs), so that a burst
  // of other work slows one pass of a configuration, not its result. Pictures and errors are
  // deterministic: they are taken in the first pass.
  const int passes = opt.quick ? 1 : 3;
  std::vector<sve::Row> rows;
  std::vector<std::vector<double>> passMedians, allFrames;  // per row
  const Clock::time_point start = Clock::now();
  size_t done = 0;

  // Times one configuration: a warm-up frame, then `frames` timed ones. With `measure`, also
  // reads the picture back, draws the coverage and compares with the reference.
  auto run = [&](const raycast::SceneSpec& scene, const raycast::Image* ref, int model, int method,
                 int detail, sve::Row& row, std::vector<double>& ms) -> bool {
    for (int f = 0; f <= frames; f++) {
      const Clock::time_point t0 = Clock::now();
      c.state.material = Material();  // each frame starts from a fresh sketch's material
      c.beginFrame();
      sve::drawScene(scene, model, method, detail, autoTarget);
      row.triangles = c.renderer->counters.triangles;
      c.endFrame();
      if (f > 0) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    row.detail = detail > 0 ? detail : lastAutoSphereDetail();
    if (!ref) return true;
    Image picture, mask;
    if (!c.renderer->readPixels(picture)) return false;
    c.state.material = Material();
    c.beginFrame();
    sve::drawCoverage(scene, method, detail, autoTarget);
    c.endFrame();
    if (!c.renderer->readPixels(mask)) return false;
    if (const char* keep = std::getenv("P3D_SVE_KEEP"); keep && *keep) {  // diagnosis: the pictures
      std::string err, tag = std::string(keep) + "/" + scene.name + "-" + std::to_string(model) + "-" +
                             std::to_string(method) + "-" + std::to_string(row.detail);
      writePng(tag + "-gl.png", picture, err);
      writePng(tag + "-mask.png", mask, err);
    }
    compare(picture, mask, *ref, row);
    return true;
  };

  for (int pass = 0; pass < passes; pass++) {
    size_t index = 0;  // row index within the pass
    size_t group = 0;
    for (const auto& scene0 : scenes) {
      for (const auto& model : sve::models()) {
        const Clock::time_point g0 = Clock::now();
        const raycast::SceneSpec scene = sve::withModel(scene0, model.model);
        raycast::Image ref;
        if (pass == 0) ref = raycast::render(scene);
        for (const auto& method : sve::methods()) {
          std::vector<int> list = details;
          list.push_back(0);  // 0: sphereDetailAuto(autoTarget)
          for (int d : list) {
            if (pass == 0) {
              sve::Row row;
              row.scene = scene.name;
              row.model = model.name;
              row.method = method.name;
              row.mode = d > 0 ? "fixed" : "auto";
              rows.push_back(row);
              passMedians.emplace_back();
              allFrames.emplace_back();
            }
            std::vector<double> ms;
            if (!run(scene, pass == 0 ? &ref : nullptr, model.model, method.method, d, rows[index], ms)) {
              std::fprintf(stderr, "speed-vs-error: cannot read the frame back\n");
              return 1;
            }
            passMedians[index].push_back(percentile(ms, 0.5));
            allFrames[index].insert(allFrames[index].end(), ms.begin(), ms.end());
            index++;
          }
        }
        group++, done++;
        const double spent = std::chrono::duration<double>(Clock::now() - start).count();
        const double eta = spent / done * double(groups * passes - done);
        std::fprintf(stderr, "speed-vs-error: pass %d/%d [%zu/%zu] %s / %s: %.1f s, ETA %s\n", pass + 1, passes,
                     group, groups, scene.name.c_str(), model.name,
                     std::chrono::duration<double>(Clock::now() - g0).count(), minutes(eta).c_str());
      }
    }
  }
  for (size_t i = 0; i < rows.size(); i++) {
    rows[i].medianMs = percentile(passMedians[i], 0.5);
    rows[i].p90Ms = percentile(allFrames[i], 0.9);
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  std::string err;
  const fs::path dir(opt.out);
  bool ok = sve::writeCsv((dir / "results.csv").string(), rows, err);
  for (const auto& scene : scenes)
    for (const auto& model : sve::models())
      ok = ok && sve::writePlot((dir / (scene.name + "-" + model.name + ".svg")).string(), rows, scene.name,
                                model.name, err);
  sve::SummaryInfo info;
  info.autoTarget = autoTarget;
  info.frames = frames;
  info.passes = passes;
  info.seconds = seconds;
  info.device = device;
  info.quick = opt.quick;
  ok = ok && sve::writeSummary((dir / "summary.md").string(), rows, info, err);
  if (!ok) {
    std::fprintf(stderr, "speed-vs-error: %s\n", err.c_str());
    return 1;
  }
  std::fprintf(stderr, "speed-vs-error: %zu configurations in %s; wrote %s/results.csv, %s/summary.md and %zu plots\n",
               rows.size(), minutes(seconds).c_str(), opt.out.c_str(), opt.out.c_str(), groups);
  c.renderer.reset();
  platform.reset();
  return 0;
}
