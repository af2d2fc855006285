// test_raycast.cpp - the sphere ray caster (runtime/render/sphere_raycast.cpp) against the
// mesh path it replaces (P3D_FAST=0), which tests/pixels checks against the double-precision
// reference. Every scene is rendered both ways by the same executable:
//  * raycast_scenes: 87 configurations (raycast_configs.h): details 3..200 and uneven ones,
//    flat / Gouraud / Phong shading, all six specular models, five light directions, several
//    sizes and places, perspective and ortho; each as a coverage frame and a shaded frame;
//  * the four chapter sketches at five mouse positions, 4x MSAA and single-sampled.
// What must hold:
//  * inside the silhouette (pixels whose 3x3 neighbourhood is fully covered both ways): every
//    channel within 1 level, but for at most kInteriorOutliers pixels a frame at 2 levels.
//    The two paths compute the same interpolation in a different order of float operations
//    (and the rasteriser from vertices snapped to 1/256 pixel), so a value within a hair of
//    k + 0.5 rounds either way: one 8-bit level is what "within half a level" looks like after
//    rounding. The rare 2: a pixel on a facet edge where the extrapolated colour planes are
//    steep (seen once in the 87 scenes: sphereDetail 15, Blinn). Never more than 2;
//  * the silhouette: per frame, the samples covered one way and not the other are at most
//    kSilhouetteSamples. Both decide coverage with edge functions on vertices snapped to
//    1/256 pixel and the same fill rule, the rasteriser in fixed point, the ray caster in
//    float; they part only on facets seen edge-on at the rim, where a float area cannot tell
//    the sides (0 to 9 samples seen per frame, the 9 at the poles of a sphereDetail(200)
//    sphere, whose 200 cap triangles lie within half a pixel of the pole);
//  * in the chapter's sketches (no coverage frames), pixels more than 1 level apart: at most
//    kSilhouetteSamples (rim pixels where one sample went the other way, or took its colour
//    from such a sliver: extrapolated to the pixel centre, that colour is ill-conditioned);
//  * flat shading is not ray-cast: identical pixels;
//  * the fast path really runs (counters: raycast_spheres) and P3D_FAST=0 turns it off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/png_io.h"
#include "raycast_configs.h"

namespace fs = std::filesystem;

namespace {

constexpr int kSilhouetteSamples = 12;
constexpr int kInteriorOutliers = 2;

fs::path tempDir() {
  static fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "p3d-raycast-XXXXXX").string();
    char* made = mkdtemp(t.data());
    return fs::path(made ? made : t);
  }();
  return dir;
}

// Runs `exe` headless; returns its stdout (the --stats/--counters lines) or "" on failure.
std::string run(const std::string& exe, const std::string& env, const std::string& args) {
  std::string cmd = env + " '" + exe + "' --headless --counters " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return "";
  std::string out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  return pclose(p) == 0 ? out : "";
}

p3d::Image load(const fs::path& path) {
  p3d::Image img;
  std::string err;
  EXPECT_TRUE(p3d::readPng(path.string(), img, err)) << path << ": " << err;
  return img;
}

struct Diff {
  int worstInterior = 0, worstX = -1, worstY = -1, over1 = 0;
  long sampleMismatch = 0;
};

int samplesAt(const p3d::Image& cov, int x, int y) {
  if (x < 0 || y < 0 || x >= cov.width || y >= cov.height) return 0;
  return (cov.rgba[(size_t(y) * size_t(cov.width) + size_t(x)) * 4] * 4 + 127) / 255;
}

p3d::FloatImage loadFloat(const fs::path& path) {
  p3d::FloatImage img;
  std::string err;
  EXPECT_TRUE(p3d::readPfm(path.string(), img, err)) << path << ": " << err;
  return img;
}

int samplesAt(const p3d::FloatImage& cov, int x, int y) {
  if (x < 0 || y < 0 || x >= cov.width || y >= cov.height) return 0;
  return int(std::lround(cov.rgb[(size_t(y) * size_t(cov.width) + size_t(x)) * 3] * 4.0f));
}

