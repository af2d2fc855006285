// test_text_sketches.cpp - text() pixels, and the materialProperties sketch (exercise 13.1),
// run headless.
//
// Text: where each glyph lands is worked out here from FreeType directly (the same font and
// load flags; at the default camera 1 unit = 1 pixel at z = 0). Every pixel whose 3x3
// neighbourhood is fully inside a glyph must be exactly the fill colour, although the scene is
// lit and the sphere and box under the text are nearer the camera than the text; every pixel
// away from the glyphs' boxes must be the same as in the scene drawn without the text.
//
// materialProperties: the printed calls are compared with the presets written out by hand;
// the pixels are checked against bounds derived from P3D's lighting sum
// (ambient * ambientLight + emissive + diffuse * N.L + specular * (N.H)^shininess).
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdlib>
#include <glm/glm.hpp>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "core/text_layout.h"
#include "pixel_harness.h"

namespace {

using p3dpixels::runSketch;

::testing::Environment* const kTempDir =
    ::testing::AddGlobalTestEnvironment(new p3dpixels::TempDir("p3d-text-"));

const uint8_t* px(const p3d::Image& img, int x, int y) { return &img.rgba[(size_t(y) * img.width + x) * 4]; }

std::string readLog(const std::string& tag) {
  std::ifstream in(p3dpixels::TempDir::path() / (tag + ".log"));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The glyph coverage of "Hg" at 64 px with its pen at (150, 180), as text_probe draws it,
// rasterised here with FreeType: cover[y * w + x] over the picture, 0 where no glyph is.
struct Coverage {
  int w = 0, h = 0;
  std::vector<int> cover;
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // the glyphs' bounding box
  int at(int x, int y) const { return x < 0 || y < 0 || x >= w || y >= h ? 0 : cover[size_t(y) * w + x]; }
};

Coverage probeCoverage(int w, int h) {
  Coverage c;
  c.w = w;
  c.h = h;
  c.cover.assign(size_t(w) * h, 0);
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  const std::string path = p3d::findDefaultFontPath();
  if (path.empty() || FT_Init_FreeType(&lib) || FT_New_Face(lib, path.c_str(), 0, &face)) {
    ADD_FAILURE() << "no font";
    return c;
  }
  FT_Set_Char_Size(face, 0, 64 * 64, 72, 72);
  int pen = 150;
  const int baseline = 180;
  for (char ch : std::string("Hg")) {
    EXPECT_EQ(FT_Load_Char(face, FT_ULong(ch), FT_LOAD_DEFAULT | FT_LOAD_RENDER), 0);
    const FT_GlyphSlot s = face->glyph;
    EXPECT_EQ(s->advance.x % 64, 0) << "hinted advances are whole pixels";
    const int gx = pen + s->bitmap_left, gy = baseline - s->bitmap_top;
    for (int r = 0; r < int(s->bitmap.rows); r++)
      for (int k = 0; k < int(s->bitmap.width); k++) {
        const int x = gx + k, y = gy + r;
        if (x >= 0 && y >= 0 && x < w && y < h)
          c.cover[size_t(y) * w + x] = s->bitmap.buffer[r * s->bitmap.pitch + k];
      }
    c.x0 = std::min(c.x0, gx);
    c.y0 = std::min(c.y0, gy);
    c.x1 = std::max(c.x1, gx + int(s->bitmap.width) - 1);
    c.y1 = std::max(c.y1, gy + int(s->bitmap.rows) - 1);
    pen += int(s->advance.x / 64);
  }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  return c;
}

bool fullyCovered(const Coverage& c, int x, int y) {
  for (int dy = -1; dy <= 1; dy++)
    for (int dx = -1; dx <= 1; dx++)
      if (c.at(x + dx, y + dy) != 255) return false;
  return true;
}

TEST(TextPixels, UnlitOnTopAndOnlyWhereTheGlyphsAre) {
  p3d::Image with, without;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_TEXT_PROBE, "--frames 2", "", "probe-text", with, error)) << error;
  ASSERT_TRUE(runSketch(P3D_TEXT_PROBE, "--frames 2", "1 key t\n", "probe-notext", without, error)) << error;
  ASSERT_EQ(with.width, 400);
  ASSERT_EQ(with.height, 300);
  const Coverage cov = probeCoverage(with.width, with.height);
  ASSERT_LT(cov.x0, cov.x1);

