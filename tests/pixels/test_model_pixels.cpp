// test_model_pixels.cpp - every specular model of the chapter under every shading method, run
// headless through the GL renderer (GLSL, float32) and compared pixel by pixel with the
// double-precision reference of tests/reference, whose model terms are p3d::brdf calls
// (runtime/shading/brdf.h, the C++ source of truth). So these tests check that the GLSL in
// runtime/render/shaders agrees with brdf.h, and that FLAT / GOURAUD / PHONG shading evaluate
// it where processing.h says.
//
// The sketch is tests/pixels/model_sketch.cpp (single-sampled); the keys of a case select
// the model, the method and the parameters (see its header).
//
//   ModelPixels           6 models x 3 methods, + Cook-Torrance on gold x 3, + 3 models under a
//                         light from behind: interior pixels against the reference, to a
//                         tolerance measured first (see "tolerances" below)
//   ModelPixelsSwitches   the three methods give different pictures (a method switch that
//                         did nothing would fail), and so does every model
//   ModelPixelsMustFail   references with a known wrong term (the textbook's Fresnel sign
//                         typo, CT 1982's 4x Beckmann, Phong without its N.L mask, Processing
//                         with one, the wrong shading method) miss by far more than the
//                         tolerances
//   ModelReference        the reference's own pieces against brdf.h, and the bound of the one
//                         float32 effect that needs its own tolerance (Mesa's acos)
//
// Every case prints a "[models]" line with its measurements.
//
// Set P3D_PIXELS_KEEP=<dir> to keep, per case, the sketch's PNG, the reference's PNG and an
// amplified difference image (|run - ref| * 32) in <dir>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "p3d_reference.h"
#include "pixel_harness.h"
#include "shading/brdf.h"
#include "shading/metals.h"

using p3dref::Scene;
using p3dref::ShadingMethod;
using p3dref::SpecularModel;
using p3dpixels::isBackground;
using p3dpixels::keepImages;
using p3dpixels::TempDir;