// Inside the silhouette both ways: the pixel and its eight neighbours fully covered in both
// coverage frames (8-bit or float; samplesAt reads either).
template <class Img>
bool insideBoth(const Img& a, const Img& b, int x, int y) {
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++)
      if (samplesAt(a, x + dx, y + dy) != 4 || samplesAt(b, x + dx, y + dy) != 4) return false;
  return true;
}

// The largest channel difference of pixel (x, y) of two float frames, in 8-bit levels, each
// value clamped to [0, 1] as a colour buffer clamps it.
double levelsApart(const p3d::FloatImage& a, const p3d::FloatImage& b, int x, int y) {
  const size_t i = (size_t(y) * size_t(a.width) + size_t(x)) * 3;
  double e = 0;
  for (int ch = 0; ch < 3; ch++)
    e = std::max(e, 255.0 * std::fabs(double(std::clamp(a.rgb[i + size_t(ch)], 0.0f, 1.0f)) -
                                      double(std::clamp(b.rgb[i + size_t(ch)], 0.0f, 1.0f))));
  return e;
}

// raycast_scenes' frames, one way ("fast", "mesh", ...), as files named way-NNNN.ext.
bool renderScenes(const char* way, const std::string& env, const char* ext) {
  const int frames = 2 * raycast::kConfigCount;
  return !run(P3D_RAYCAST_SCENES, env, "--frames " + std::to_string(frames) + " --out '" +
                                           (tempDir() / (std::string(way) + "-####." + ext)).string() + "'")
              .empty();
}
fs::path sceneFrame(const char* way, int n, const char* ext) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%04d.%s", way, n, ext);
  return tempDir() / name;
}

// Coverage frames give each pixel's covered samples (value * 4 / 255). Shaded frames are
// compared inside the silhouette: where the pixel and its eight neighbours are fully covered
// both ways (a rim pixel is judged by its coverage: the two programs of one path round the
// last bit of a near-tie sample differently, and the pixel's colour follows its samples).
Diff compare(const p3d::Image& covFast, const p3d::Image& covMesh, const p3d::Image& fast, const p3d::Image& mesh) {
  Diff d;
  for (int y = 0; y < fast.height; y++)
    for (int x = 0; x < fast.width; x++) {
      size_t i = (size_t(y) * size_t(fast.width) + size_t(x)) * 4;
      d.sampleMismatch += std::abs(samplesAt(covFast, x, y) - samplesAt(covMesh, x, y));
      if (!insideBoth(covFast, covMesh, x, y)) continue;
      int pixelWorst = 0;
      for (int c = 0; c < 3; c++) pixelWorst = std::max(pixelWorst, std::abs(int(fast.rgba[i + size_t(c)]) - int(mesh.rgba[i + size_t(c)])));
      if (pixelWorst > d.worstInterior) d.worstInterior = pixelWorst, d.worstX = x, d.worstY = y;
      d.over1 += pixelWorst > 1;
    }
  return d;
}

class Raycast : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ok_ = renderScenes("fast", "P3D_FAST=1", "png") && renderScenes("mesh", "P3D_FAST=0", "png") &&
          renderScenes("cpu", "P3D_FAST=cpu", "png");
  }
  static fs::path frame(const char* way, int n) { return sceneFrame(way, n, "png"); }
  static bool ok_;
};
bool Raycast::ok_ = true;