  int inside = 0, overBox = 0, overSphere = 0, wrong = 0;
  std::ostringstream firstWrong;
  for (int y = 0; y < with.height; y++)
    for (int x = 0; x < with.width; x++) {
      const uint8_t* p = px(with, x, y);
      const uint8_t* q = px(without, x, y);
      if (fullyCovered(cov, x, y)) {
        inside++;
        const bool box = q[2] > q[0] + 20;                          // lit blue box underneath
        const bool sphere = !box && q[0] > 40 && std::abs(q[0] - q[2]) < 3;  // lit gray sphere
        overBox += box;
        overSphere += sphere;
        if (p[0] != 255 || p[1] != 0 || p[2] != 0) {
          if (!wrong++)
            firstWrong << "(" << x << "," << y << ") is " << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
        }
      } else if (x < cov.x0 - 1 || x > cov.x1 + 1 || y < cov.y0 - 1 || y > cov.y1 + 1) {
        if (p[0] != q[0] || p[1] != q[1] || p[2] != q[2]) {
          if (!wrong++)
            firstWrong << "(" << x << "," << y << ") outside the glyphs changed from " << int(q[0]) << ","
                       << int(q[1]) << "," << int(q[2]) << " to " << int(p[0]) << "," << int(p[1]) << "," << int(p[2]);
        }
      }
    }
  EXPECT_EQ(wrong, 0) << "first: " << firstWrong.str();
  EXPECT_GT(inside, 300);      // the glyphs are big enough to have interiors
  EXPECT_GT(overBox, 20);      // ... over the box (nearer the camera than the text)
  EXPECT_GT(overSphere, 100);  // ... and over the lit sphere (also nearer)
  // The scene under the text is lit: red text lit like the sphere would not be 255 there.
  EXPECT_LT(px(without, 200, 150)[0], 250);
}

TEST(TextPixels, NoFontMeansNoTextAndOneMessage) {
  p3d::Image nofont, without;
  std::string error;
  setenv("P3D_FONT", "/nonexistent/font.ttf", 1);  // findDefaultFontPath(): this font only
  const bool ran = runSketch(P3D_TEXT_PROBE, "--frames 3", "", "probe-nofont", nofont, error);
  unsetenv("P3D_FONT");
  ASSERT_TRUE(ran) << error;
  ASSERT_TRUE(runSketch(P3D_TEXT_PROBE, "--frames 3", "1 key t\n", "probe-notext3", without, error)) << error;
  EXPECT_EQ(nofont.rgba, without.rgba);
  const std::string log = readLog("probe-nofont");
  const std::string msg = "text(): no font found";
  ASSERT_NE(log.find(msg), std::string::npos) << log;
  EXPECT_EQ(log.find(msg, log.find(msg) + 1), std::string::npos) << "printed more than once:\n" << log;
}

// --- materialProperties ------------------------------------------------------------------

// The lines the sketch printed (the runner's own notices, on stderr, start differently).
std::vector<std::string> printed(const std::string& tag) {
  std::vector<std::string> out;
  std::istringstream in(readLog(tag));
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("// ", 0) == 0 || line.rfind("fill(", 0) == 0) out.push_back(line);
  return out;
}

TEST(MaterialProperties, PrintsThePresetsAsProcessingCalls) {
  p3d::Image img;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_MATERIAL_SKETCH, "", "1 key p\n2 key 2\n3 key p\n4 key 3\n5 key p\n", "mp-presets", img, error))
      << error;
  const std::vector<std::string> expected = {
      "// metal",
      "fill(90, 70, 25); ambient(90, 70, 25); specular(255, 210, 90); shininess(30); emissive(0, 0, 0);",
      "// plastic",
      "fill(200, 30, 30); ambient(200, 30, 30); specular(200, 200, 200); shininess(20); emissive(0, 0, 0);",
      "// bulb",
      "fill(60, 55, 40); ambient(60, 55, 40); specular(0, 0, 0); shininess(1); emissive(230, 200, 110);",
  };
  EXPECT_EQ(printed("mp-presets"), expected);
}