namespace {

// ---- tolerances ------------------------------------------------------------------------------
// See the block comment above kTolerance, after the measurements it is based on.
struct Tolerance {
  double unrounded;  // every compared pixel: |run - exact| - 0.5 <= this (levels)
  double meanErr;    // mean |run - round(exact)| over the unambiguous interior pixels
};

const auto* const kTempEnv = ::testing::AddGlobalTestEnvironment(new TempDir("p3d-models-"));

// ---- the cases -------------------------------------------------------------------------------
struct Config {
  SpecularModel model = SpecularModel::Processing;
  ShadingMethod method = ShadingMethod::Gouraud;
  bool gold = false, backLight = false, soft = false;
};

const char* modelName(SpecularModel m) {
  switch (m) {
    case SpecularModel::Processing: return "processing";
    case SpecularModel::Phong: return "phong";
    case SpecularModel::Blinn: return "blinn";
    case SpecularModel::BlinnGaussian: return "gaussian";
    case SpecularModel::BlinnTrowbridgeReitz: return "trowbridge_reitz";
    case SpecularModel::CookTorrance: return "cook_torrance";
  }
  return "?";
}
const char* methodName(ShadingMethod m) {
  return m == ShadingMethod::Flat ? "flat" : m == ShadingMethod::Gouraud ? "gouraud" : "phong";
}

std::string caseName(const Config& c) {
  std::string s = std::string(modelName(c.model)) + (c.gold ? "_gold" : "") +
                  (c.backLight ? "_backlight" : "") + (c.soft ? "_soft" : "") + "_" +
                  methodName(c.method) + "_shading";
  return s;
}

// The keys that make the sketch draw `c` (all delivered before the first frame).
std::string keysFor(const Config& c) {
  std::string k;
  k += char('0' + int(c.model));
  k += c.method == ShadingMethod::Flat ? 'f' : c.method == ShadingMethod::Gouraud ? 'g' : 'p';
  if (c.gold) k += 'm';
  if (c.backLight) k += 'b';
  if (c.soft) k += 's';
  return k;
}

// model_sketch.cpp's draw() as a reference scene. Sketch-side float inputs (directions,
// roughness, the metal's n and k) are rounded to float first, as the sketch passes them.
Scene sceneFor(const Config& c) {
  Scene s;  // 400 x 300, background(32)
  const p3dref::Vec3 dir = c.backLight ? p3dref::Vec3{double(0.35f), double(-0.1f), 1}
                                       : p3dref::Vec3{-0.5, 0.5, -1};
  p3dref::SphereDraw d;
  d.detailU = d.detailV = 24;
  d.radius = 85;
  d.lights = {p3dref::ambientLight(s, 40, 40, 40),
              p3dref::directionalLight(s, 180, 180, 180, dir, {255, 255, 255})};
  p3dref::Material& m = d.material;
  m.fill = m.ambient = p3dref::rgb8(170, 120, 80);  // ambient follows fill (P3D)
  m.specular = p3dref::gray8(255);
  m.shininess = c.soft ? 2 : 20;
  m.roughness = double(0.3f);
  m.model = c.model;
  m.method = c.method;
  if (c.gold) {
    const p3d::brdf::MetalPreset& gold = p3d::brdf::kMetals[2];
    for (int k = 0; k < 3; k++) {
      m.iorN[k] = double(float(gold.n[k]));
      m.iorK[k] = double(float(gold.k[k]));
    }
  } else {
    m.iorN = {1.5, 1.5, 1.5};
    m.iorK = {0, 0, 0};
  }
  d.translate = {115, 150, 0};
  s.spheres.push_back(d);
  d.translate = {285, 150, 0};
  s.spheres.push_back(d);
  return s;
}

const SpecularModel kModels[] = {SpecularModel::Processing, SpecularModel::Phong,
                                 SpecularModel::Blinn, SpecularModel::BlinnGaussian,
                                 SpecularModel::BlinnTrowbridgeReitz, SpecularModel::CookTorrance};
const ShadingMethod kMethods[] = {ShadingMethod::Flat, ShadingMethod::Gouraud, ShadingMethod::Phong};

std::vector<Config> allConfigs() {
  std::vector<Config> out;
  for (SpecularModel m : kModels)
    for (ShadingMethod s : kMethods) out.push_back({m, s});
  for (ShadingMethod s : kMethods) out.push_back({SpecularModel::CookTorrance, s, /*gold=*/true});
  // A light from behind with a broad lobe: where the chapter's N.L > 0 mask (and Processing's
  // lack of it) decides the picture.
  for (SpecularModel m : {SpecularModel::Processing, SpecularModel::Phong, SpecularModel::Blinn})
    out.push_back({m, ShadingMethod::Phong, false, /*backLight=*/true, /*soft=*/true});
  return out;
}

// ---- running the sketch ----------------------------------------------------------------------
bool runSketch(const Config& c, const std::string& tag, p3d::Image& img, std::string& error) {
  std::string events;
  for (char k : keysFor(c)) events += std::string("1 key ") + k + "\n";
  return p3dpixels::runSketch(P3D_MODEL_SKETCH, "--frames 1", events, tag, img, error);
}

// ---- comparison ------------------------------------------------------------------------------
struct Stats {
  long compared = 0;   // interior pixels (3x3 neighbourhood on the same sphere)
  double maxErr = 0;   // max |run - round(exact)| over all of them, levels
  // The finer measure: a pixel written as q (the GPU rounds its value v to q) while the
  // reference's exact value is x has |v - x| >= |q - x| - 0.5. The max of that over ~50000
  // pixels, whose exact values fall anywhere between two levels, is a close lower bound of
  // the GPU's max unrounded error (for errors < 0.5 level): it shows float32 error at the
  // 1e-4 level, where maxErr only says 0 or 1.
  double unrounded = 0;
  long mismatched = 0;  // pixels with some channel != round(exact)
  double meanErr = 0;   // mean |run - round(exact)| per channel, unambiguous pixels
  // Flat shading only: centres within kEdgeAmbiguity of a triangle edge, where vertex
  // snapping may give the pixel to the neighbour. Their distance from the range of the
  // colours of the triangles there (nearLo..nearHi, exact), less 0.5, joins `unrounded`.
  long ambiguous = 0;
  double maxErrElsewhere = 0;      // maxErr over the other pixels
  double flippedEdgeDistance = 0;  // the largest edge distance of a pixel off by more than 1
  long saturated = 0;              // pixels with a channel clamped at 255 in the reference
  long refCovered = 0, runCovered = 0, perimeter = 0;
  long backgroundChecked = 0, backgroundWrong = 0;
};

Stats compare(const p3d::Image& run, const p3dref::Image& ref, int background, bool flat) {
  Stats st;
  double sum = 0;
  long summed = 0;
  st.unrounded = -0.5;
  const int W = ref.width, H = ref.height;
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      const p3dref::Pixel& p = ref.at(x, y);
      const uint8_t* q = &run.rgba[(size_t(y) * W + x) * 4];
      if (p.covered) st.refCovered++;
      if (!isBackground(run, x, y, background)) st.runCovered++;
      if (p.covered && !p.interior) st.perimeter++;
      if (p.interior) {
        const bool ambiguous = flat && p.edgeDistance < p3dref::kEdgeAmbiguity;
        double e = 0, off = 0, chanSum = 0;
        for (int k = 0; k < 3; k++) {
          const double v = q[k];
          const double ek = std::abs(v - p.rgb[k]);
          e = std::max(e, ek);
          chanSum += ek;
          off = std::max(off, ambiguous ? std::max({p.nearLo[k] - v, v - p.nearHi[k], 0.0})
                                        : std::abs(v - p.exact[k]));
        }
        st.unrounded = std::max(st.unrounded, off - 0.5);
        st.maxErr = std::max(st.maxErr, e);
        st.mismatched += e > 0;
        if (e > 1) st.flippedEdgeDistance = std::max(st.flippedEdgeDistance, p.edgeDistance);
        if (ambiguous) {
          st.ambiguous++;
        } else {
          st.maxErrElsewhere = std::max(st.maxErrElsewhere, e);
          sum += chanSum;
          summed++;
        }
        if (p.exact[0] >= 255 || p.exact[1] >= 255 || p.exact[2] >= 255) st.saturated++;
        st.compared++;
      }
      bool far = true;  // background far from the spheres: no covered reference pixel within 2
      for (int dy = -2; dy <= 2 && far; dy++)
        for (int dx = -2; dx <= 2 && far; dx++) {
          const int nx = x + dx, ny = y + dy;
          if (nx >= 0 && ny >= 0 && nx < W && ny < H && ref.at(nx, ny).covered) far = false;
        }
      if (far) {
        st.backgroundChecked++;
        if (!isBackground(run, x, y, background)) st.backgroundWrong++;
      }
    }
  }
  st.unrounded = std::max(st.unrounded, 0.0);
  st.meanErr = summed ? sum / (3.0 * summed) : 0;
  return st;
}