TEST_F(Raycast, ScenesMatchTheMeshPath) {
  ASSERT_TRUE(ok_) << "raycast_scenes did not run";
  int compared = 0, worstSamples = 0, worstLevels = 0, outliers = 0;
  for (int c = 0; c < raycast::kConfigCount; c++) {
    const raycast::Config k = raycast::config(c);
    p3d::Image covF = load(frame("fast", 2 * c + 1)), covM = load(frame("mesh", 2 * c + 1));
    p3d::Image f = load(frame("fast", 2 * c + 2)), m = load(frame("mesh", 2 * c + 2));
    ASSERT_EQ(f.rgba.size(), m.rgba.size());
    Diff d = compare(covF, covM, f, m);
    worstSamples = std::max(worstSamples, int(d.sampleMismatch));
    worstLevels = std::max(worstLevels, d.worstInterior);
    outliers += d.over1;
    EXPECT_LE(d.worstInterior, 2) << raycast::describe(k) << ": interior pixel (" << d.worstX << "," << d.worstY
                                  << ") differs by " << d.worstInterior << " levels";
    EXPECT_LE(d.over1, kInteriorOutliers) << raycast::describe(k) << ": " << d.over1
                                          << " interior pixels differ by more than 1 level";
    EXPECT_LE(d.sampleMismatch, kSilhouetteSamples) << raycast::describe(k) << ": " << d.sampleMismatch
                                                    << " samples covered one way only";
    if (k.method == 0) {
      EXPECT_TRUE(f.rgba == m.rgba) << raycast::describe(k) << ": flat shading must not be ray-cast";
    }
    compared++;
  }
  EXPECT_EQ(compared, raycast::kConfigCount);
  std::printf("raycast: %d scenes; worst frame: %d silhouette samples covered one way only; worst interior pixel %d "
              "levels; %d interior pixels over 1 level in all\n",
              compared, worstSamples, worstLevels, outliers);
}

// CPU frames (render/cpu_raster.h, P3D_FAST=cpu: background() and spheres rasterised on the
// CPU) against the mesh path. The same vertex numbers (the mesh path's vertex shader), the
// rasteriser's rules in integer arithmetic: the silhouette is the mesh path's sample for
// sample, and every interior pixel within one 8-bit level (the interpolation's float
// operations in another order: a value within a hair of k + 0.5 rounds either way). On the
// rim a sample may sit on a facet seen edge-on, whose colour plane extrapolated to the
// pixel centre is ill-conditioned (float noise in the mesh path itself): 2 such pixels in
// the 87 scenes (6 and 18 levels, sphere 140 seen from below). Scenes the CPU does not take
// (flat and Phong shading) go through the mesh path unchanged.
constexpr int kCpuRimOutliers = 2;
TEST_F(Raycast, CpuFramesMatchTheMeshPath) {
  ASSERT_TRUE(ok_) << "raycast_scenes did not run";
  long samples = 0, over1 = 0, pixels = 0, differing = 0;
  for (int c = 0; c < raycast::kConfigCount; c++) {
    const raycast::Config k = raycast::config(c);
    p3d::Image covC = load(frame("cpu", 2 * c + 1)), covM = load(frame("mesh", 2 * c + 1));
    p3d::Image f = load(frame("cpu", 2 * c + 2)), m = load(frame("mesh", 2 * c + 2));
    ASSERT_EQ(f.rgba.size(), m.rgba.size());
    ASSERT_EQ(covC.rgba.size(), covM.rgba.size());
    long frameSamples = 0;
    for (int y = 0; y < f.height; y++)
      for (int x = 0; x < f.width; x++) frameSamples += std::abs(samplesAt(covC, x, y) - samplesAt(covM, x, y));
    int worst = 0, frameOver1 = 0;
    for (int y = 0; y < f.height; y++)
      for (int x = 0; x < f.width; x++) {
        const size_t i = (size_t(y) * size_t(f.width) + size_t(x)) * 4;
        int e = 0;
        for (int ch = 0; ch < 3; ch++) e = std::max(e, std::abs(int(f.rgba[i + size_t(ch)]) - int(m.rgba[i + size_t(ch)])));
        if (insideBoth(covC, covM, x, y)) worst = std::max(worst, e);
        frameOver1 += e > 1;
        differing += e > 0;
      }
    pixels += long(f.rgba.size() / 4);
    samples += frameSamples;
    over1 += frameOver1;
    EXPECT_EQ(frameSamples, 0) << raycast::describe(k) << ": " << frameSamples << " samples covered one way only";
    EXPECT_LE(worst, 1) << raycast::describe(k) << ": an interior pixel differs by " << worst << " levels";
    EXPECT_LE(frameOver1, kCpuRimOutliers) << raycast::describe(k) << ": " << frameOver1
                                           << " pixels differ by more than 1 level";
    if (k.method != 1) {
      EXPECT_TRUE(f.rgba == m.rgba) << raycast::describe(k) << ": not a CPU frame, so the mesh path's pixels";
    }
  }
  std::printf("cpu frames: %d scenes: %ld silhouette samples covered one way only, %ld of %ld pixels differ, %ld "
              "by more than 1 level (rim)\n",
              raycast::kConfigCount, samples, differing, pixels, over1);
}

