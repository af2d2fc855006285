// test_cpu_renderer.cpp - the CPU renderer's rasteriser against values derived by hand
// (runtime/render/cpu): GL's fill rule on shared edges, each standard sample pattern, LEQUAL
// ties (also through the coarse per-block depth test), near/far clipping, P3D's blending, and
// the SSE2 lanes against the plain C++ lanes, bit for bit.
//
// Every scene is drawn through the Renderer interface with unlit DrawCalls whose projection
// maps object coordinates straight to window pixels (glm::ortho(0, W, 0, H, -1, 1): window x,
// y = object x, y with y up; window depth = (1 - z) / 2), so the expected pixels follow from
// the geometry by hand. Images are top row first: window row y is image row H - 1 - y.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "core/message.h"
#include "render/cpu/cpu_renderer.h"
#include "render/cpu/raster.h"

namespace {

using p3d::DrawCall;
using p3d::Mesh;

struct Tri {
  glm::vec3 a, b, c;  // window x, y (pixels, y up) and object z
  glm::vec4 colour;
};

class Scene {
 public:
  Scene(int w, int h, int samples, bool floats = false, bool scalar = false) : w_(w), h_(h) {
    p3d::CpuRendererOptions o;
    o.floatTargets = floats;
    o.scalarLanes = scalar;
    std::string error;
    r_ = p3d::createCpuRenderer(w, h, samples, o, error);
    EXPECT_TRUE(r_) << error;
    r_->beginFrame(true, glm::vec4(0, 0, 0, 1));
  }
  void clear(glm::vec4 c) { r_->clear(c); }
  // One draw of unlit triangles, each in its own colour (one mesh per triangle: a draw's fill
  // is one colour), both sides drawn.
  void draw(const std::vector<Tri>& tris, bool depthTest = true, bool depthWrite = true) {
    for (const Tri& t : tris) {
      auto m = std::make_unique<Mesh>();
      for (const glm::vec3& p : {t.a, t.b, t.c}) m->positions.insert(m->positions.end(), {p.x, p.y, p.z});
      m->normals.assign(9, 0.0f);
      m->triangles = {0, 1, 2};
      DrawCall dc;
      dc.mesh = m.get();
      dc.projection = glm::ortho(0.0f, float(w_), 0.0f, float(h_), -1.0f, 1.0f);
      dc.material.fill = t.colour;
      dc.material.hasStroke = false;
      dc.depthTest = depthTest, dc.depthWrite = depthWrite;
      r_->draw(dc);
      meshes_.push_back(std::move(m));
    }
  }
  p3d::Image image() {
    p3d::Image img;
    EXPECT_TRUE(r_->readPixels(img));
    return img;
  }
  p3d::FloatImage floats() {
    p3d::FloatImage img;
    EXPECT_TRUE(r_->readPixelsFloat(img));
    return img;
  }
  int samples() const { return r_->samples(); }
  bool write(const p3d::Image& img) { return r_->writePixels(img); }