// How much two pictures differ over the interior pixels of `mask` (levels, per channel).
struct Diff {
  double maxErr = 0, meanErr = 0;
  long differing = 0;  // pixels differing by more than 2 levels in some channel
};
template <class A, class B>
Diff diffImages(const p3dref::Image& mask, A a, B b) {
  Diff d;
  double sum = 0;
  long n = 0;
  for (size_t i = 0; i < mask.pixels.size(); i++) {
    if (!mask.pixels[i].interior) continue;
    double e = 0;
    for (int k = 0; k < 3; k++) {
      const double ek = std::abs(a(i, k) - b(i, k));
      e = std::max(e, ek);
      sum += ek;
    }
    d.maxErr = std::max(d.maxErr, e);
    d.differing += e > 2;
    n++;
  }
  d.meanErr = n ? sum / (3.0 * n) : 0;
  return d;
}
auto runPixels(const p3d::Image& img) {
  return [&img](size_t i, int k) { return double(img.rgba[i * 4 + k]); };
}
auto refPixels(const p3dref::Image& img) {
  return [&img](size_t i, int k) { return img.pixels[i].rgb[k]; };
}

std::string worstPixels(const p3d::Image& run, const p3dref::Image& ref, int count) {
  return p3dpixels::worstPixels(
      run, ref, count, &p3dref::Pixel::exact,
      [](int x, int y, const uint8_t* q, const p3dref::Pixel& p) {
        char line[320];
        std::snprintf(line, sizeof line,
                      "  (%d,%d) run %d,%d,%d ref %.4f,%.4f,%.4f near [%.1f..%.1f, %.1f..%.1f, "
                      "%.1f..%.1f] edge %.5f px, triangle %d\n",
                      x, y, q[0], q[1], q[2], p.exact[0], p.exact[1], p.exact[2], p.nearLo[0],
                      p.nearHi[0], p.nearLo[1], p.nearHi[1], p.nearLo[2], p.nearHi[2],
                      p.edgeDistance, p.triangle);
        return std::string(line);
      });
}

