// test_renderers.cpp - the CPU renderer (--renderer cpu) against the GL renderer's mesh path
// on llvmpipe (--renderer gl: Debian 12's Mesa 22.3 with LLVM 15 pins it), which
// tests/pixels holds to the independent double-precision reference. llvmpipe offers 1 and 4
// samples, so both renderers draw at --samples 4 and --samples 1.
//
//  * Scenes: 87 sphere scenes (scene_configs.h: details 3..200 and uneven ones, flat /
//    Gouraud / Phong shading, all six specular models, five light directions, several sizes
//    and places, perspective and ortho), each as a coverage frame (unlit white on black: a
//    pixel's level says how many of its samples are covered) and a shaded frame. Coverage:
//    the samples covered one way only, per frame. Shading: inside the silhouette (the pixel
//    and its 3x3 neighbourhood fully covered both ways), pixels more than one 8-bit level
//    apart. With float colour buffers (P3D_FLOAT_TARGETS=1) the same, before rounding:
//    within half a level.
//  * Sketches: the chapter's four, every example, the four benchmark scenes; pixels more than
//    one level apart, per picture, against a bound that says why each is there (kSketches).
//
// Why the two are not identical everywhere (measured, printed by each test):
//  * A colour is interpolated at the pixel centre from planes (both set up as llvmpipe does),
//    but llvmpipe evaluates them with fused multiply-adds (the JIT uses FMA on this CPU) and
//    the CPU renderer without (SSE2): a value within a hair of k + 0.5 rounds either way
//    (one level), and where a pixel centre lies far outside a thin facet (extrapolated, at
//    facet edges under MSAA) the planes are ill-conditioned and the two differ more.
//  * Depth is interpolated in float by both, but llvmpipe stores it in 24 bits: where two
//    surfaces are at the same depth (coplanar faces, z-fighting) the rounding decides, and
//    the two decide differently (the boxes of mixture_grid: every column's side faces lie in
//    one plane).
//  * Strokes (line(), outlines): the CPU renderer runs P3D's line shader in C++; llvmpipe's
//    compiled GLSL rounds a few window positions differently, so a line's edge moves by a
//    sample here and there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/png_io.h"
#include "scene_configs.h"

namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "p3d-renderers-XXXXXX").string();
    char* made = mkdtemp(t.data());
    return fs::path(made ? made : t);
  }();
  return dir;
}

// Runs `exe` headless; false on failure.
bool run(const std::string& exe, const std::string& env, const std::string& args) {
  const std::string cmd = env + " '" + exe + "' --headless " + args + " > /dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

p3d::Image load(const fs::path& path) {
  p3d::Image img;
  std::string err;
  EXPECT_TRUE(p3d::readPng(path.string(), img, err)) << path << ": " << err;
  return img;
}
p3d::FloatImage loadFloat(const fs::path& path) {
  p3d::FloatImage img;
  std::string err;
  EXPECT_TRUE(p3d::readPfm(path.string(), img, err)) << path << ": " << err;
  return img;
}

// Covered samples of a coverage frame's pixel (8-bit or float).
int samplesAt(const p3d::Image& c, int x, int y, int samples) {
  if (x < 0 || y < 0 || x >= c.width || y >= c.height) return 0;
  return int(std::lround(c.rgba[(size_t(y) * size_t(c.width) + size_t(x)) * 4] * samples / 255.0));
}
int samplesAt(const p3d::FloatImage& c, int x, int y, int samples) {
  if (x < 0 || y < 0 || x >= c.width || y >= c.height) return 0;
  return int(std::lround(c.rgb[(size_t(y) * size_t(c.width) + size_t(x)) * 3] * float(samples)));
}
template <class Img>
bool insideBoth(const Img& a, const Img& b, int x, int y, int samples) {
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++)
      if (samplesAt(a, x + dx, y + dy, samples) != samples || samplesAt(b, x + dx, y + dy, samples) != samples)
        return false;
  return true;
}
int levelsApart(const p3d::Image& a, const p3d::Image& b, int x, int y) {
  const size_t i = (size_t(y) * size_t(a.width) + size_t(x)) * 4;
  int e = 0;
  for (int c = 0; c < 3; c++) e = std::max(e, std::abs(int(a.rgba[i + size_t(c)]) - int(b.rgba[i + size_t(c)])));
  return e;
}
double levelsApart(const p3d::FloatImage& a, const p3d::FloatImage& b, int x, int y) {
  const size_t i = (size_t(y) * size_t(a.width) + size_t(x)) * 3;
  double e = 0;
  for (int c = 0; c < 3; c++)
    e = std::max(e, 255.0 * std::fabs(double(std::clamp(a.rgb[i + size_t(c)], 0.0f, 1.0f)) -
                                      double(std::clamp(b.rgb[i + size_t(c)], 0.0f, 1.0f))));
  return e;
}

