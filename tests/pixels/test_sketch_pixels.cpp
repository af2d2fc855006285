// test_sketch_pixels.cpp - the chapter sketches, run headless, against the independent
// double-precision reference in tests/reference (written from the P3D spec, no runtime code).
//
// For every case the sketch executable is run with --headless --frames N --mouse X,Y
// [--events FILE] --out FILE.png, and the same frame is described to the reference by
// re-expressing the sketch's draw() (and keyPressed()) in terms of a p3dref::Scene.
//
// Set P3D_PIXELS_KEEP=<dir> to keep, per case, the sketch's PNG, the reference's PNG and an
// amplified difference image (|run - ref| * 32) in <dir>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "chapter_scenes.h"
#include "p3d_reference.h"
#include "pixel_harness.h"

namespace fs = std::filesystem;
using p3dref::Scene;
using namespace p3dpixels;

namespace {

// ---- tolerances ------------------------------------------------------------------------------
//
// Measured first (the per-case lines printed by every test; the numbers are in the report),
// then set with a small margin. Two ways of running each case:
//
// 1. Single-sampled (the sketch built with noSmooth(), see single_sample_sketch.cpp). The GPU
//    then samples each pixel once at its centre, like the reference, and the only differences
//    left are float32 (llvmpipe) against double: vertex lighting, pow(N.H, 500), perspective
//    interpolation. They are ~1e-5 of one 8-bit step typically, so they can only flip the
//    rounding of a value that sits within that distance of a .5: never more than 1 level.
//    Measured: max 1, mean <= 0.0001, coverage differs by <= 2 pixels (centres lying on an edge
//    within float error). Tolerances: max 1 (no margin possible: 2 would be a real error),
//    mean 0.002, coverage 1% of the silhouette pixel count (~9 pixels for r = 100).
//
// 2. The sketches as they are (smooth level 1 = 2x MSAA requested; llvmpipe gives 4x, see
//    `--counters`). MSAA shades once per pixel and triangle (at the pixel centre on llvmpipe)
//    and writes that colour to the samples the triangle covers. So:
//    * a pixel whose square lies inside ONE triangle ("flat", Pixel::triangles == 1) gets the
//      centre value, as in 1x: measured max 1 (float rounding); tolerance 1;
//    * a pixel crossed by internal triangle edges is a coverage-weighted mix of several
//      triangles' colour planes. Where the slope changes sharply from one triangle to the next
//      (the limb's skinny triangles, sphereDetail 3-4, a shininess-500 highlight) that mix is
//      far from the centre value of the one triangle the reference picks: measured up to 12
//      levels at detail 4, 3 elsewhere. Those pixels are checked against the reference's
//      per-pixel range [lo, hi] (every overlapping front triangle's colour over the pixel
//      square), which bounds any such mix: measured at most 0.45 outside it (rounding);
//      tolerance 1;
//    * mean |diff| against the centre value, all interior pixels: measured <= 0.0150;
//      tolerance 0.03 (2x).
//    Coverage: a pixel is non-background when ANY sample is covered and the reference counts
//    centres; the centre lies inside the samples' convex hull, so MSAA only adds pixels along
//    the silhouette, about (mean max-projection of the sample offsets on the edge normal) x
//    circumference = 0.36 x circumference for the standard 4x pattern. Measured: +217 .. +304
//    pixels = 0.25 .. 0.31 of the reference's silhouette pixel count (its covered, non-interior
//    pixels). Tolerance: from -1% to +40% of that count.
struct Tolerance {
  const char* label;
  bool envelope;  // multisampled: max error on single-triangle pixels, range check elsewhere
  double maxErr, meanErr;
  double coverageLow, coverageHigh;  // allowed (run - ref) coverage, x silhouette pixels
};
constexpr Tolerance kSingleSample{"1x", false, 1, 0.002, -0.01, 0.01};
constexpr Tolerance kMultisample{"msaa", true, 1, 0.03, -0.01, 0.40};
// 3. The sketches as they are (2x, Processing's default, the CPU renderer's) against the
//    reference drawn at the same standard 2x pattern (p3dref::Scene::samples): every interior
//    pixel, edges between triangles included, is the mean of its two samples' triangle
//    colours at the pixel centre in both, so the bound is one level everywhere inside the
//    silhouette. Measured: max 1 in every case but one pixel of shininess 500 (2 levels: on a
//    facet edge inside the tight highlight, where the two facets' colour planes, extrapolated
//    to the pixel centre in float32, differ by ~28 levels over the pixel); so at most 2 pixels
//    a case may be 2 levels off. Coverage is counted the same way (any sample): within 1% of
//    the silhouette (measured: 4 pixels at most).
constexpr Tolerance kDefault2x{"2x", false, 1, 0.01, -0.01, 0.01};
constexpr long kDefault2xOverOne = 2;  // interior pixels 2 levels off, per case (never more)

const auto* const kTempEnv = ::testing::AddGlobalTestEnvironment(new TempDir("p3d-pixels-"));

// ---- running a sketch ---------------------------------------------------------------------

bool runSketch(const std::string& binDir, const SketchRun& r, const std::string& tag, p3d::Image& img,
               std::string& error) {
  std::string events;
  for (const auto& [frame, key] : r.keys) events += std::to_string(frame) + " key " + key + "\n";
  return p3dpixels::runSketch((fs::path(binDir) / r.sketch).string(),
                              "--frames " + std::to_string(r.frames) + " --mouse " +
                                  std::to_string(r.mouseX) + "," + std::to_string(r.mouseY) + r.extraArgs,
                              events, tag, img, error);
}

// ---- comparison ---------------------------------------------------------------------------
struct Stats {
  double maxErr = 0, meanErr = 0;  // interior pixels against the reference's centre value
  long compared = 0;               // interior pixels compared
  long overOne = 0;                // ... of which more than one level off
  long flat = 0;                   // ... of which lie inside a single triangle
  double flatMaxErr = 0;           // max error on those
  double outsideEnvelope = 0;      // max distance outside [lo, hi] on the other interior pixels
  long refCovered = 0, runCovered = 0;
  long backgroundChecked = 0, backgroundWrong = 0;
  double perimeter = 0;            // reference silhouette pixels (covered, not interior)
};

// How far the sketch's channel value v lies outside the reference's MSAA range [lo, hi].
double outside(const p3dref::Pixel& p, int k, double v) {
  return std::max({0.0, p.lo[k] - v, v - p.hi[k]});
}

Stats compare(const p3d::Image& run, const p3dref::Image& ref, int background) {
  Stats st;
  double sum = 0;
  const int W = ref.width, H = ref.height;
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      const p3dref::Pixel& p = ref.at(x, y);
      const uint8_t* q = &run.rgba[(size_t(y) * W + x) * 4];
      const bool refLooksLikeBackground =
          p.rgb[0] == background && p.rgb[1] == background && p.rgb[2] == background;
      if (p.covered && !refLooksLikeBackground) st.refCovered++;
      if (!isBackground(run, x, y, background)) st.runCovered++;
      if (p.covered && !p.interior) st.perimeter++;
      if (p.interior) {
        const bool flat = p.triangles == 1;
        double pixelErr = 0;
        for (int k = 0; k < 3; k++) {
          double e = std::abs(double(q[k]) - p.rgb[k]);
          pixelErr = std::max(pixelErr, e);
          st.maxErr = std::max(st.maxErr, e);
          if (flat) st.flatMaxErr = std::max(st.flatMaxErr, e);
          else st.outsideEnvelope = std::max(st.outsideEnvelope, outside(p, k, q[k]));
          sum += e;
        }
        st.compared++;
        st.flat += flat;
        st.overOne += pixelErr > 1;
      }
      // Background "far from the spheres": no covered reference pixel within 2 pixels.
      bool far = true;
      for (int dy = -2; dy <= 2 && far; dy++)
        for (int dx = -2; dx <= 2 && far; dx++) {
          int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < W && ny < H && ref.at(nx, ny).covered) far = false;
        }
      if (far) {
        st.backgroundChecked++;
        if (!isBackground(run, x, y, background)) st.backgroundWrong++;
      }
    }
  }
  st.meanErr = st.compared ? sum / (3.0 * st.compared) : 0;
  return st;
}