void printStats(const char* what, const std::string& name, const Stats& st, bool flat) {
  char edges[128] = "";
  if (flat)
    std::snprintf(edges, sizeof edges, " | %ld px within %.4f px of an edge, flips up to %.5f px",
                  st.ambiguous, p3dref::kEdgeAmbiguity, st.flippedEdgeDistance);
  std::printf("[models] %-5s %-40s max %3.0f (%.0f off edges) unrounded >= %.4f mean %.6f | %5ld of "
              "%ld interior px differ, %5ld saturated%s | coverage %+ld of %ld silhouette px | "
              "background %ld/%ld\n",
              what, name.c_str(), st.maxErr, st.maxErrElsewhere, st.unrounded, st.meanErr,
              st.mismatched, st.compared, st.saturated, edges, st.runCovered - st.refCovered,
              st.perimeter, st.backgroundChecked - st.backgroundWrong, st.backgroundChecked);
}

// ---- Mesa's acos (the one measurable float32 disagreement) ------------------------------------
// GLSL leaves acos's precision to the driver. Mesa (the GLSL and SPIR-V front ends, so also
// llvmpipe) lowers it to pi/2 - asin_approx(x) with
//   asin_approx(x) = sign(x) (pi/2 - sqrt(1 - |x|) (pi/2 + |x| (pi/4 - 1 + |x| (p0 + |x| p1)))),
// p0 = 0.08132463, p1 = -0.02363318 (src/compiler/spirv/vtn_glsl450.c, GLSLstd450Acos), whose
// relative error is about 2e-4 near x = 1, where the highlight is. shading_models.glsl's
// gaussian() is exp(-(acos(N.H)/m)^2), so its highlight is off by up to
// kGaussianAcosLevels levels there, while brdf::gaussian (std::acos) is exact. No other
// model calls an inverse trigonometric function.
double mesaAcos(double x) {
  const double p0 = 0.08132463, p1 = -0.02363318, ax = std::abs(x);
  const double asin = std::copysign(
      M_PI / 2 - std::sqrt(1 - ax) * (M_PI / 2 + ax * (M_PI / 4 - 1 + ax * (p0 + ax * p1))), x);
  return M_PI / 2 - asin;
}
// max over cos xi of 255 |exp(-(acos/m)^2) - exp(-(mesaAcos/m)^2)| at m = 0.3 (the sketch's
// roughness): computed by GaussianAcosBound below, which checks this constant.
constexpr double kGaussianAcosLevels = 0.025;

// ---- tolerances (set from the measurements; the numbers are in the report) ------------------
// Measured on llvmpipe (Mesa's software GL), every case of the grid, interior pixels:
//  * Every model but BLINN_GAUSSIAN, GOURAUD and PHONG shading: 1 to 6 pixels of ~52000
//    differ from the rounded reference, each by 1 level; the unrounded error is >= 0.0007
//    level at most (float32 against double: ~1e-7 relative per operation, ~1e-6 in the sum,
//    times the exponent 20 in the power terms, pow(x, 20) being 20x as sensitive to x as x
//    itself; GOURAUD adds the interpolation of colours, PHONG the interpolation and the
//    per-pixel renormalisation of the normal). Tolerance: 0.002 level unrounded (3x), mean
//    0.0002 (4x the worst, 0.000045: Cook-Torrance on gold, Gouraud).
//  * FLAT_SHADING: one colour per triangle, evaluated once: off the edges it is exact, 0
//    pixels differ for every model but the Gaussian (max 0). At the edges, llvmpipe's 1/256 px
//    vertex snapping gives some centres to the neighbouring triangle (up to 12 levels away);
//    all of them lay within 0.0007 px of the edge. Pixels within kEdgeAmbiguity = 1/256 px
//    (~76 of 52000) must take one of the colours of the triangles there, to the same
//    unrounded tolerance, and may be at most 0.5% of the pixels. Mean (off the edges): a
//    triangle's colour within float error of a rounding boundary flips all its ~300 pixels
//    at once, so 0.002 (one such triangle) though 0 was measured.
//  * BLINN_GAUSSIAN: 434 to 864 pixels differ by 1; unrounded >= 0.0239: Mesa's acos (above),
//    computed to cost up to 0.0244 level (kGaussianAcosLevels = 0.025). Tolerance: 0.025 +
//    0.002; mean 0.006 (Gouraud, Phong: 2x the worst 0.0031), flat 0.011 (2x 0.0054).
//  * Coverage (pixels not background) differs by 4 pixels of ~1470 on the silhouettes, in
//    every case (centres within float error of the silhouette): tolerance 1% of them.
constexpr Tolerance kTolerance{0.002, 0.0002};
constexpr Tolerance kFlatTolerance{0.002, 0.002};
constexpr Tolerance kGaussianTolerance{kGaussianAcosLevels + 0.002, 0.006};
constexpr Tolerance kGaussianFlatTolerance{kGaussianAcosLevels + 0.002, 0.011};
const Tolerance& toleranceFor(const Config& c) {
  const bool flat = c.method == ShadingMethod::Flat;
  if (c.model == SpecularModel::BlinnGaussian) return flat ? kGaussianFlatTolerance : kGaussianTolerance;
  return flat ? kFlatTolerance : kTolerance;
}
constexpr double kMaxAmbiguousFraction = 0.005;