 private:
  int w_, h_;
  std::unique_ptr<p3d::Renderer> r_;
  std::vector<std::unique_ptr<Mesh>> meshes_;  // alive until the frame is drawn
};

// Pixel (x, y) of window coordinates (y up).
const uint8_t* at(const p3d::Image& img, int x, int y) {
  return &img.rgba[(size_t(img.height - 1 - y) * size_t(img.width) + size_t(x)) * 4];
}

const glm::vec4 kRed(1, 0, 0, 1), kGreen(0, 1, 0, 1), kBlue(0, 0, 1, 1), kWhite(1, 1, 1, 1);

// The square [1.5, 6.5]^2 as two triangles sharing the diagonal (1.5, 1.5)-(6.5, 6.5): every
// edge runs through pixel centres. GL's rule keeps a sample on a left or top edge (y up) and
// not on a right or bottom one: the left side x = 1.5 and the top y = 6.5 are in, the right
// side x = 6.5 and the bottom y = 1.5 out, so the pixels covered are x 1..5, y 2..6 (centres
// at +0.5). The diagonal is the lower-right triangle's left/top edge and the upper-left one's
// right/bottom edge: its centres (2.5, 2.5) .. (5.5, 5.5) are the lower-right triangle's. So
// each covered pixel is exactly one triangle's colour: red where y <= x, blue where y > x.
TEST(CpuRaster, FillRuleOnSharedEdgesCoversEachSampleOnce) {
  Scene s(8, 8, 1);
  s.draw({{{1.5f, 1.5f, 0}, {6.5f, 1.5f, 0}, {6.5f, 6.5f, 0}, kRed},     // lower right
          {{1.5f, 1.5f, 0}, {6.5f, 6.5f, 0}, {1.5f, 6.5f, 0}, kBlue}});  // upper left
  const p3d::Image img = s.image();
  for (int y = 0; y < 8; y++)
    for (int x = 0; x < 8; x++) {
      const uint8_t* p = at(img, x, y);
      const bool covered = x >= 1 && x <= 5 && y >= 2 && y <= 6;
      const int r = covered && y <= x ? 255 : 0, b = covered && y > x ? 255 : 0;
      EXPECT_EQ(int(p[0]), r) << "pixel " << x << "," << y;
      EXPECT_EQ(int(p[2]), b) << "pixel " << x << "," << y;
    }
}

// Each standard pattern's samples (1/16 pixel from the centre, window coordinates): a tiny
// square around one sample covers it alone, so pixel (0, 0) is 255 / S rounded halves-to-even
// (255, 128, 64, 32); one around a point no sample sits on covers nothing.
TEST(CpuRaster, EachStandardSamplePattern) {
  const std::vector<std::vector<glm::vec2>> patterns = {
      {{0.5f, 0.5f}},
      {{0.75f, 0.75f}, {0.25f, 0.25f}},
      {{0.375f, 0.125f}, {0.875f, 0.375f}, {0.125f, 0.625f}, {0.625f, 0.875f}},
      {{0.5625f, 0.3125f}, {0.4375f, 0.6875f}, {0.8125f, 0.5625f}, {0.3125f, 0.1875f}, {0.1875f, 0.8125f},
       {0.0625f, 0.4375f}, {0.6875f, 0.9375f}, {0.9375f, 0.0625f}}};
  const int expected[] = {255, 128, 64, 32};
  for (size_t k = 0; k < patterns.size(); k++) {
    const int n = int(patterns[k].size());
    auto square = [](glm::vec2 c) {
      const float d = 1.0f / 32;
      return std::vector<Tri>{{{c.x - d, c.y - d, 0}, {c.x + d, c.y - d, 0}, {c.x + d, c.y + d, 0}, kWhite},
                              {{c.x - d, c.y - d, 0}, {c.x + d, c.y + d, 0}, {c.x - d, c.y + d, 0}, kWhite}};
    };
    for (const glm::vec2& sample : patterns[k]) {
      Scene s(4, 4, n);
      ASSERT_EQ(s.samples(), n);
      s.draw(square(sample));
      EXPECT_EQ(int(at(s.image(), 0, 0)[0]), expected[k]) << n << "x, sample at " << sample.x << "," << sample.y;
    }
    Scene s(4, 4, n);
    s.draw(square({0.5f, 0.0f + 1.0f / 16}));  // no pattern has a sample there
    EXPECT_EQ(int(at(s.image(), 0, 0)[0]), 0) << n << "x";
  }
}

// GL's LEQUAL, as P3D sets it: a surface drawn again at the same depth shows, one drawn
// behind does not. On a 64x64 target the triangles fill whole 8x8 blocks, so the second and
// third draws also go through the coarse depth test (exact: it only skips blocks strictly
// behind). Window depth is (1 - z) / 2: z = 0 is 0.5, z = -0.5 is 0.75 (farther).
TEST(CpuRaster, DepthTestLessOrEqualKeepsTies) {
  for (int samples : {1, 4}) {
    Scene s(64, 64, samples);
    auto full = [](float z, glm::vec4 c) {
      return std::vector<Tri>{{{-64, -64, z}, {192, -64, z}, {-64, 192, z}, c}};
    };
    s.draw(full(0, kRed));
    s.draw(full(0, kGreen));   // the same depth: it shows
    s.draw(full(-0.5f, kBlue));  // behind: it does not
    const p3d::Image img = s.image();
    for (int y = 0; y < 64; y += 7)
      for (int x = 0; x < 64; x += 7) {
        const uint8_t* p = at(img, x, y);
        EXPECT_EQ(int(p[0]), 0);
        EXPECT_EQ(int(p[1]), 255) << samples << "x, pixel " << x << "," << y;
        EXPECT_EQ(int(p[2]), 0);
      }
  }
}

// hint(DISABLE_DEPTH_TEST) and hint(DISABLE_DEPTH_MASK) as DrawCall flags (contract C4),
// GL's rules: without the test a draw shows wherever it covers and writes no depth; without
// the mask it is tested but writes no depth. The small triangle's edges cross 8x8 blocks, so
// both the whole-block and the per-sample paths are taken. Window depth is (1 - z) / 2.
TEST(CpuRaster, DepthHintsPerDraw) {
  const std::vector<Tri> small = {{{10, 10, -0.5f}, {50, 10, -0.5f}, {10, 50, -0.5f}, kBlue}};
  auto full = [](float z, glm::vec4 c) { return std::vector<Tri>{{{-64, -64, z}, {192, -64, z}, {-64, 192, z}, c}}; };
  auto inSmall = [](int x, int y) { return x >= 10 && y >= 10 && x + y + 1 < 60; };  // centres inside
  auto onSmallEdge = [](int x, int y) { return x + y + 1 == 60 || x + y == 60; };      // left to the rule
  for (int samples : {1, 4}) {
    {  // red at depth 0.5; blue behind it (0.75) untested: blue shows; then green at 0.625,
       // tested against red's 0.5 (blue wrote nothing): hidden everywhere
      Scene s(64, 64, samples);
      s.draw(full(0, kRed));
      s.draw(small, false, true);
      s.draw(full(-0.25f, kGreen));
      const p3d::Image img = s.image();
      for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
          if (onSmallEdge(x, y)) continue;
          const uint8_t* p = at(img, x, y);
          const bool blue = inSmall(x, y);
          EXPECT_EQ(int(p[2]), blue ? 255 : 0) << samples << "x, no depth test, pixel " << x << "," << y;
          EXPECT_EQ(int(p[0]), blue ? 0 : 255) << samples << "x, pixel " << x << "," << y;
          EXPECT_EQ(int(p[1]), 0) << samples << "x, green drawn (the untested draw wrote depth?) at " << x << "," << y;
        }
    }
    {  // red at 0.5 tested, not written; blue (0.75) then passes against the clear everywhere;
       // the small green triangle at 0.875 is behind blue's written depth: hidden
      Scene s(64, 64, samples);
      s.draw(full(0, kRed), true, false);
      s.draw(full(-0.5f, kBlue));
      std::vector<Tri> green = small;
      for (Tri& t : green) t.a.z = t.b.z = t.c.z = -0.75f, t.colour = kGreen;
      s.draw(green);
      const p3d::Image img = s.image();
      for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
          const uint8_t* p = at(img, x, y);
          EXPECT_EQ(int(p[2]), 255) << samples << "x, depth mask, pixel " << x << "," << y;
          EXPECT_EQ(int(p[0]) + int(p[1]), 0) << samples << "x, pixel " << x << "," << y;
        }
    }
  }
}