// The interior pixels with the largest error against the centre value, for diagnosis.
std::string worstPixels(const p3d::Image& run, const p3dref::Image& ref, int count) {
  return p3dpixels::worstPixels(
      run, ref, count, &p3dref::Pixel::rgb,
      [](int x, int y, const uint8_t* q, const p3dref::Pixel& p) {
        char line[300];
        std::snprintf(line, sizeof line,
                      "  (%d,%d) run %d,%d,%d ref %.2f,%.2f,%.2f range [%.1f..%.1f, %.1f..%.1f, "
                      "%.1f..%.1f] over %d triangles\n",
                      x, y, q[0], q[1], q[2], p.exact[0], p.exact[1], p.exact[2], p.lo[0], p.hi[0],
                      p.lo[1], p.hi[1], p.lo[2], p.hi[2], p.triangles);
        return std::string(line);
      });
}

// ---- the cases ------------------------------------------------------------------------------
struct Case {
  std::string name;
  SketchRun run;
};

// gtest prints a parameter in failure messages and ctest names: show the case name, not bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> cases() {
  return {
      // ambient: light direction from the mouse; keys 'l' (falls through to 'a') and 'a'.
      {"ambient_mouse_200_150", at("ambient", 200, 150)},  // light straight along -z
      {"ambient_mouse_0_0", at("ambient", 0, 0)},
      {"ambient_mouse_400_300", at("ambient", 400, 300)},
      {"ambient_mouse_100_250", at("ambient", 100, 250)},
      {"ambient_key_l", at("ambient", 200, 150, 1, {{1, "l"}})},  // no ambient light, fill(128)
      {"ambient_key_l_then_a", at("ambient", 120, 80, 1, {{1, "l"}, {1, "a"}})},  // ambient(0,128,0)
      {"ambient_key_a", at("ambient", 300, 100, 1, {{1, "a"}})},  // fill(128); ambient follows it
      {"ambient_key_a_frame2", at("ambient", 300, 100, 2, {{2, "a"}})},  // ambient() already called
      // specular: sphereDetail(int(map(mouseX, 0, 400, 3, 200))).
      {"specular_detail_3", at("specular", 0, 150)},
      {"specular_detail_4", at("specular", 3, 150)},    // int(4.48)
      {"specular_detail_25", at("specular", 45, 150)},  // int(25.16); rings 15, 20 drift (P3D's 0.5-degree table)
      {"specular_detail_52", at("specular", 100, 150)},
      {"specular_detail_101", at("specular", 200, 150)},
      {"specular_detail_200", at("specular", 400, 150)},
      // shininess: map(mouseX, 0, 400, 1, 500).
      {"shininess_1", at("shininess", 0, 150)},
      {"shininess_63", at("shininess", 50, 150)},
      {"shininess_250", at("shininess", 200, 150)},
      {"shininess_500", at("shininess", 400, 150)},
      // emissive: green = map(mouseX, 0, 400, 0, 255), truncated by colorCalc; 'e' turns it off.
      {"emissive_0", at("emissive", 0, 150)},
      {"emissive_78", at("emissive", 123, 150)},   // 78.41 -> 78
      {"emissive_127", at("emissive", 200, 150)},  // 127.5 -> 127
      {"emissive_255", at("emissive", 400, 150)},
      {"emissive_key_e", at("emissive", 400, 150, 1, {{1, "e"}})},
  };
}