// The sketch's picture and the reference of one configuration, rendered once per process.
struct Rendered {
  p3d::Image run;
  p3dref::Image ref;
  Stats stats;
};
const Rendered& rendered(const Config& c) {
  static std::map<std::string, Rendered> cache;  // node-based: references stay valid
  const std::string name = caseName(c);
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Rendered r;
  std::string error;
  if (!runSketch(c, name, r.run, error)) {
    ADD_FAILURE() << error;
  } else {
    const Scene scene = sceneFor(c);
    r.ref = p3dref::render(scene);
    if (r.run.width != r.ref.width || r.run.height != r.ref.height) {
      ADD_FAILURE() << "size " << r.run.width << "x" << r.run.height << ", expected "
                    << r.ref.width << "x" << r.ref.height;
      r.run = p3d::Image{};
    } else {
      r.stats = compare(r.run, r.ref, int(scene.background), c.method == ShadingMethod::Flat);
      keepImages(name, r.run, r.ref);
    }
  }
  return cache.emplace(name, std::move(r)).first->second;
}
bool ok(const Rendered& r) { return r.run.width > 0; }

// ---- the model x method grid -----------------------------------------------------------------
void PrintTo(const Config& c, std::ostream* os) { *os << caseName(c); }

class ModelPixels : public ::testing::TestWithParam<Config> {};

TEST_P(ModelPixels, MatchesBrdfReference) {
  const Config& c = GetParam();
  const Rendered& r = rendered(c);
  ASSERT_TRUE(ok(r));
  const Stats& st = r.stats;
  printStats("1x", caseName(c), st, c.method == ShadingMethod::Flat);
  const Tolerance& tol = toleranceFor(c);
  if (std::getenv("P3D_PIXELS_VERBOSE") || st.unrounded > tol.unrounded || st.meanErr > tol.meanErr)
    std::printf("%s", worstPixels(r.run, r.ref, 10).c_str());
  EXPECT_GT(st.compared, 45000);
  EXPECT_LE(st.unrounded, tol.unrounded) << "max |run - exact| - 0.5, levels";
  EXPECT_LE(st.meanErr, tol.meanErr);
  EXPECT_LE(st.maxErrElsewhere, 1);
  EXPECT_LE(st.ambiguous, kMaxAmbiguousFraction * st.compared);
  EXPECT_LE(std::abs(st.runCovered - st.refCovered), 0.01 * st.perimeter);
  EXPECT_GT(st.backgroundChecked, 50000);
  EXPECT_EQ(st.backgroundWrong, 0);
}

INSTANTIATE_TEST_SUITE_P(Grid, ModelPixels, ::testing::ValuesIn(allConfigs()),
                         [](const ::testing::TestParamInfo<Config>& i) { return caseName(i.param); });