fs::path frame(const std::string& way, int n, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "-%04d.%s", n, ext);
  return tempDir() / (way + name);
}

// The 87 scenes drawn by `renderer` at `samples` into way-NNNN.ext.
bool renderScenes(const std::string& way, const char* renderer, int samples, const char* ext, const char* env = "") {
  return run(P3D_RENDERER_SCENES, env,
             std::string("--renderer ") + renderer + " --samples " + std::to_string(samples) + " --frames " +
                 std::to_string(2 * scenes::kConfigCount) + " --out '" + (tempDir() / (way + "-####." + ext)).string() +
                 "'");
}

// Bounds, measured over the 87 scenes (the test prints the counts):
//  * coverage: a sample in one scene of 87 at 4x (detail 16, the rim): a window position a
//    rounding apart from llvmpipe's;
//  * flat shading: a facet's colour jumps at its edges, so where a facet edge runs within a
//    rounding of a row of sample positions the whole row takes the other facet's colour:
//    llvmpipe's compiled flat-shading vertex shader rounds some window positions differently
//    from its other shaders (the coverage frames, drawn unlit, agree sample for sample), up to
//    ~190 pixels in a frame, by up to ~100 levels (two neighbouring facets' colours);
//  * Gouraud and Phong shading: the colour is continuous across edges; a few interior pixels
//    per frame more than one level apart (rounding near k + 0.5, and the extrapolated colour
//    of a facet thinner than a pixel under MSAA).
constexpr long kCoverageSamples = 2;      // samples covered one way only, per frame
constexpr int kInteriorOver1 = 8;         // interior pixels more than one level apart, per frame
constexpr int kFlatInteriorOver1 = 250;   // ... under flat shading
constexpr double kInteriorWorst = 64;     // the largest difference, Gouraud and Phong
constexpr double kFlatInteriorWorst = 128;  // ... flat shading (two facets' colours)
constexpr double kFloatOverHalf = 0.002;  // float targets: the share of interior pixels beyond half a level