void checkCase(const Case& c, const std::string& binDir, const Tolerance& tol, int refSamples = 1,
               const std::string& extraArgs = "") {
  p3d::Image run;
  std::string error;
  const std::string tag = c.name + "-" + tol.label;
  SketchRun r = c.run;
  r.extraArgs = extraArgs;
  ASSERT_TRUE(runSketch(binDir, r, tag, run, error)) << error;
  Scene scene = sceneFor(c.run);
  scene.samples = refSamples;
  const p3dref::Image ref = p3dref::render(scene);
  ASSERT_EQ(run.width, ref.width);
  ASSERT_EQ(run.height, ref.height);
  keepImages(tag, run, ref);

  const Stats st = compare(run, ref, int(scene.background));
  const long coverageDiff = st.runCovered - st.refCovered;
  std::printf("[pixels] %-4s %-22s max %2.0f mean %.4f over %5ld interior px (flat %5ld: max %.0f;"
              " others: %.2f outside range) | coverage %+4ld = %+.3f x %ld silhouette px | "
              "background %ld/%ld exact\n",
              tol.label, c.name.c_str(), st.maxErr, st.meanErr, st.compared, st.flat,
              st.flatMaxErr, st.outsideEnvelope, coverageDiff, coverageDiff / st.perimeter,
              long(st.perimeter), st.backgroundChecked - st.backgroundWrong, st.backgroundChecked);
  const double maxErr = tol.envelope ? st.flatMaxErr : st.maxErr;
  if (std::getenv("P3D_PIXELS_VERBOSE") || maxErr > tol.maxErr || st.outsideEnvelope > tol.maxErr)
    std::printf("%s", worstPixels(run, ref, 8).c_str());
  EXPECT_GT(st.compared, 10000);
  if (&tol == &kDefault2x) {  // one level, but for a pixel or two on a facet edge in a sharp highlight
    EXPECT_LE(maxErr, tol.maxErr + 1) << "interior";
    EXPECT_LE(st.overOne, kDefault2xOverOne) << "interior pixels more than one level off";
  } else {
    EXPECT_LE(maxErr, tol.maxErr) << (tol.envelope ? "single-triangle interior pixels" : "interior");
  }
  if (tol.envelope) {
    EXPECT_LE(st.outsideEnvelope, tol.maxErr) << "interior pixels crossed by triangle edges";
  }
  EXPECT_LE(st.meanErr, tol.meanErr);
  EXPECT_GE(double(coverageDiff), tol.coverageLow * st.perimeter);
  EXPECT_LE(double(coverageDiff), tol.coverageHigh * st.perimeter);
  EXPECT_GT(st.backgroundChecked, 50000);
  EXPECT_EQ(st.backgroundWrong, 0);
}