// ---- the switches do something -----------------------------------------------------------------
// A shading method that the renderer ignored would still match a reference that ignored it
// too, so the three methods must give visibly different pictures from the sketch itself.
// PHONG_SPECULAR, shininess 20: the sharpest highlight, about one triangle wide. Measured
// (pixels of ~52000 off by more than 2 levels, max): flat-Gouraud 34455 px, 156 levels;
// flat-Phong 32754, 156; Gouraud-Phong 8959, 120. Bounds: 50 levels and 3000 pixels per pair.
TEST(ModelPixelsSwitches, ShadingMethodsDiffer) {
  const Config f{SpecularModel::Phong, ShadingMethod::Flat};
  const Config g{SpecularModel::Phong, ShadingMethod::Gouraud};
  const Config p{SpecularModel::Phong, ShadingMethod::Phong};
  const Rendered &rf = rendered(f), &rg = rendered(g), &rp = rendered(p);
  ASSERT_TRUE(ok(rf) && ok(rg) && ok(rp));
  const std::pair<const char*, Diff> pairs[] = {
      {"flat-gouraud", diffImages(rg.ref, runPixels(rf.run), runPixels(rg.run))},
      {"flat-phong", diffImages(rg.ref, runPixels(rf.run), runPixels(rp.run))},
      {"gouraud-phong", diffImages(rg.ref, runPixels(rg.run), runPixels(rp.run))}};
  for (const auto& [name, d] : pairs) {
    std::printf("[models] runs  phong model, %-14s differ: max %3.0f mean %.3f, %ld px > 2 levels\n",
                name, d.maxErr, d.meanErr, d.differing);
    EXPECT_GE(d.maxErr, 50) << name;
    EXPECT_GE(d.differing, 3000) << name;
  }
}

// Each model must change the picture too: under every method, the references of every two
// models differ by far more than the tolerance (so a model the renderer confused with another
// could not pass), with one exception by design: under a light from the viewer's side,
// PROCESSING_SPECULAR and BLINN_SPECULAR are the same max(N.H, 0)^n except where N.L <= 0,
// and there (N.H)^20 is ~0. They are told apart under the light from behind instead
// (measured: 242 levels, 11795 px). The closest other pair is Blinn's (N.H)^20 and the
// Gaussian with m = 0.3, alike on purpose (cos^n xi ~ exp(-(xi/m)^2) for n = 2/m^2 = 22):
// measured 9 levels, >= 13579 px off by more than 2; every other pair >= 34 levels and
// >= 13510 px. Bounds: 5 levels and 5000 px (the tolerances are < 0.03 level).
TEST(ModelPixelsSwitches, SpecularModelsDiffer) {
  for (ShadingMethod method : kMethods) {
    std::vector<p3dref::Image> refs;
    for (SpecularModel m : kModels) refs.push_back(p3dref::render(sceneFor({m, method})));
    for (size_t i = 0; i < refs.size(); i++) {
      for (size_t j = i + 1; j < refs.size(); j++) {
        if (kModels[i] == SpecularModel::Processing && kModels[j] == SpecularModel::Blinn) continue;
        const Diff d = diffImages(refs[i], refPixels(refs[i]), refPixels(refs[j]));
        std::printf("[models] refs  %-16s vs %-16s %-7s: max %3.0f mean %.3f, %5ld px > 2 levels\n",
                    modelName(kModels[i]), modelName(kModels[j]), methodName(method), d.maxErr,
                    d.meanErr, d.differing);
        EXPECT_GE(d.maxErr, 5) << modelName(kModels[i]) << " vs " << modelName(kModels[j]) << ", "
                               << methodName(method);
        EXPECT_GE(d.differing, 5000) << modelName(kModels[i]) << " vs " << modelName(kModels[j]);
      }
    }
  }
  const p3dref::Image a = p3dref::render(sceneFor({SpecularModel::Processing, ShadingMethod::Phong, false, true, true}));
  const p3dref::Image b = p3dref::render(sceneFor({SpecularModel::Blinn, ShadingMethod::Phong, false, true, true}));
  const Diff d = diffImages(a, refPixels(a), refPixels(b));
  std::printf("[models] refs  processing vs blinn, backlight: max %.0f mean %.3f, %ld px > 2 levels\n",
              d.maxErr, d.meanErr, d.differing);
  EXPECT_GE(d.maxErr, 50);
  EXPECT_GE(d.differing, 2000);
}

