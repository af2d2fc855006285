// test_probe.cpp - the pixel probe (--probe X,Y, runtime/render/cpu/probe.h) against the
// picture it explains.
//
// The probe computes each pixel again from what it recorded (the triangles that show in the
// pixel's samples, their corners, the point and normal each vertex colour was lit at), with
// its own interpolation weights (double, perspective-correct barycentrics), its own blend and
// resolve, and the shared lighting code; the picture comes from the rasteriser's float planes
// and SSE lanes. So the two agree only if the probe's account (which triangle, which samples,
// which weights, which terms) is the one that made the pixel. "Within rounding": at most one
// 8-bit level apart (the double weights and the float planes can put a value on either side
// of k + 0.5); the tests print how many agree exactly.
//
// Scenes: renderer_scenes' 87 sphere scenes (each as a coverage frame and a shaded frame; all
// specular models and shading methods), at 4 samples and at 1, a grid of pixels over each
// frame; the chapter's sketches and every example (text labels, strokes, a planar shadow,
// beginShape() shapes, boxes), with the same grid.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "core/png_io.h"

namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "p3d-probe-XXXXXX").string();
    char* made = mkdtemp(t.data());
    return fs::path(made ? made : t);
  }();
  return dir;
}

// A grid of --probe flags over a w x h picture, `step` pixels apart (odd offsets, so that
// the grid does not line up with the scenes' centres).
std::string grid(int w, int h, int step) {
  std::string a;
  for (int x = 7; x < w; x += step)
    for (int y = 5; y < h; y += step) a += " --probe " + std::to_string(x) + "," + std::to_string(y);
  return a;
}