// The same scenes with float colour buffers (P3D_FLOAT_TARGETS=1, read back as PFM): the
// colours before they are rounded to 8 bits, so "within half a level" is measured as the
// issue states it rather than through rounding. The fill shaders clamp each sample as an
// 8-bit buffer would (the ray caster clamps each sample too). What holds (measured over the
// 87 scenes, README "Speed"): 99.5 % of the 1.8 million interior pixels within a hundredth
// of a level, all but 77 within half a level, none beyond 1.7. The 77 sit on the facet
// corners inside highlights (seven scenes; 39 in the worst frame): a sample within a pixel
// of a corner may lie in a facet that is not the centre's facet nor one across its edges,
// and the cheap variant then takes the neighbour across the edge it lies most beyond, whose
// colour plane differs there where the highlight bends sharply over a facet. Requiring the
// exact variant for every sharp highlight removes all but 5 (worst 0.9 levels) and makes
// `shininess` 1.6 to 1.7 times slower (README). Bounds: 48 a frame, 99.99 % in all, 2 levels.
constexpr int kFloatOverHalf = 48;

TEST(RaycastFloat, InteriorWithinHalfALevelBeforeRounding) {
  ASSERT_TRUE(renderScenes("ffast", "P3D_FLOAT_TARGETS=1 P3D_FAST=1", "pfm") &&
              renderScenes("fmesh", "P3D_FLOAT_TARGETS=1 P3D_FAST=0", "pfm"))
      << "raycast_scenes did not run with float targets";
  auto frame = [](const char* way, int n) { return sceneFrame(way, n, "pfm"); };
  long interior = 0, within001 = 0, within01 = 0, withinHalf = 0, overHalf = 0;
  double worst = 0;
  int worstFrame = 0;
  for (int c = 0; c < raycast::kConfigCount; c++) {
    const raycast::Config k = raycast::config(c);
    p3d::FloatImage covF = loadFloat(frame("ffast", 2 * c + 1)), covM = loadFloat(frame("fmesh", 2 * c + 1));
    p3d::FloatImage f = loadFloat(frame("ffast", 2 * c + 2)), m = loadFloat(frame("fmesh", 2 * c + 2));
    ASSERT_EQ(f.rgb.size(), m.rgb.size());
    ASSERT_EQ(f.rgb.size(), covF.rgb.size());
    int frameOver = 0;
    double frameWorst = 0;
    for (int y = 0; y < f.height; y++)
      for (int x = 0; x < f.width; x++) {
        if (!insideBoth(covF, covM, x, y)) continue;
        const double e = levelsApart(f, m, x, y);
        interior++;
        within001 += e <= 0.01;
        within01 += e <= 0.1;
        withinHalf += e <= 0.5;
        frameOver += e > 0.5;
        frameWorst = std::max(frameWorst, e);
      }
    EXPECT_LE(frameWorst, 2.0) << raycast::describe(k) << ": an interior pixel differs by " << frameWorst << " levels";
    EXPECT_LE(frameOver, kFloatOverHalf) << raycast::describe(k) << ": " << frameOver
                                         << " interior pixels differ by more than half a level";
    overHalf += frameOver;
    if (frameWorst > worst) worst = frameWorst, worstFrame = c;
  }
  ASSERT_GT(interior, 0);
  // Nearly all of them: the approximation is a few pixels at facet corners, not a drift.
  EXPECT_GE(double(withinHalf) / double(interior), 0.9999);
  std::printf("raycast (float targets): %ld interior pixels in %d scenes: %.3f %% within 0.01 level, %.3f %% within "
              "0.1, %.4f %% within 0.5; %ld beyond half a level, worst %.2f levels (%s)\n",
              interior, raycast::kConfigCount, 100.0 * double(within001) / double(interior),
              100.0 * double(within01) / double(interior), 100.0 * double(withinHalf) / double(interior), overHalf,
              worst, raycast::describe(raycast::config(worstFrame)).c_str());
}