// ---- the comparison can fail: references with a deliberately wrong term ------------------------
// Each wrong reference must miss the sketch's real picture by far more than the tolerances:
// the unrounded bound by at least 10 levels (5000x) and the mean by 100x.
void expectWrongReferenceFails(const Config& c, const p3dref::Variant& v, const std::string& tag) {
  const Rendered& r = rendered(c);
  ASSERT_TRUE(ok(r));
  const Scene scene = sceneFor(c);
  const Stats st = compare(r.run, p3dref::render(scene, v), int(scene.background),
                           c.method == ShadingMethod::Flat);
  printStats("wrong", tag, st, c.method == ShadingMethod::Flat);
  EXPECT_GT(st.unrounded, 10) << tag;
  EXPECT_GT(st.meanErr, 100 * toleranceFor(c).meanErr) << tag;
}

// The chapter prints F = 1/2 {sin^2(t1-t2)/sin^2(t1+t2) - tan^2(t1-t2)/tan^2(t1+t2)}: with the
// "-" the dielectric's F is ~0 near normal incidence, and the highlight of glass vanishes.
TEST(ModelPixelsMustFail, FresnelWithTheTextbookSignTypo) {
  p3dref::Variant v;
  v.fresnelTextbookTypo = true;
  expectWrongReferenceFails({SpecularModel::CookTorrance, ShadingMethod::Phong}, v, "fresnel_sign_typo");
}

// Cook-Torrance 1982's Beckmann 1/(m^2 cos^4) with the chapter's F/pi prefactor: 4x too bright.
TEST(ModelPixelsMustFail, BeckmannWithoutTheQuarter) {
  p3dref::Variant v;
  v.beckmannCT1982 = true;
  expectWrongReferenceFails({SpecularModel::CookTorrance, ShadingMethod::Phong}, v, "beckmann_ct1982");
  expectWrongReferenceFails({SpecularModel::CookTorrance, ShadingMethod::Gouraud, true}, v,
                            "beckmann_ct1982_gold_gouraud");
}

// Phong's (R.V)^n without the N.L > 0 mask: with the light behind, R.V > 0 on the unlit side
// near the terminator, a spurious highlight there.
TEST(ModelPixelsMustFail, PhongWithoutTheNdotLMask) {
  p3dref::Variant v;
  v.noNdotLMask = true;
  expectWrongReferenceFails({SpecularModel::Phong, ShadingMethod::Phong, false, true, true}, v,
                            "phong_no_mask_backlight");
}

// And the converse for Processing's own term, which has no mask: a masked reference is wrong.
TEST(ModelPixelsMustFail, ProcessingWithAnNdotLMask) {
  p3dref::Variant v;
  v.specularNdotLGate = true;
  expectWrongReferenceFails({SpecularModel::Processing, ShadingMethod::Phong, false, true, true}, v,
                            "processing_masked_backlight");
}

// A reference evaluated with another shading method than the sketch's fails, for each pair.
TEST(ModelPixelsMustFail, WrongShadingMethod) {
  for (ShadingMethod ran : kMethods) {
    for (ShadingMethod assumed : kMethods) {
      if (ran == assumed) continue;
      const Config c{SpecularModel::Blinn, ran};
      const Rendered& r = rendered(c);
      ASSERT_TRUE(ok(r));
      Config wrong = c;
      wrong.method = assumed;
      const Scene scene = sceneFor(wrong);
      const Stats st = compare(r.run, p3dref::render(scene), int(scene.background), false);
      const std::string tag = std::string("blinn_") + methodName(ran) + "_as_" + methodName(assumed);
      printStats("wrong", tag, st, false);
      EXPECT_GT(st.unrounded, 10) << tag;
      EXPECT_GT(st.meanErr, 100 * toleranceFor(c).meanErr) << tag;
    }
  }
}