TEST(MaterialProperties, KeysAndDragsChangeTheValues) {
  p3d::Image img;
  std::string error;
  const std::string events =
      "1 key 2\n2 key s\n3 key UP\n"  // plastic, specular, all channels +5
      "4 key r\n5 key DOWN\n"         // red only -5
      "6 key h\n7 key UP\n8 key p\n"  // shininess +1
      "9 key e\n10 key w\n11 mouse 10 10\n12 press LEFT\n13 mouse 360 10\n14 release LEFT\n15 key p\n"  // drag: 255 * 360/720
      "16 key 1\n17 key f\n18 key g\n19 mouse 700 10\n20 key UP\n21 key p\n"  // metal fill green +5; a move is no drag
      "22 key h\n23 mouse 0 10\n24 press LEFT\n25 mouse 1 10\n26 release LEFT\n27 key DOWN\n28 key p\n";  // floor 1
  ASSERT_TRUE(runSketch(P3D_MATERIAL_SKETCH, "", events, "mp-edit", img, error)) << error;
  const std::vector<std::string> expected = {
      "// plastic",
      "fill(200, 30, 30); ambient(200, 30, 30); specular(200, 205, 205); shininess(21); emissive(0, 0, 0);",
      "// plastic",
      "fill(200, 30, 30); ambient(200, 30, 30); specular(200, 205, 205); shininess(21); emissive(128, 128, 128);",
      "// metal",
      "fill(90, 75, 25); ambient(90, 70, 25); specular(255, 210, 90); shininess(30); emissive(0, 0, 0);",
      "// metal",
      "fill(90, 75, 25); ambient(90, 70, 25); specular(255, 210, 90); shininess(1); emissive(0, 0, 0);",
  };
  EXPECT_EQ(printed("mp-edit"), expected);
}

// The three spheres: centres (360 + (i - 1) * 210, 180), radius 80, at z = 0.
constexpr int kCy = 180, kR = 80;
int cx(int i) { return 360 + (i - 1) * 210; }
constexpr double kAmbientLight = 64 / 255.0;  // ambientLight(64, 64, 64)

// The brightest pixel (largest r + g + b) inside 0.9 r of sphere i.
std::array<int, 3> brightest(const p3d::Image& img, int i) {
  std::array<int, 3> best{0, 0, 0};
  for (int y = kCy - kR; y <= kCy + kR; y++)
    for (int x = cx(i) - kR; x <= cx(i) + kR; x++) {
      if ((x - cx(i)) * (x - cx(i)) + (y - kCy) * (y - kCy) > 0.81 * kR * kR) continue;
      const uint8_t* p = px(img, x, y);
      if (p[0] + p[1] + p[2] > best[0] + best[1] + best[2]) best = {p[0], p[1], p[2]};
    }
  return best;
}