void compareScenes(int samples) {
  const std::string cpu = "cpu" + std::to_string(samples), gl = "gl" + std::to_string(samples);
  ASSERT_TRUE(renderScenes(cpu, "cpu", samples, "png")) << "renderer_scenes did not run (cpu)";
  ASSERT_TRUE(renderScenes(gl, "gl", samples, "png")) << "renderer_scenes did not run (gl)";
  long coverage = 0, interior = 0, over1 = 0, anyDiff = 0;
  int worst = 0;
  std::string worstScene;
  for (int c = 0; c < scenes::kConfigCount; c++) {
    const std::string what = scenes::describe(scenes::config(c)) + " at " + std::to_string(samples) + "x";
    const p3d::Image covC = load(frame(cpu, 2 * c + 1, "png")), covG = load(frame(gl, 2 * c + 1, "png"));
    const p3d::Image shC = load(frame(cpu, 2 * c + 2, "png")), shG = load(frame(gl, 2 * c + 2, "png"));
    ASSERT_EQ(covC.rgba.size(), covG.rgba.size());
    ASSERT_EQ(shC.rgba.size(), shG.rgba.size());
    long frameCoverage = 0;
    int frameOver1 = 0, frameWorst = 0;
    for (int y = 0; y < shC.height; y++)
      for (int x = 0; x < shC.width; x++) {
        frameCoverage += std::abs(samplesAt(covC, x, y, samples) - samplesAt(covG, x, y, samples));
        const int e = levelsApart(shC, shG, x, y);
        anyDiff += e > 0;
        if (!insideBoth(covC, covG, x, y, samples)) continue;
        interior++;
        frameOver1 += e > 1;
        frameWorst = std::max(frameWorst, e);
      }
    coverage += frameCoverage;
    over1 += frameOver1;
    if (frameWorst > worst) worst = frameWorst, worstScene = what;
    EXPECT_LE(frameCoverage, kCoverageSamples) << what << ": " << frameCoverage << " samples covered one way only";
    const bool flat = scenes::config(c).method == 0;
    EXPECT_LE(frameOver1, flat ? kFlatInteriorOver1 : kInteriorOver1)
        << what << ": " << frameOver1 << " interior pixels over one level apart";
    EXPECT_LE(frameWorst, flat ? kFlatInteriorWorst : kInteriorWorst)
        << what << ": an interior pixel " << frameWorst << " levels apart";
  }
  std::printf("renderers: 87 scenes at %dx: %ld samples covered one way only; %ld of %ld interior pixels more than "
              "one level apart (worst %d levels: %s); %ld pixels differ at all\n",
              samples, coverage, over1, interior, worst, worstScene.c_str(), anyDiff);
}

TEST(Renderers, ScenesAt4Samples) { compareScenes(4); }
TEST(Renderers, ScenesAt1Sample) { compareScenes(1); }

// Float colour buffers: the colours before 8-bit rounding, so "within half a level" is
// measured as the issue states it.
TEST(Renderers, ScenesInFloatWithinHalfALevel) {
  ASSERT_TRUE(renderScenes("fcpu", "cpu", 4, "pfm", "P3D_FLOAT_TARGETS=1"));
  ASSERT_TRUE(renderScenes("fgl", "gl", 4, "pfm", "P3D_FLOAT_TARGETS=1"));
  long interior = 0, overHalf = 0, within001 = 0;
  double worst = 0;
  for (int c = 0; c < scenes::kConfigCount; c++) {
    const p3d::FloatImage covC = loadFloat(frame("fcpu", 2 * c + 1, "pfm")), covG = loadFloat(frame("fgl", 2 * c + 1, "pfm"));
    const p3d::FloatImage shC = loadFloat(frame("fcpu", 2 * c + 2, "pfm")), shG = loadFloat(frame("fgl", 2 * c + 2, "pfm"));
    ASSERT_EQ(shC.rgb.size(), shG.rgb.size());
    for (int y = 0; y < shC.height; y++)
      for (int x = 0; x < shC.width; x++) {
        if (!insideBoth(covC, covG, x, y, 4)) continue;
        const double e = levelsApart(shC, shG, x, y);
        interior++;
        overHalf += e > 0.5;
        within001 += e <= 0.01;
        worst = std::max(worst, e);
      }
  }
  ASSERT_GT(interior, 0);
  EXPECT_LE(double(overHalf) / double(interior), kFloatOverHalf);
  std::printf("renderers (float targets, 4x): %ld interior pixels in 87 scenes: %.3f %% within 0.01 level, %ld "
              "(%.4f %%) beyond half a level, worst %.2f levels\n",
              interior, 100.0 * double(within001) / double(interior), overHalf,
              100.0 * double(overHalf) / double(interior), worst);
}