// ---- the reference's own pieces ------------------------------------------------------------------
// The textbook's angle form with "+" is the dielectric Fresnel of brdf.h (so the must-fail
// variant above differs from the truth by the sign alone).
TEST(ModelReference, TextbookFresnelWithPlusIsBrdfFresnel) {
  for (double n : {1.333, 1.5, 2.42}) {
    for (double c = 0.001; c <= 1.0; c += 0.001)
      EXPECT_NEAR(p3dref::fresnelTextbook(c, n, false), p3d::brdf::fresnelDielectric(c, n), 1e-12)
          << "c " << c << " n " << n;
    EXPECT_NEAR(p3dref::fresnelTextbook(1, n, false), p3d::brdf::fresnelDielectric(1.0, n), 1e-15);
  }
  // The typo: 0 at normal incidence, 0.0056 instead of 0.0400 at 18 degrees.
  EXPECT_EQ(p3dref::fresnelTextbook(1, 1.5, true), 0);
  EXPECT_LT(p3dref::fresnelTextbook(0.95, 1.5, true), 0.2 * p3d::brdf::fresnelDielectric(0.95, 1.5));
}

// Cook-Torrance as the reference evaluates it, pi (N.L) brdf::cookTorrance, is F D G / (N.V)
// from brdf's parts (the form of p3d_shade.glsl), on random directions, for gold (conductor
// Fresnel per channel) and glass (dielectric).
TEST(ModelReference, CookTorranceIsFDGOverNdotV) {
  namespace brdf = p3d::brdf;
  p3dref::Material gold, glass;
  gold.model = glass.model = SpecularModel::CookTorrance;
  gold.roughness = glass.roughness = 0.3;
  for (int k = 0; k < 3; k++) {
    gold.iorN[k] = brdf::kMetals[2].n[k];
    gold.iorK[k] = brdf::kMetals[2].k[k];
  }
  glass.iorN = {1.5, 1.5, 1.5};
  glass.iorK = {0, 0, 0};
  unsigned seed = 12345;
  auto rnd = [&] { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24); };
  for (const p3dref::Material* m : {&gold, &glass}) {
    int lit = 0;
    for (int i = 0; i < 2000; i++) {
      const p3dref::Vec3 N{0, 0, 1};
      glm::dvec3 L(rnd() * 2 - 1, rnd() * 2 - 1, rnd()), P(rnd() * 2 - 1, rnd() * 2 - 1, -rnd());
      L = glm::normalize(L);
      const p3dref::Vec3 t = p3dref::specularTerm({L.x, L.y, L.z}, {P.x, P.y, P.z}, N, *m);
      const glm::dvec3 gN(0, 0, 1), V = -glm::normalize(P);
      glm::dvec3 H;
      const double NdotL = glm::dot(gN, L), NdotV = glm::dot(gN, V);
      for (int k = 0; k < 3; k++) {
        double expect = 0;
        if (NdotL > 0 && NdotV > 0 && brdf::halfVector(L, V, H)) {
          const double VdotH = glm::dot(V, H), NdotH = glm::dot(gN, H);
          const double F = m->iorK[k] > 0 ? brdf::fresnelConductor(VdotH, m->iorN[k], m->iorK[k])
                                          : brdf::fresnelDielectric(VdotH, m->iorN[k]);
          expect = F * brdf::beckmann(NdotH, m->roughness) *
                   brdf::geometry(NdotH, NdotV, NdotL, VdotH) / NdotV;
        }
        EXPECT_NEAR(t[k], expect, 1e-12 * std::max(1.0, expect));
        lit += expect > 0.001;
      }
    }
    EXPECT_GT(lit, 500);
  }
}

// kGaussianAcosLevels is the largest effect of Mesa's acos on the Gaussian term at m = 0.3
// (cos xi in [0.5, 1]: the highlight; below, D < 1e-5), rounded up by less than 0.001.
// Computed: 0.0244 levels at N.H = 0.976; the pixel tests measured >= 0.0239 on the GPU.
TEST(ModelReference, GaussianAcosBound) {
  double worst = 0, at = 0;
  for (int i = 0; i <= 200000; i++) {
    const double c = 0.5 + 0.5 * i / 200000.0;
    const double m = double(0.3f);
    const double e = 255 * std::abs(p3d::brdf::gaussian(c, m) -
                                    std::exp(-std::pow(mesaAcos(c) / m, 2)));
    if (e > worst) worst = e, at = c;
  }
  std::printf("[models] Mesa acos: Gaussian (m = 0.3) off by up to %.4f levels, at N.H = %.4f\n",
              worst, at);
  EXPECT_LE(worst, kGaussianAcosLevels);
  EXPECT_GE(worst, kGaussianAcosLevels - 0.001);
}

}  // namespace