auto caseName = [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; };

// The real chapter sketches (2x MSAA requested, as in Processing).
class SketchPixels : public ::testing::TestWithParam<Case> {};
TEST_P(SketchPixels, MatchesReference) { checkCase(GetParam(), P3D_BIN_DIR, kMultisample); }
INSTANTIATE_TEST_SUITE_P(Chapter, SketchPixels, ::testing::ValuesIn(cases()), caseName);

// The same sketches at 2x (the default) against the reference at the same 2x pattern.
class Default2xPixels : public ::testing::TestWithParam<Case> {};
TEST_P(Default2xPixels, MatchesReferenceAt2x) { checkCase(GetParam(), P3D_BIN_DIR, kDefault2x, 2, " --samples 2"); }
INSTANTIATE_TEST_SUITE_P(Chapter, Default2xPixels, ::testing::ValuesIn(cases()), caseName);

// The same sketches single-sampled: a much tighter check of lighting, mesh and raster.
class SingleSamplePixels : public ::testing::TestWithParam<Case> {};
TEST_P(SingleSamplePixels, MatchesReference) {
  checkCase(GetParam(), P3D_SINGLE_SAMPLE_DIR, kSingleSample);
}
INSTANTIATE_TEST_SUITE_P(Chapter, SingleSamplePixels, ::testing::ValuesIn(cases()), caseName);

// ---- the comparison can fail: references with a deliberately wrong term ----------------------
// Each must differ from the sketch's real (multisampled) output by far more than the looser
// (multisampled) tolerances above.
void expectWrongReferenceFails(const SketchRun& r, const Scene& wrongScene, const p3dref::Variant& v,
                               const std::string& tag) {
  p3d::Image run;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_BIN_DIR, r, tag, run, error)) << error;
  const Stats st = compare(run, p3dref::render(wrongScene, v), int(wrongScene.background));
  std::printf("[pixels] msaa %-22s max %2.0f mean %.4f over %5ld interior px (flat: max %.0f; "
              "others: %.2f outside range) - wrong reference, must fail\n",
              tag.c_str(), st.maxErr, st.meanErr, st.compared, st.flatMaxErr, st.outsideEnvelope);
  // The per-pixel checks of a multisampled case (single-triangle pixels, the range elsewhere)
  // must fail by at least 5x their tolerance, and the mean bound must fail too.
  EXPECT_GT(std::max(st.flatMaxErr, st.outsideEnvelope), 5 * kMultisample.maxErr);
  EXPECT_GT(st.meanErr, kMultisample.meanErr);
}