// CPU frames in float (P3D_FLOAT_TARGETS=1): the colours before rounding, every interior pixel
// (as above) within half a level.
TEST(RaycastFloat, CpuFramesWithinHalfALevelBeforeRounding) {
  ASSERT_TRUE(renderScenes("fcpu", "P3D_FLOAT_TARGETS=1 P3D_FAST=cpu", "pfm") &&
              renderScenes("fmesh2", "P3D_FLOAT_TARGETS=1 P3D_FAST=0", "pfm"))
      << "raycast_scenes did not run with float targets";
  auto frame = [](const char* way, int n) { return sceneFrame(way, n, "pfm"); };
  long covered = 0, overHalf = 0, within001 = 0;
  double worst = 0;
  for (int c = 0; c < raycast::kConfigCount; c++) {
    const raycast::Config k = raycast::config(c);
    p3d::FloatImage covC = loadFloat(frame("fcpu", 2 * c + 1)), covM = loadFloat(frame("fmesh2", 2 * c + 1));
    p3d::FloatImage f = loadFloat(frame("fcpu", 2 * c + 2)), m = loadFloat(frame("fmesh2", 2 * c + 2));
    ASSERT_EQ(f.rgb.size(), m.rgb.size());
    double frameWorst = 0;
    for (int y = 0; y < f.height; y++)
      for (int x = 0; x < f.width; x++) {
        if (!insideBoth(covC, covM, x, y)) continue;
        const double e = levelsApart(f, m, x, y);
        covered++;
        overHalf += e > 0.5;
        within001 += e <= 0.01;
        frameWorst = std::max(frameWorst, e);
      }
    EXPECT_LE(frameWorst, 0.5) << raycast::describe(k) << ": a covered pixel differs by " << frameWorst << " levels";
    worst = std::max(worst, frameWorst);
  }
  ASSERT_GT(covered, 0);
  std::printf("cpu frames (float targets): %ld interior pixels in %d scenes, %.4f %% within 0.01 level, %ld beyond "
              "half a level, worst %.4f levels\n",
              covered, raycast::kConfigCount, 100.0 * double(within001) / double(covered), overHalf, worst);
}