TEST(MaterialProperties, EachPresetLooksAsItsTermsSay) {
  p3d::Image img;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_MATERIAL_SKETCH, "--frames 2", "", "mp-look", img, error)) << error;
  ASSERT_EQ(img.width, 720);
  // The unlit side, where only ambient * ambientLight + emissive is left: the pixels whose
  // point on the sphere has N.L < -0.2, found by casting the pixel's ray from the default
  // camera (eye at (width/2, height/2, (height/2) / tan(30 deg)), 1 unit = 1 pixel at z = 0)
  // into the sphere. Far from the silhouette only (-N.ray > 0.3).
  const glm::dvec3 eye(360, 240, 240 / std::tan(M_PI / 6));
  const glm::dvec3 toLight = -glm::normalize(glm::dvec3(1, 0.5, -0.5));  // directionalLight(..., 1, 0.5, -0.5)
  const double bulbE[3] = {230, 200, 110}, bulbA[3] = {60, 55, 40}, plasticA[3] = {200, 30, 30};
  int unlit[3] = {0, 0, 0};
  for (int i = 1; i <= 2; i++) {
    const glm::dvec3 c(cx(i), kCy, 0);
    for (int y = kCy - kR; y <= kCy + kR; y++)
      for (int x = cx(i) - kR - 10; x <= cx(i) + kR + 10; x++) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(x + 0.5, y + 0.5, 0) - eye);
        const glm::dvec3 oc = eye - c;
        const double b = glm::dot(oc, d), disc = b * b - (glm::dot(oc, oc) - double(kR) * kR);
        if (disc <= 0) continue;
        const glm::dvec3 n = glm::normalize(eye + d * (-b - std::sqrt(disc)) - c);
        if (glm::dot(n, toLight) > -0.2 || -glm::dot(n, d) < 0.3) continue;
        unlit[i]++;
        const uint8_t* p = px(img, x, y);
        for (int k = 0; k < 3; k++) {
          if (i == 2) {  // bulb: emissive + ambient, no diffuse, no specular
            EXPECT_GE(p[k], bulbE[k] - 1) << "bulb (" << x << "," << y << ") channel " << k;
            EXPECT_LE(p[k], bulbE[k] + bulbA[k] * kAmbientLight + 2) << "bulb (" << x << "," << y << ") channel " << k;
          } else {  // plastic: ambient only (its highlight (N.H)^20 is ~0 here)
            EXPECT_GE(p[k], plasticA[k] * kAmbientLight - 2) << "plastic (" << x << "," << y << ") channel " << k;
            EXPECT_LE(p[k], plasticA[k] * kAmbientLight + 3) << "plastic (" << x << "," << y << ") channel " << k;
          }
        }
        if (HasFailure()) return;
      }
  }
  EXPECT_GT(unlit[1], 300);
  EXPECT_GT(unlit[2], 300);
  // Metal: the highlight is the specular colour (255, 210, 90) on a dark body:
  // peak <= ambient * 64/255 + diffuse + specular per channel, and most of it is specular.
  const auto metal = brightest(img, 0);
  const double mA[3] = {90, 70, 25}, mS[3] = {255, 210, 90};
  for (int k = 0; k < 3; k++) {
    EXPECT_LE(metal[k], mA[k] * kAmbientLight + mA[k] + mS[k] + 2) << "metal channel " << k;
    EXPECT_GE(metal[k], std::min(255.0, 0.8 * mS[k])) << "metal channel " << k;
  }
  EXPECT_LT(metal[2], 0.55 * metal[0]);  // tinted: blue well below red
  // Plastic: a white highlight (green and blue rise together, to about specular 200) over red.
  const auto plasticPeak = brightest(img, 1);
  EXPECT_GE(plasticPeak[0], 250);
  EXPECT_GE(plasticPeak[1], 0.8 * 200);
  EXPECT_LE(plasticPeak[1], 30 * kAmbientLight + 30 + 200 + 2);
  EXPECT_LE(std::abs(plasticPeak[1] - plasticPeak[2]), 2);
}

TEST(MaterialProperties, MetalsHighlightFollowsItsSpecularColour) {
  // The same metal with specular(255, 255, 255) set by the keys: now the highlight is white,
  // so the tint of the preset's highlight came from specular, not from fill.
  p3d::Image img;
  std::string error;
  std::string events = "1 key s\n2 key w\n";
  for (int f = 3; f < 3 + 33; f++) events += std::to_string(f) + " key UP\n";  // 90 + 33 * 5 > 255
  events += "40 key p\n";
  ASSERT_TRUE(runSketch(P3D_MATERIAL_SKETCH, "--frames 42", events, "mp-white", img, error)) << error;
  ASSERT_EQ(printed("mp-white").at(1),
            "fill(90, 70, 25); ambient(90, 70, 25); specular(255, 255, 255); shininess(30); emissive(0, 0, 0);");
  const auto metal = brightest(img, 0);
  EXPECT_GE(metal[2], 0.8 * 255);
  EXPECT_GE(metal[1], 0.8 * 255);
}

TEST(MaterialProperties, WithoutLightSpecularThereIsNoHighlight) {
  // Key l drops lightSpecular(255): the light's specular colour is then P3D's default 0, so
  // the metal's brightest pixel is at most ambient * ambientLight + diffuse, whatever specular().
  p3d::Image img;
  std::string error;
  ASSERT_TRUE(runSketch(P3D_MATERIAL_SKETCH, "--frames 3", "1 key l\n", "mp-nols", img, error)) << error;
  const auto metal = brightest(img, 0);
  const double mA[3] = {90, 70, 25};
  for (int k = 0; k < 3; k++) {
    EXPECT_LE(metal[k], mA[k] * kAmbientLight + mA[k] + 2) << "metal channel " << k;
    EXPECT_GE(metal[k], mA[k] * 0.8) << "metal channel " << k;  // still lit (diffuse)
  }
}

}  // namespace