// The real Blinn-Phong term has no N.L > 0 gate; with shininess 1 the highlight spreads over the
// side facing away from the light, so a gated reference is far off there.
TEST(SketchPixelsMustFail, SpecularWithNdotLGate) {
  const SketchRun r = at("shininess", 0, 150);
  p3dref::Variant gated;
  gated.specularNdotLGate = true;
  expectWrongReferenceFails(r, shininessScene(r), gated, "wrong_ndotl_gate");
}

// After 'a', fill(128) also sets the ambient colour (ambient() was never called): a reference
// whose ambient stays at the default 255 is wrong by ~64 levels in red and green.
TEST(SketchPixelsMustFail, AmbientNotFollowingFill) {
  const SketchRun r = at("ambient", 300, 100, 1, {{1, "a"}});
  Scene wrong = ambientScene(r);
  wrong.spheres[0].material.ambient = p3dref::gray8(255);
  expectWrongReferenceFails(r, wrong, {}, "wrong_ambient_fill");
}

// Once ambient() has been called, fill() no longer sets the ambient colour (P3D): a
// reference that lets it follow fill again after 'a' in frame 2 is wrong in red.
TEST(SketchPixelsMustFail, AmbientFlagNotPermanent) {
  const SketchRun r = at("ambient", 300, 100, 2, {{2, "a"}});
  expectWrongReferenceFails(r, ambientScene(r, /*ambientFollowsFillForever=*/true), {},
                            "wrong_ambient_flag");
}

// Even a one-level error is caught, by the mean bound of the single-sampled run: emissive's
// green at mouseX = 200 is map(...) = 127.5, which colorCalc truncates to 127. A reference that
// rounds it to 128 is off by exactly 1 wherever green is not saturated.
TEST(SketchPixelsMustFail, EmissiveRoundedInsteadOfTruncated) {
  const SketchRun r = at("emissive", 200, 150);
  p3d::Image run;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_SINGLE_SAMPLE_DIR, r, "wrong_emissive_rounding", run, error)) << error;
  Scene wrong = emissiveScene(r);
  ASSERT_EQ(wrong.spheres[0].material.emissive.g, 127);
  wrong.spheres[0].material.emissive.g = 128;
  const Stats st = compare(run, p3dref::render(wrong), int(wrong.background));
  std::printf("[pixels] 1x   %-22s max %2.0f mean %.4f over %5ld interior px - wrong reference, "
              "must fail\n", "wrong_emissive_rounding", st.maxErr, st.meanErr, st.compared);
  EXPECT_GT(st.meanErr, 10 * kSingleSample.meanErr);
}

// ---- the reference's own mesh against the counts of Processing's sphere ----------------------
TEST(ReferenceMesh, CountsAndOutwardWinding) {
  const p3dref::SphereMesh m = p3dref::buildSphere(1, 30, 30);
  EXPECT_EQ(m.positions.size(), 959u);
  EXPECT_EQ(m.triangles.size(), 1768u);
  int degenerate = 0, inward = 0;
  for (const auto& t : m.triangles) {
    const auto &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    p3dref::Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    p3dref::Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len < 1e-9) { degenerate++; continue; }
    double out = n[0] * (a[0] + b[0] + c[0]) + n[1] * (a[1] + b[1] + c[1]) + n[2] * (a[2] + b[2] + c[2]);
    if (out <= 0) inward++;
  }
  EXPECT_EQ(degenerate, 28);
  EXPECT_EQ(inward, 0);
}

// vres = 25: the float32 running sum puts rings 15 and 20 one LUT index (0.5 degree) low.
TEST(ReferenceMesh, RunningSumDriftAtDetail25) {
  const p3dref::SphereMesh m = p3dref::buildSphere(1, 25, 25);
  auto ringY = [&](int ring) { return m.positions[size_t(25 + (ring - 1) * 26)][1]; };
  auto cosHalfDeg = [](int lutIndex) { return std::cos(lutIndex * 0.5 * M_PI / 180); };
  EXPECT_NEAR(ringY(14), cosHalfDeg(14 * 144 / 10), 1e-6);  // 201.6 -> 201, exact
  EXPECT_NEAR(ringY(15), cosHalfDeg(215), 1e-6);            // 216 exactly, but the sum gives 215
  EXPECT_NEAR(ringY(20), cosHalfDeg(287), 1e-6);            // 288 exactly, but the sum gives 287
  EXPECT_NEAR(ringY(10), cosHalfDeg(144), 1e-6);            // exact
}

}  // namespace