// The C++ vertex pass (render/cpu_vertex.h: what CPU frames use, so that they need no GL
// context) against the GL shader's own pass (P3D_VERTEX_PASS=gl: p3d_light.vert run by
// llvmpipe, read back by transform feedback), CPU frames both ways, over the 87 scenes in
// float. The window positions are the same bits (the same float operations in the same
// order), so every coverage frame is identical sample for sample; the colours agree to float
// rounding (pow, exp and acos are llvmpipe's approximations in GL, libm's in C++): measured
// worst 0.03 levels, bound 0.1.
TEST(RaycastFloat, CpuVertexPassIsTheShaders) {
  ASSERT_TRUE(renderScenes("vgl", "P3D_FLOAT_TARGETS=1 P3D_FAST=cpu P3D_VERTEX_PASS=gl", "pfm") &&
              renderScenes("vcpu", "P3D_FLOAT_TARGETS=1 P3D_FAST=cpu", "pfm"))
      << "raycast_scenes did not run with float targets";
  auto frame = [](const char* way, int n) { return sceneFrame(way, n, "pfm"); };
  double worst = 0;
  long differing = 0, pixels = 0;
  for (int c = 0; c < raycast::kConfigCount; c++) {
    const raycast::Config k = raycast::config(c);
    p3d::FloatImage covG = loadFloat(frame("vgl", 2 * c + 1)), covC = loadFloat(frame("vcpu", 2 * c + 1));
    p3d::FloatImage g = loadFloat(frame("vgl", 2 * c + 2)), f = loadFloat(frame("vcpu", 2 * c + 2));
    ASSERT_EQ(g.rgb.size(), f.rgb.size());
    ASSERT_FALSE(g.rgb.empty());
    EXPECT_TRUE(covG.rgb == covC.rgb) << raycast::describe(k) << ": the coverage differs, so a window position does";
    double frameWorst = 0;
    for (int y = 0; y < g.height; y++)
      for (int x = 0; x < g.width; x++) {
        const double e = levelsApart(g, f, x, y);
        frameWorst = std::max(frameWorst, e);
        differing += e > 0;
      }
    pixels += long(g.width) * g.height;
    EXPECT_LE(frameWorst, 0.1) << raycast::describe(k) << ": a pixel differs by " << frameWorst << " levels";
    worst = std::max(worst, frameWorst);
  }
  std::printf("cpu vertex pass against GL's: %d scenes, coverage identical; %ld of %ld pixels differ at all, worst "
              "%.4f levels\n",
              raycast::kConfigCount, differing, pixels, worst);
}

struct Sketch {
  const char* path;
  const char* name;
};

// The chapter's sketches at five mouse positions, 4x MSAA and single-sampled: `env` (a fast
// path, whose counter `counter` must show every sphere) against P3D_FAST=0. No coverage
// frames here: pixels more than 1 level apart are counted, at most `bound` a frame
// (silhouette pixels where one sample went the other way, or took its colour from a facet
// seen edge-on). Returns the worst frame's count.
int compareSketches(const char* env, const char* counter, int bound) {
  const Sketch sketches[] = {{P3D_BIN_DIR "/ambient", "ambient"},
                             {P3D_BIN_DIR "/specular", "specular"},
                             {P3D_BIN_DIR "/shininess", "shininess"},
                             {P3D_BIN_DIR "/emissive", "emissive"},
                             {P3D_SINGLE_SAMPLE_DIR "/ambient", "ambient-1x"},
                             {P3D_SINGLE_SAMPLE_DIR "/specular", "specular-1x"},
                             {P3D_SINGLE_SAMPLE_DIR "/shininess", "shininess-1x"},
                             {P3D_SINGLE_SAMPLE_DIR "/emissive", "emissive-1x"}};
  const char* mice[] = {"0,0", "100,75", "200,150", "333,250", "399,299"};
  int worstFar = 0;
  for (const Sketch& s : sketches)
    for (const char* mouse : mice) {
      std::string tag = std::string(s.name) + "-" + mouse + "-" + counter;
      fs::path pf = tempDir() / (tag + "-fast.png"), pm = tempDir() / (tag + "-mesh.png");
      std::string args = std::string("--frames 2 --mouse ") + mouse + " --out '";
      std::string of = run(s.path, env, args + pf.string() + "'");
      std::string om = run(s.path, "P3D_FAST=0", args + pm.string() + "'");
      EXPECT_FALSE(of.empty() || om.empty()) << tag << " did not run";
      if (of.empty() || om.empty()) continue;
      // The fast path is in use (every sphere) and P3D_FAST=0 is the mesh path.
      const std::string spheres = std::string(s.name).rfind("specular", 0) == 0 ? "2" : "1";
      EXPECT_NE(of.find(std::string(" ") + counter + "=" + spheres + " "), std::string::npos) << tag << ": " << of;
      EXPECT_NE(om.find(" raycast_spheres=0 cpu_spheres=0 "), std::string::npos) << tag << ": " << om;
      p3d::Image f = load(pf), m = load(pm);
      EXPECT_EQ(f.rgba.size(), m.rgba.size());
      if (f.rgba.size() != m.rgba.size()) continue;
      int far = 0;
      for (size_t i = 0; i < f.rgba.size(); i += 4) {
        int e = 0;
        for (int c = 0; c < 3; c++) e = std::max(e, std::abs(int(f.rgba[i + size_t(c)]) - int(m.rgba[i + size_t(c)])));
        far += e > 1;
      }
      EXPECT_LE(far, bound) << tag << ": " << far << " pixels differ by more than 1 level";
      worstFar = std::max(worstFar, far);
    }
  return worstFar;
}