// updatePixels() (contract C4): the picture replaced, each pixel into all of its samples (so
// the resolve gives it back exactly), no blending; depth untouched: a draw behind the earlier
// red one stays hidden, one in front shows.
TEST(CpuRaster, WritePixelsReplacesThePictureNotTheDepth) {
  for (int samples : {1, 2, 4}) {
    for (bool floats : {false, true}) {
      Scene s(64, 64, samples, floats);
      s.draw({{{-64, -64, 0}, {192, -64, 0}, {-64, 192, 0}, kRed}});
      p3d::Image pic;
      pic.width = pic.height = 64;
      pic.rgba.resize(64 * 64 * 4);
      for (int i = 0; i < 64 * 64; i++) {  // top row first, as Image is
        const int x = i % 64, y = i / 64;
        const uint8_t px[4] = {uint8_t(4 * x), uint8_t(4 * y), uint8_t((x * y) & 255), 255};
        std::copy(px, px + 4, &pic.rgba[size_t(i) * 4]);
      }
      ASSERT_TRUE(s.write(pic));
      s.draw({{{-64, -64, -0.5f}, {192, -64, -0.5f}, {-64, 192, -0.5f}, kBlue}});  // behind red's depth
      s.draw({{{0, 0, 0.5f}, {8, 0, 0.5f}, {0, 8, 0.5f}, kWhite}});                  // in front, window corner
      const p3d::Image img = s.image();
      for (int y = 0; y < 64; y++)
        for (int x = 0; x < 64; x++) {
          const uint8_t* p = at(img, x, y);
          const uint8_t* q = &pic.rgba[(size_t(63 - y) * 64 + size_t(x)) * 4];
          const bool white = x + y + 1 < 8;  // the corner triangle's centres (y up)
          if (x + y + 1 == 8) continue;      // on its edge: the fill rule decides
          for (int ch = 0; ch < 3; ch++)
            EXPECT_EQ(int(p[ch]), white ? 255 : int(q[ch])) << samples << "x float " << floats << ", pixel " << x << ","
                                                           << y << " channel " << ch;
        }
      p3d::Image wrong;
      wrong.width = 3, wrong.height = 3, wrong.rgba.resize(36);
      EXPECT_FALSE(s.write(wrong));  // another size: refused, nothing changed
    }
  }
}