// The sketches, each with the pixels more than one level apart it may have per picture, and
// why (see the top of this file).
struct SketchCase {
  const char* exe;    // in bin/
  const char* args;   // --mouse, --frames
  int bound;          // pixels more than one level apart, at 4x and at 1x
  const char* why;
};
const SketchCase kSketches[] = {
    {"ambient", "--mouse 100,80 --frames 2", 2, "interior colours; a rim pixel"},
    {"ambient", "--mouse 350,250 --frames 2", 2, ""},
    {"specular", "--mouse 100,80 --frames 2", 2, ""},
    {"specular", "--mouse 399,150 --frames 2", 8, "detail 200: facets thinner than a pixel at the rim"},
    {"shininess", "--mouse 100,80 --frames 2", 2, ""},
    {"shininess", "--mouse 399,150 --frames 2", 2, ""},
    {"emissive", "--mouse 100,80 --frames 2", 2, ""},
    {"emissive", "--mouse 350,250 --frames 2", 2, ""},
    {"materialProperties", "--mouse 100,80 --frames 2", 4, ""},
    {"all_models", "--mouse 100,80 --frames 2", 4, ""},
    {"fig13_01_shading_vs_shadowing", "--mouse 100,80 --frames 2", 4, "a planar shadow (a projective applyMatrix)"},
    {"fig13_02_04_reflection_vectors", "--mouse 100,80 --frames 2", 16, "line(): strokes"},
    {"fig13_03_phong", "--mouse 100,80 --frames 2", 4, ""},
    {"fig13_04_blinn", "--mouse 100,80 --frames 2", 4, ""},
    {"fig13_05_cook_torrance_metals", "--mouse 100,80 --frames 2", 4, ""},
    {"fig13_06_constant_vs_smooth", "--mouse 100,80 --frames 2", 16, "text labels (2 levels on 5 glyph pixels): the atlas filtered in float"},
    {"fig13_07_08_gouraud_quad", "--mouse 100,80 --frames 2", 16, "text labels: the atlas filtered in float"},
    {"fig13_09_gouraud_vs_phong", "--mouse 100,80 --frames 2", 4, ""},
    {"mixture_grid", "--mouse 200,150 --frames 2", 6000, "coplanar box faces: z-fighting decided by 24-bit depth"},
    {"toroid", "--mouse 200,150 --frames 5", 16, ""},
    {"rotate_push_pop", "--mouse 200,150 --frames 5", 16, "where boxes cut each other: equal depths"},
    {"space_junk", "--mouse 200,150 --frames 5", 16, "where boxes cut each other: equal depths"},
};

TEST(Renderers, SketchesAndExamples) {
  std::printf("renderers: pixels more than one level apart, CPU renderer against GL (llvmpipe)\n");
  std::printf("| sketch | args | 4x | 1x | bound | why |\n|---|---|---|---|---|---|\n");
  int n = 0;
  for (const SketchCase& k : kSketches) {
    int over[2] = {0, 0};
    for (int i = 0; i < 2; i++) {
      const int samples = i == 0 ? 4 : 1;
      const std::string tag = std::string(k.exe) + "-" + std::to_string(n) + "-" + std::to_string(samples);
      const fs::path pc = tempDir() / (tag + "-cpu.png"), pg = tempDir() / (tag + "-gl.png");
      const std::string args = std::string(k.args) + " --samples " + std::to_string(samples);
      const std::string exe = std::string(P3D_BIN_DIR) + "/" + k.exe;
      ASSERT_TRUE(run(exe, "", "--renderer cpu " + args + " --out '" + pc.string() + "'")) << tag;
      ASSERT_TRUE(run(exe, "", "--renderer gl " + args + " --out '" + pg.string() + "'")) << tag;
      const p3d::Image c = load(pc), g = load(pg);
      ASSERT_EQ(c.rgba.size(), g.rgba.size()) << tag;
      for (int y = 0; y < c.height; y++)
        for (int x = 0; x < c.width; x++) over[i] += levelsApart(c, g, x, y) > 1;
      EXPECT_LE(over[i], k.bound) << tag << ": " << over[i] << " pixels more than one level apart (" << k.why << ")";
    }
    std::printf("| %s | %s | %d | %d | %d | %s |\n", k.exe, k.args, over[0], over[1], k.bound, k.why);
    n++;
  }
}

// The frames are written under one temporary directory per process; removed at the end.
class RemoveTempDir : public ::testing::Environment {
 public:
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tempDir(), ec);
  }
};
const auto* const kRemoveTempDir = ::testing::AddGlobalTestEnvironment(new RemoveTempDir);

}  // namespace