TEST(RaycastSketches, ChapterSketchesMatchTheMeshPath) {
  const int worst = compareSketches("P3D_FAST=1", "raycast_spheres", kSilhouetteSamples);
  std::printf("raycast: chapter sketches, 8 builds x 5 mouse positions; worst frame: %d pixels more than 1 level apart\n",
              worst);
}

TEST(RaycastSketches, CpuFramesOfTheChapterSketchesMatchTheMeshPath) {
  const int worst = compareSketches("P3D_FAST=cpu", "cpu_spheres", kCpuRimOutliers);
  std::printf("cpu frames: chapter sketches, 8 builds x 5 mouse positions; worst frame: %d pixels more than 1 level "
              "apart\n",
              worst);
}

// Frames that start on the CPU and must leave it (cpu_frames.cpp, one kind a frame): a frame
// without background() over a CPU picture (copied into GL's buffer), a box, text, overlapping
// spheres, more meshes than a frame may hold, Phong shading and a stroke all switch the frame
// to GL, which draws it all again: the mesh path's pixels exactly. The CPU frames (a sphere;
// twelve apart) are within a level of it, and the counters show who drew.
TEST(CpuFrames, FramesThatLeaveTheCpuAreTheMeshPaths) {
  constexpr int kKinds = 9;
  const std::string args = "--frames " + std::to_string(kKinds) + " --out '";
  ASSERT_FALSE(run(P3D_CPU_FRAMES, "P3D_FAST=cpu", args + (tempDir() / "kinds-cpu-####.png").string() + "'").empty());
  ASSERT_FALSE(run(P3D_CPU_FRAMES, "P3D_FAST=0", args + (tempDir() / "kinds-mesh-####.png").string() + "'").empty());
  for (int kind = 1; kind <= kKinds; kind++) {
    p3d::Image c = load(sceneFrame("kinds-cpu", kind, "png")), m = load(sceneFrame("kinds-mesh", kind, "png"));
    ASSERT_EQ(c.rgba.size(), m.rgba.size());
    const bool onCpu = kind == 6 || kind == 9;
    if (!onCpu) {
      EXPECT_TRUE(c.rgba == m.rgba) << "frame kind " << kind << ": left the CPU, so the mesh path's pixels";
      continue;
    }
    int far = 0;
    for (size_t i = 0; i < c.rgba.size(); i += 4) {
      int e = 0;
      for (int ch = 0; ch < 3; ch++) e = std::max(e, std::abs(int(c.rgba[i + size_t(ch)]) - int(m.rgba[i + size_t(ch)])));
      far += e > 1;
    }
    EXPECT_LE(far, kCpuRimOutliers) << "frame kind " << kind << ": " << far << " pixels differ by more than 1 level";
  }
  // Who drew the last frame of a run: kind 2 went to GL (the box), 6 and 9 stayed on the CPU.
  auto counters = [](int frames) { return run(P3D_CPU_FRAMES, "P3D_FAST=cpu", "--frames " + std::to_string(frames)); };
  EXPECT_NE(counters(2).find(" raycast_spheres=0 cpu_spheres=0 "), std::string::npos);
  EXPECT_NE(counters(6).find(" cpu_spheres=1 "), std::string::npos);
  const std::string nine = counters(9);
  EXPECT_NE(nine.find(" triangles=0 draw_calls=12 raycast_spheres=0 cpu_spheres=12 "), std::string::npos) << nine;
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