// Runs a sketch headless with `args`; its stdout.
std::string run(const std::string& exe, const std::string& args, int* rc = nullptr, const std::string& env = "") {
  const fs::path out = tempDir() / "stdout.txt";
  const std::string cmd = env + " '" + exe + "' --headless " + args + " > '" + out.string() + "' 2> '" +
                          (tempDir() / "stderr.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  if (rc) *rc = status;
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Tally {
  long reports = 0, exact = 0, withinOne = 0, shaded = 0, edges = 0;
  int worst = 0;
  std::string worstAt;
};

// Every "probe frame F: pixel X,Y: r, g, b" line of `out` against the picture of frame F
// (`picture(F)`), into t.
template <class PictureOf>
void compare(const std::string& out, PictureOf picture, Tally& t, const std::string& what) {
  static const std::regex head(R"(^probe frame (\d+): pixel (\d+),(\d+): (\d+), (\d+), (\d+) )");
  std::map<int, p3d::Image> images;
  std::istringstream in(out);
  std::string line, last;
  bool lit = false;
  auto finish = [&]() {
    if (lit) t.shaded++;
    lit = false;
  };
  while (std::getline(in, line)) {
    if (line.rfind("  each sample:", 0) == 0) {
      // "  each sample: 0 WHO r,g,b | 1 WHO r,g,b ...": an edge pixel when WHO differs.
      std::string rest = line.substr(std::string("  each sample: ").size()) + " | ", first;
      bool differ = false;
      for (size_t at; (at = rest.find(" | ")) != std::string::npos; rest = rest.substr(at + 3)) {
        std::string part = rest.substr(0, at);
        part = part.substr(part.find(' ') + 1);        // the sample's number
        part = part.substr(0, part.rfind(' '));        // its colour
        if (first.empty()) first = part;
        differ = differ || part != first;
      }
      t.edges += differ;
    }
    if (line.find("shading, ") != std::string::npos) lit = true;
    std::smatch m;
    if (!std::regex_search(line, m, head)) continue;
    finish();
    const int f = std::stoi(m[1]), x = std::stoi(m[2]), y = std::stoi(m[3]);
    if (!images.count(f)) {
      std::string err;
      p3d::Image img;
      ASSERT_TRUE(p3d::readPng(picture(f), img, err)) << err;
      images[f] = img;
    }
    const p3d::Image& img = images[f];
    ASSERT_TRUE(x < img.width && y < img.height);
    int diff = 0;
    for (int ch = 0; ch < 3; ch++)
      diff = std::max(diff, std::abs(int(img.rgba[(size_t(y) * size_t(img.width) + size_t(x)) * 4 + size_t(ch)]) -
                                     std::stoi(m[4 + ch])));
    t.reports++;
    t.exact += diff == 0;
    t.withinOne += diff <= 1;
    if (diff > t.worst) t.worst = diff, t.worstAt = what + " frame " + std::to_string(f) + " " + line;
  }
  finish();
}

void print(const char* what, const Tally& t) {
  std::printf("probe: %s: %ld pixels probed (%ld lit by a shape, %ld on an edge), %ld equal to the picture, %ld within "
              "one level, worst %d%s%s\n",
              what, t.reports, t.shaded, t.edges, t.exact, t.withinOne, t.worst, t.worst ? " at " : "",
              t.worstAt.c_str());
}

}  // namespace

// The 87 scenes, every frame (coverage and shaded), at 4 samples and at 1, and with float
// colour buffers at 4 (no rounding per sample: the resolve's mean is rounded once).
TEST(Probe, Scenes87) {
  for (int run_ = 0; run_ < 3; run_++) {
    const int samples = run_ == 1 ? 1 : 4;
    const bool floats = run_ == 2;
    const fs::path dir = tempDir() / ("scenes-" + std::to_string(run_));
    fs::create_directories(dir);
    const std::string out = run(P3D_RENDERER_SCENES, "--frames 174 --samples " + std::to_string(samples) + " --out '" +
                                                         (dir / "f-####.png").string() + "'" + grid(400, 300, 29),
                                nullptr, floats ? "P3D_FLOAT_TARGETS=1" : "");
    Tally t;
    compare(out, [&](int f) {
      char name[32];
      std::snprintf(name, sizeof name, "f-%04d.png", f);
      return (dir / name).string();
    }, t, "renderer_scenes");
    print(("renderer_scenes, 87 scenes x 2 frames, " + std::to_string(samples) + "x" + (floats ? ", float targets" : ""))
              .c_str(),
          t);
    EXPECT_EQ(t.reports, 174L * 14 * 11);
    EXPECT_GT(t.shaded, 2000);  // the grid lands on the spheres, not just the background
    if (samples > 1) {
      EXPECT_GT(t.edges, 20);  // pixels whose samples show the sphere and the background
    }
    EXPECT_EQ(t.withinOne, t.reports) << t.worstAt;
    EXPECT_GE(double(t.exact), 0.99 * double(t.reports));
  }
}

// The chapter's sketches and every example, their last frame.
TEST(Probe, SketchesAndExamples) {
  struct Case {
    const char* exe;
    const char* args;
    int step = 23;  // the grid's spacing
  };
  const Case sketches[] = {
      {"ambient", "--mouse 100,80 --frames 2"},
      {"specular", "--mouse 399,150 --frames 2"},
      {"shininess", "--mouse 100,80 --frames 2"},
      {"emissive", "--mouse 350,250 --frames 2"},
      {"materialProperties", "--mouse 100,80 --frames 2"},
      {"all_models", "--mouse 100,80 --frames 2"},
      {"fig13_01_shading_vs_shadowing", "--mouse 100,80 --frames 2"},
      {"fig13_02_04_reflection_vectors", "--mouse 100,80 --frames 2"},
      {"fig13_03_phong", "--mouse 100,80 --frames 2"},
      {"fig13_04_blinn", "--mouse 100,80 --frames 2"},
      {"fig13_05_cook_torrance_metals", "--mouse 100,80 --frames 2"},
      {"fig13_06_constant_vs_smooth", "--mouse 100,80 --frames 2"},
      {"fig13_07_08_gouraud_quad", "--mouse 100,80 --frames 2"},
      {"fig13_09_gouraud_vs_phong", "--mouse 100,80 --frames 2"},
      // Every API call (120 x 90): 2D shapes, curves, strokes, text, loadPixels()/updatePixels().
      {"api_tour", "--frames 10 --probe 0,0 --probe 2,2", 7},  // (pixels[0] = get(1, 1); set(2, 2, ...))
  };
  Tally all;
  for (const Case& k : sketches) {
    const fs::path png = tempDir() / (std::string(k.exe) + ".png");
    // The pictures are up to 640 x 480; probes outside one are left out by the renderer.
    const std::string out = run(std::string(P3D_BIN_DIR) + "/" + k.exe,
                                std::string(k.args) + " --out '" + png.string() + "'" + grid(640, 480, k.step));
    Tally t;
    compare(out, [&](int) { return png.string(); }, t, k.exe);
    EXPECT_GT(t.reports, 100) << k.exe;
    EXPECT_EQ(t.withinOne, t.reports) << k.exe << ": " << t.worstAt;
    print(k.exe, t);
    all.reports += t.reports, all.exact += t.exact, all.withinOne += t.withinOne, all.shaded += t.shaded;
    all.edges += t.edges;
    if (t.worst > all.worst) all.worst = t.worst, all.worstAt = t.worstAt;
  }
  print("all sketches and examples", all);
}

// What the probe says: the names the chapter uses, per shading method and model.
TEST(Probe, SaysWhatMadeThePixel) {
  const std::string bin = P3D_BIN_DIR;
  // Cook-Torrance under Phong shading (fig13_05: metals), the sphere's middle.
  std::string out = run(bin + "/fig13_05_cook_torrance_metals", "--mouse 100,80 --frames 2 --out '" +
                                                                     (tempDir() / "ct.png").string() + "' --probe 110,120");
  for (const char* word : {"Phong shading", "Cook-Torrance", "alpha", "gamma", "xi", "theta1", "  F ", "  D ", "  G ",
                           "ambient", "diffuse", "specular", "weights", "before rounding"})
    EXPECT_NE(out.find(word), std::string::npos) << word << " in\n" << out;
  // Gouraud shading (shininess: P3D's default): the corners' colours and their weights.
  out = run(bin + "/shininess", "--frames 2 --out '" + (tempDir() / "g.png").string() + "' --probe 150,140");
  for (const char* word : {"Gouraud shading", "corner 0:", "corner 2:", "corners ", "perspective-correct", "directionalLight"})
    EXPECT_NE(out.find(word), std::string::npos) << word << " in\n" << out;
  // Flat shading (fig13_06, left): lit once at the centroid, and named a sphere (its flat copy).
  out = run(bin + "/fig13_06_constant_vs_smooth", "--mouse 200,90 --frames 2 --out '" + (tempDir() / "f.png").string() +
                                                      "' --probe 150,180");
  for (const char* word : {"sphere() 12x12 (draw 1, fill): flat shading", "lit once, at the triangle's centroid"})
    EXPECT_NE(out.find(word), std::string::npos) << word << " in\n" << out;
  // A background pixel is the background.
  out = run(bin + "/shininess", "--frames 2 --out '" + (tempDir() / "g.png").string() + "' --probe 2,2");
  EXPECT_NE(out.find("background 32.0, 32.0, 32.0"), std::string::npos) << out;
}

// With the GL renderer: one message, the sketch goes on (exit 0, its picture written).
TEST(Probe, GlRendererAndBadPixelsSaySoAndGoOn) {
  int rc = -1;
  const fs::path png = tempDir() / "gl.png";
  run(std::string(P3D_BIN_DIR) + "/shininess", "--renderer gl --frames 2 --probe 10,10 --out '" + png.string() + "'", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_TRUE(fs::exists(png));
  std::ifstream in(tempDir() / "stderr.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("shininess: --probe: the probe reads the CPU renderer"), std::string::npos) << ss.str();
  // A pixel outside the picture: one message, the others probed, exit 0.
  const std::string out = run(std::string(P3D_BIN_DIR) + "/shininess", "--frames 2 --probe 500,10 --probe 10,10 --out '" +
                                                                       png.string() + "'", &rc);
  EXPECT_EQ(rc, 0);
  EXPECT_NE(out.find("probe frame 2: pixel 10,10: "), std::string::npos) << out;
  std::ifstream in2(tempDir() / "stderr.txt");
  std::stringstream err2;
  err2 << in2.rdbuf();
  EXPECT_NE(err2.str().find("shininess: --probe 500,10 is outside the 400x300 picture; that pixel is not probed"),
            std::string::npos)
      << err2.str();
  // Bad input: a usage error naming the flag (exit 2).
  run(std::string(P3D_BIN_DIR) + "/shininess", "--probe 10", &rc);
  EXPECT_EQ(WEXITSTATUS(rc), 2);
}