// Near and far clipping: one triangle over the whole 8x8 window whose window depth runs
// linearly from -0.5 at x = 0 to 1.5 at x = 8 (z = 1 - 2 depth: z = 2 at x = 0, -2 at x = 8).
// GL clips it to 0 <= depth <= 1, i.e. 2 <= x <= 6: the pixel centres 2.5 .. 5.5 are drawn,
// 1.5 (depth -0.125) and 6.5 (1.125) are not, on every row. (A sample beyond the far plane
// would also fail the depth test against the cleared depth 1, as in GL; in front of the near
// plane only the clipper keeps it out.)
TEST(CpuRaster, ClipsToTheNearAndFarPlanes) {
  auto z = [](float x) { return 1.0f - 2.0f * (-0.5f + x / 4.0f); };
  Scene s(8, 8, 1);
  s.draw({{{-8, -8, z(-8)}, {24, -8, z(24)}, {-8, 24, z(-8)}, kWhite}});
  const p3d::Image img = s.image();
  for (int y = 0; y < 8; y++)
    for (int x = 0; x < 8; x++) EXPECT_EQ(int(at(img, x, y)[0]), x >= 2 && x <= 5 ? 255 : 0) << x << "," << y;
}

// P3D's BLEND: rgb = src a + dst (1 - a), alpha = src.a + dst.a (clamped in RGBA8). Half red
// over blue: (0.5, 0, 0.5), in 8 bits 127.5 to even: 128.
TEST(CpuRaster, BlendsAsP3d) {
  for (bool floats : {false, true}) {
    Scene s(8, 8, 1, floats);
    s.clear(kBlue);
    s.draw({{{-8, -8, 0}, {24, -8, 0}, {-8, 24, 0}, glm::vec4(1, 0, 0, 0.5f)}});
    const p3d::Image img = s.image();  // kept: p points into it
    const uint8_t* p = at(img, 3, 3);
    EXPECT_EQ(int(p[0]), 128);
    EXPECT_EQ(int(p[1]), 0);
    EXPECT_EQ(int(p[2]), 128);
    EXPECT_EQ(int(p[3]), 255);
    if (floats) {
      const p3d::FloatImage f = s.floats();
      const float* q = &f.rgb[(size_t(8 - 1 - 3) * 8 + 3) * 3];
      EXPECT_EQ(q[0], 0.5f);
      EXPECT_EQ(q[1], 0.0f);
      EXPECT_EQ(q[2], 0.5f);
    }
  }
}

