// test_half_diffuse.cpp - the one file a student edits is the one that runs.
//
// CMake builds the real `shininess` sketch a second time against renderers compiled from a
// copy of runtime/ whose lighting.h returns half of Lambert's max(0, N.L) (make_variant.cmake:
// the edit a student would make to see the diffuse term's share). Both builds run headless
// with the same mouse, on each renderer, and the pictures must differ exactly as the edit
// predicts, derived by hand from the sketch:
//   shininess lights fill(0, 192, 192) with one white directionalLight and lightSpecular(255),
//   specular(255), no ambient light and no emission, so per sample (0..1, before clamping)
//     r = S,   g = b = (192/255) max(0, N.L) + S     (S the specular term, the same in both)
//   and with half the diffuse term g' = (192/255) max(0, N.L) / 2 + S = (g + r) / 2,
//   r' = r. The background (32) is unchanged: (32 + 32) / 2 = 32. The relation is linear, so
//   multisampled pixels (averages of samples) keep it; it fails only where a channel clamps.
// Each sample is rounded to 8 bits before the resolve averages and rounds them: per sample
// round(g') and (round(g) + round(r)) / 2 differ by up to 1 level, and the three resolves add
// up to 1 more, so the relation holds within 2 levels. And it must not hold trivially: ten
// thousand pixels or more darken by 10 levels or more.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/png_io.h"

namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("p3d-half-diffuse-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The sketch's last frame at mouse x, with --renderer `renderer` ("" = the default).
bool render(const char* exe, int mouseX, const std::string& renderer, const std::string& tag, p3d::Image& out) {
  const fs::path png = tempDir() / (tag + ".png");
  const std::string cmd = std::string("'") + exe + "' --headless --frames 2 --mouse " + std::to_string(mouseX) +
                          ",150" + (renderer.empty() ? "" : " --renderer " + renderer) + " --out '" + png.string() +
                          "' > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return false;
  std::string error;
  return p3d::readPng(png.string(), out, error);
}

struct Result {
  long pixels = 0, changed = 0, offRelation = 0;
  double worst = 0;
};

Result compare(const p3d::Image& a, const p3d::Image& half) {
  Result r;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    const int R = a.rgba[i], G = a.rgba[i + 1], B = a.rgba[i + 2];
    const int R2 = half.rgba[i], G2 = half.rgba[i + 1], B2 = half.rgba[i + 2];
    if (R == 255 || G == 255 || B == 255) continue;  // clamped: the relation does not hold
    r.pixels++;
    r.changed += G - G2 >= 10;
    const double e = std::max({std::fabs(R2 - R), std::fabs(G2 - (G + R) / 2.0), std::fabs(B2 - (B + R) / 2.0)});
    r.worst = std::max(r.worst, e);
    r.offRelation += e > 2.0;
  }
  return r;
}

class HalfDiffuse : public ::testing::TestWithParam<const char*> {};

TEST_P(HalfDiffuse, PicturesChangeAsTheEditedLightingPredicts) {
  const std::string renderer = GetParam();
  for (int mouseX : {40, 399}) {  // shininess 45 (a broad highlight) and 500 (a tight one)
    const std::string tag = (renderer.empty() ? "default" : renderer) + "-" + std::to_string(mouseX);
    p3d::Image normal, half;
    ASSERT_TRUE(render(P3D_SHININESS, mouseX, renderer, tag, normal)) << tag;
    ASSERT_TRUE(render(P3D_SHININESS_VARIANT, mouseX, renderer, tag + "-half", half)) << tag;
    ASSERT_EQ(normal.rgba.size(), half.rgba.size());
    const Result r = compare(normal, half);
    EXPECT_GT(r.changed, 10000) << tag << ": the edited lighting.h did not darken the sphere";
    EXPECT_EQ(r.offRelation, 0) << tag << ": worst " << r.worst << " levels from g' = (g + r) / 2";
    EXPECT_GT(r.pixels, 100000) << tag;
  }
}

// "" is the default (headless: the CPU renderer), then each renderer by name.
INSTANTIATE_TEST_SUITE_P(Renderers, HalfDiffuse, ::testing::Values("", "cpu", "gl"),
                         [](const auto& info) { return std::string(*info.param ? info.param : "default"); });

}  // namespace