// The SSE2 lanes against the plain C++ lanes (simd.h): the same random scenes (large and tiny
// triangles, every depth relation, translucent ones, both facings), every sample count, 8-bit
// and float targets: identical pictures, bit for bit.
TEST(CpuRaster, SseLanesEqualTheScalarLanes) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> pos(-40, 140), small(-3, 3), depth(-0.9f, 0.9f), unit(0, 1);
  for (int samples : {1, 2, 4, 8})
    for (bool floats : {false, true}) {
      std::vector<Tri> tris;
      for (int i = 0; i < 120; i++) {
        Tri t;
        t.a = {pos(rng), pos(rng), depth(rng)};
        const bool tiny = i % 3 == 0;
        t.b = tiny ? t.a + glm::vec3(small(rng), small(rng), 0.1f * small(rng)) : glm::vec3(pos(rng), pos(rng), depth(rng));
        t.c = tiny ? t.a + glm::vec3(small(rng), small(rng), 0.1f * small(rng)) : glm::vec3(pos(rng), pos(rng), depth(rng));
        t.colour = {unit(rng), unit(rng), unit(rng), i % 4 == 0 ? unit(rng) : 1.0f};
        tris.push_back(t);
      }
      Scene sse(100, 90, samples, floats, false), ref(100, 90, samples, floats, true);
      sse.draw(tris);
      ref.draw(tris);
      const p3d::Image a = sse.image(), b = ref.image();
      size_t first = 0;
      while (first < a.rgba.size() && a.rgba[first] == b.rgba[first]) first++;
      EXPECT_TRUE(a.rgba == b.rgba) << samples << "x" << (floats ? " float" : "") << ": first difference at byte "
                                    << first << " (pixel " << first / 4 % 100 << "," << first / 400 << "): "
                                    << (first < a.rgba.size() ? int(a.rgba[first]) : -1) << " against "
                                    << (first < b.rgba.size() ? int(b.rgba[first]) : -1);
      if (floats) EXPECT_TRUE(sse.floats().rgb == ref.floats().rgb) << samples << "x float";
    }
}

// The resolve returns a pixel whose samples are all equal as it is, without averaging them
// (targets.cpp): sound only if the average gives back every level. Each level v (all four
// channels) in a group of four pixels with equal samples (the shortcut) and in a group whose
// fourth pixel's samples differ (the average, for the other three): both must give v.
TEST(CpuRaster, ResolveOfEqualSamplesIsTheSample) {
  for (int samples : {2, 4, 8})
    for (bool reference : {false, true}) {
      p3d::cpu::Targets t;
      ASSERT_TRUE(p3d::cpu::allocateTargets(t, 8, 256, p3d::cpu::standardPattern(samples), false));
      std::fill(t.blockState.begin(), t.blockState.end(), uint8_t(0));  // every sample as written here
      for (int v = 0; v < 256; v++) {
        const int tile = v / p3d::cpu::kTile;
        const size_t row = size_t(v % p3d::cpu::kTile) * p3d::cpu::kTile;
        const uint32_t level = uint32_t(v) * 0x01010101u;
        for (int s = 0; s < samples; s++)
          for (int x = 0; x < 8; x++)
            t.colour8At(tile)[size_t(s) * t.planeSize() + row + size_t(x)] = x == 7 ? (s % 2 ? ~0u : 0u) : level;
        t.dirty[size_t(tile)] = 1;
      }
      for (int tile = 0; tile < t.tiles(); tile++) p3d::cpu::resolveTile(t, tile, reference);
      for (int v = 0; v < 256; v++)
        for (int x = 0; x < 7; x++)
          ASSERT_EQ(t.picture8[size_t(v) * 8 + size_t(x)], uint32_t(v) * 0x01010101u)
              << samples << "x, level " << v << ", pixel " << x << (x < 4 ? " (equal samples)" : " (averaged)");
    }
}

}  // namespace
