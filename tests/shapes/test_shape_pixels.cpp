// test_shape_pixels.cpp - beginShape()/line()/point() rendered headless (shape_scene.cpp, one
// case per run, single-sampled) against values worked out by hand from P3D's rules
// (Processing 4's lighting, LightVert.glsl): nothing here comes from the renderer under test.
//
// Set P3D_PIXELS_KEEP=<dir> to keep every case's PNG and log there.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/png_io.h"

namespace fs = std::filesystem;

namespace {

struct SceneRun {
  p3d::Image img;
  std::string log;
  int rc = -1;
  const uint8_t* at(int x, int y) const { return &img.rgba[(size_t(y) * img.width + x) * 4]; }
};

fs::path tempDir() {
  static fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "p3d-shapes-XXXXXX").string();
    if (!mkdtemp(t.data())) return fs::temp_directory_path();
    return fs::path(t);
  }();
  return dir;
}

// Runs the scene sketch for `scene` headless; `renderer` ("cpu", "gl" or "" for the default)
// is passed as --renderer.
SceneRun run(const std::string& scene, int frames = 1, const std::string& renderer = "") {
  SceneRun r;
  std::string tag = scene + (renderer.empty() ? "" : "-" + renderer);
  fs::path png = tempDir() / (tag + ".png"), log = tempDir() / (tag + ".log");
  std::string cmd = "cd '" + tempDir().string() + "' && SHAPE_CASE=" + scene + " '" P3D_SHAPE_SCENE +
                    "' --headless" + (renderer.empty() ? "" : " --renderer " + renderer) + " --frames " +
                    std::to_string(frames) + " --out '" + png.string() + "' > '" + log.string() + "' 2>&1";
  int st = std::system(cmd.c_str());
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.log = ss.str();
  std::string err;
  if (r.rc == 0 && !p3d::readPng(png.string(), r.img, err)) r.rc = -2;
  if (const char* keep = std::getenv("P3D_PIXELS_KEEP")) {
    fs::create_directories(keep);
    std::error_code ec;
    fs::copy_file(png, fs::path(keep) / png.filename(), fs::copy_options::overwrite_existing, ec);
  }
  return r;
}

#define ASSERT_RAN(r)                                       \
  ASSERT_EQ((r).rc, 0) << (r).log;                          \
  ASSERT_EQ((r).img.width, 200);                            \
  ASSERT_EQ((r).img.height, 150)

bool isRGB(const uint8_t* p, int r, int g, int b) { return p[0] == r && p[1] == g && p[2] == b; }
bool isBackground(const uint8_t* p) { return isRGB(p, 32, 32, 32); }

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1)) n++;
  return n;
}

// The lit quad's colour by P3D's lighting: ambient light 30 (ambient follows fill, so k_a = k_d),
// one white directional light d = (0.3, -0.4, -0.866), normal +z:
// c = k_d * (30/255 + max(0, N . -d/|d|)), in 0..255.
double litQuad(int kd) {
  double len = std::sqrt(0.3 * 0.3 + 0.4 * 0.4 + 0.866 * 0.866);
  return kd * (30.0 / 255 + 0.866 / len);
}

}  // namespace

TEST(ShapePixels, UnlitQuadIsTheFillExactly) {
  SceneRun r = run("unlit_quad");
  ASSERT_RAN(r);
  // Corners on whole pixel coordinates: exactly the centres 40.5..159.5 x 30.5..119.5 inside.
  int bad = 0;
  for (int y = 0; y < 150; y++)
    for (int x = 0; x < 200; x++) {
      bool in = x >= 40 && x < 160 && y >= 30 && y < 120;
      if (in ? !isRGB(r.at(x, y), 200, 120, 80) : !isBackground(r.at(x, y))) bad++;
    }
  EXPECT_EQ(bad, 0);
}

// Every shading method x specular model: the quad is planar with one normal and the light is
// directional, so all give the same diffuse colour (no lightSpecular: no highlight).
class LitQuad : public ::testing::TestWithParam<std::tuple<int, int, bool>> {};
TEST_P(LitQuad, MatchesTheHandComputedP3DValue) {
  auto [method, model, ccw] = GetParam();
  SceneRun r = run(std::string(ccw ? "ccw_quad_" : "lit_quad_") + std::to_string(method) + "_" + std::to_string(model));
  ASSERT_RAN(r);
  const double want[3] = {litQuad(200), litQuad(120), litQuad(80)};
  int bad = 0;
  for (int y = 30; y < 120; y++)
    for (int x = 40; x < 160; x++)
      for (int c = 0; c < 3; c++)
        if (std::fabs(r.at(x, y)[c] - want[c]) > 1.0) bad++;
  EXPECT_EQ(bad, 0) << "want " << want[0] << " " << want[1] << " " << want[2] << ", (100,75) is "
                    << int(r.at(100, 75)[0]) << " " << int(r.at(100, 75)[1]) << " " << int(r.at(100, 75)[2]);
}
INSTANTIATE_TEST_SUITE_P(Methods, LitQuad,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(0, 1, 2, 3, 4, 5),
                                            ::testing::Values(false)));
// Wound counter-clockwise: the auto normal is -z, the face is a back face, lit with -N = +z.
INSTANTIATE_TEST_SUITE_P(BackFace, LitQuad,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(0), ::testing::Values(true)));

TEST(ShapePixels, ConcavePolygonUnderLightsShowsItsFill) {
  // lights(): k_a 0.5 + k_d 0.5 (N.L = 1 toward the camera) = k_d, with k_a = k_d (P3D's defaults).
  SceneRun r = run("lights_polygon");
  ASSERT_RAN(r);
  int filled = 0, bad = 0;
  for (int y = 0; y < 150; y++)
    for (int x = 0; x < 200; x++) {
      bool in = (x >= 40 && x < 160 && y >= 30 && y < 60) || (x >= 40 && x < 80 && y >= 60 && y < 120);
      const uint8_t* p = r.at(x, y);
      if (in) filled += std::abs(p[0] - 200) <= 1 && std::abs(p[1] - 120) <= 1 && std::abs(p[2] - 80) <= 1;
      else bad += !isBackground(p);
    }
  EXPECT_EQ(filled, 120 * 30 + 40 * 60);  // the L's area in pixels
  EXPECT_EQ(bad, 0);                      // the notch stays empty
}

TEST(ShapePixels, GouraudCentroidIsTheMeanOfTheVertexColours) {
  for (const char* scene : {"rgb_unlit", "rgb_lit"}) {
    SceneRun r = run(scene);
    ASSERT_RAN(r);
    // Centroid of (60.5,40.5) (140.5,60.5) (100.5,140.5) = (100.5, 80.5): pixel (100, 80).
    const uint8_t* p = r.at(100, 80);
    for (int c = 0; c < 3; c++) EXPECT_NEAR(p[c], 255.0 / 3, 1.0) << scene << " channel " << c;
    // Near a vertex its colour dominates: (62, 42) is mostly red.
    EXPECT_GT(r.at(62, 42)[0], 200) << scene;
  }
}

TEST(ShapePixels, LinesAreStrokeWeightPixelsWideAndUnlit) {
  for (int w : {1, 2, 4, 5, 10}) {
    SceneRun r = run("line_" + std::to_string(w));
    ASSERT_RAN(r);
    auto red = [&](int x, int y) { return isRGB(r.at(x, y), 255, 0, 0); };  // lights() on: still exact
    int across = 0, along = 0, vertical = 0, diagonal = 0;
    for (int y = 45; y < 100; y++) across += red(100, y);
    int row = 75;  // a row inside the horizontal line
    for (int x = 0; x < 200; x++) along += red(x, row);
    for (int x = 80; x < 120; x++) vertical += red(x, 25);
    for (int y = 85; y < 150; y++) diagonal += red(40, y);
    EXPECT_EQ(across, w) << "w " << w;                       // edges between pixel centres
    EXPECT_NEAR(along, 140, 1) << "w " << w;                 // from x = 30 to 170, no caps
    EXPECT_NEAR(vertical, w, 1) << "w " << w;                // odd w: edges on the centres
    EXPECT_NEAR(diagonal, w * std::sqrt(2.0), 1.0) << "w " << w;  // 45 degrees: w / cos 45
  }
}

TEST(ShapePixels, PointsAreOnePixelAndADiscOfTheWeight) {
  SceneRun r = run("points");
  ASSERT_RAN(r);
  auto green = [&](int x, int y) { return isRGB(r.at(x, y), 0, 255, 0); };
  int small = 0, disc = 0, want = 0;
  for (int y = 0; y < 150; y++)
    for (int x = 0; x < 200; x++) {
      if (x < 80) small += green(x, y);
      else disc += green(x, y);
      double dx = x + 0.5 - 120, dy = y + 0.5 - 80;
      want += dx * dx + dy * dy < 25;  // centres inside the disc of diameter 10 (none on it)
    }
  EXPECT_EQ(small, 1);
  EXPECT_TRUE(green(50, 40));
  EXPECT_EQ(disc, want);
  // By hand: centre offsets 0.5, 1.5, ... from (120, 80); rows |dy| = 0.5, 1.5 hold |dx| <= 4.5
  // (10 pixels), 2.5 and 3.5 hold |dx| <= 3.5 (8), 4.5 holds |dx| <= 1.5 (4): 2 x 40.
  EXPECT_EQ(want, 80);
}

TEST(ShapePixels, SquarePointsWithStrokeCapSquare) {
  SceneRun r = run("points_square");
  ASSERT_RAN(r);
  int disc = 0;
  for (int y = 0; y < 150; y++)
    for (int x = 80; x < 200; x++) disc += isRGB(r.at(x, y), 0, 255, 0);
  EXPECT_EQ(disc, 100);  // 115..125 x 75..85: centres 115.5 .. 124.5, 10 x 10
  EXPECT_TRUE(isRGB(r.at(115, 75), 0, 255, 0));  // a corner the disc leaves out
}

TEST(ShapePixels, ProjectiveApplyMatrix) {
  SceneRun p = run("projective"), ref = run("projective_ref");
  ASSERT_RAN(p);
  ASSERT_RAN(ref);
  int differ = 0, inside = 0;
  for (size_t i = 0; i < p.img.rgba.size(); i++) differ += p.img.rgba[i] != ref.img.rgba[i];
  for (int y = 0; y < 150; y++)
    for (int x = 0; x < 200; x++) inside += isRGB(p.at(x, y), 200, 120, 80);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(inside, 100 * 80);  // a 100 x 80 quad centred at (100, 75)
}

TEST(ShapePixels, OutlineClosesOnlyWithClose) {
  SceneRun closed = run("outline"), open = run("outline_open");
  ASSERT_RAN(closed);
  ASSERT_RAN(open);
  // Edges (40,30)-(160,30), (160,30)-(160,120), and with CLOSE (160,120)-(40,30).
  EXPECT_TRUE(isRGB(closed.at(100, 30), 255, 255, 255));
  EXPECT_TRUE(isRGB(open.at(100, 30), 255, 255, 255));
  EXPECT_TRUE(isRGB(closed.at(160, 75), 255, 255, 255));
  EXPECT_TRUE(isRGB(closed.at(100, 75), 255, 255, 255));  // on the closing edge (y = 30 + 0.75 (x - 40))
  EXPECT_TRUE(isBackground(open.at(100, 75)));
  EXPECT_TRUE(isBackground(closed.at(100, 50)));  // noFill(): inside stays empty
}

TEST(ShapePixels, ApplyMatrixEqualsTranslateAndRotate) {
  SceneRun ref = run("rot_ref"), app = run("rot_apply"), none = run("rot_none");
  ASSERT_RAN(ref);
  ASSERT_RAN(app);
  ASSERT_RAN(none);
  int differ = 0, turned = 0;
  for (size_t i = 0; i < ref.img.rgba.size(); i++) {
    differ += std::abs(ref.img.rgba[i] - app.img.rgba[i]) > 1;
    turned += ref.img.rgba[i] != none.img.rgba[i];
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(turned, 1000);  // the rotation shows (so the comparison can fail)
}

// Consecutive shapes are drawn as one batch in eye space (gl_immediate.h): fills first, then
// outlines, as P3D's flush. The picture must be the one shape-by-shape drawing gives.
TEST(ShapePixels, BatchedShapesLookTheSameAsSeparateDraws) {
  SceneRun joined = run("batch_joined"), split = run("batch_split");
  ASSERT_RAN(joined);
  ASSERT_RAN(split);
  int differ = 0, drawn = 0;
  for (size_t i = 0; i < joined.img.rgba.size(); i += 4) {
    differ += std::abs(joined.img.rgba[i] - split.img.rgba[i]) > 1 || std::abs(joined.img.rgba[i + 1] - split.img.rgba[i + 1]) > 1;
    drawn += joined.img.rgba[i] != 32;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(drawn, 10000);
}

// Issue 5: normal() n at one vertex and -n at another, so the interpolated normal shrinks
// through zero inside. Phong shading must renormalise it (each half exactly lit or dark, not a
// blend), Gouraud must blend the vertex colours, and no pixel may fall below the ambient floor.
// (The pixel centres of column 100 sit at the crossing, but float interpolation leaves a tiny
// non-zero normal there: the zero-length fallback itself is pinned by the next test.)
// Colours: left vertices N = +z: 200 (50/255 + 1) = 239.2; right vertices N = -z on a front
// face: only ambient, 200 * 50/255 = 39.2.
class VanishingNormals : public ::testing::TestWithParam<std::tuple<int, bool>> {};
TEST_P(VanishingNormals, StayFiniteAndFollowTheDocumentedFallback) {
  auto [method, gl] = GetParam();  // gl: the GL renderer named (the default headless is the CPU's)
  SceneRun r = run("vanish_" + std::to_string(method) + "_0", 1, gl ? "gl" : "");
  ASSERT_RAN(r);
  const double lit = 200 * (50.0 / 255 + 1), dark = 200 * 50.0 / 255;
  int bad = 0, below = 0;
  for (int y = 31; y < 119; y++)
    for (int x = 41; x < 160; x++) {
      double v = r.at(x, y)[0];
      below += v < dark - 1;
      double t = (x + 0.5 - 40.5) / 120;  // 0 at the left edge, 1 at the right
      double want;
      if (method == 0) want = lit;  // flat: the face normal (+z) for both triangles
      else if (method == 1) want = lit + (dark - lit) * t;  // Gouraud: colours interpolated
      else if (x != 100) want = t < 0.5 ? lit : dark;  // Phong: the sign of the normal decides
      else {
        // Column 100 holds t = 0.5: N interpolates to (0, 0, ~0). Fallback: the normal
        // toward the eye (p3d_phong.frag) gives nearly lit; a tiny non-zero N gives lit or dark.
        bad += !(v >= dark - 1 && v <= lit + 1);
        continue;
      }
      bad += std::fabs(v - want) > 1.0;
    }
  EXPECT_EQ(below, 0);
  EXPECT_EQ(bad, 0) << "(60,75) " << int(r.at(60, 75)[0]) << " (100,75) " << int(r.at(100, 75)[0]) << " (140,75) "
                    << int(r.at(140, 75)[0]);
  // The triangle below, normals +z, -z, +z: finite and between the two extremes everywhere.
  for (int y = 126; y < 144; y++)
    for (int x = 22; x < 58; x++) {
      double u = (y + 0.5 - 125) / 20, half = 20 * (1 - u);  // inside: |x - 40| < half
      if (std::fabs(x + 0.5 - 40) >= half - 1) continue;
      double v = r.at(x, y)[0];
      EXPECT_TRUE(v >= dark - 1 && v <= lit + 1) << x << "," << y << " = " << v;
    }
}
INSTANTIATE_TEST_SUITE_P(Methods, VanishingNormals,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(false, true)));

// Issue 5: a normal the modelview flattens to zero (normal(1, 0, 0) under scale(1, 1, 0)).
// Documented fallback (p3d_light.vert, p3d_phong.frag): the normal toward the eye, N = -P/|P|,
// so with L = +z the diffuse factor is -P.z / |P|. The default camera puts world (x, y, 0) at
// eye P = (x - 100, y - 75, -eyeZ), eyeZ = (150 / 2) / tan(30 deg). Without the fallback
// normalize(0) is NaN; llvmpipe's max(0, NaN) = 0 then silently drops the diffuse term
// (measured: every pixel 39, ambient only), which this test fails on.
TEST(ShapePixels, FlattenedNormalsFallBackToTheEye) {
  const double eyeZ = 75 / std::tan(M_PI / 6), dark = 200 * 50.0 / 255;
  auto lit = [&](double x, double y) {
    double px = x - 100, py = y - 75;
    return 200 * (50.0 / 255 + eyeZ / std::sqrt(px * px + py * py + eyeZ * eyeZ));
  };
  for (int method : {0, 1, 2}) {
    SceneRun r = run("flatnormal_" + std::to_string(method) + "_0");
    ASSERT_RAN(r);
    double lo = lit(40, 30), hi = lit(100, 75);  // the corners are the least lit
    int bad = 0;
    for (int y = 31; y < 119; y++)
      for (int x = 41; x < 159; x++) {
        double v = r.at(x, y)[0];
        if (method == 0) bad += std::fabs(v - 200 * (50.0 / 255 + 1)) > 1;  // the face normal: +z
        else if (method == 1) bad += !(v >= lo - 1 && v <= hi + 1 && v >= dark);  // vertex colours blended
        else bad += std::fabs(v - lit(x + 0.5, y + 0.5)) > 1;  // per pixel: exact
      }
    EXPECT_EQ(bad, 0) << "method " << method << ": (41,31) " << int(r.at(41, 31)[0]) << " (100,75) "
                      << int(r.at(100, 75)[0]);
  }
}

// Issue 5: three collinear or equal vertices draw nothing, under every shading method.
TEST(ShapePixels, DegenerateTrianglesDrawNothing) {
  for (int method : {0, 1, 2}) {
    for (const char* renderer : {"", "gl"}) {
      SceneRun r = run("degenerate_" + std::to_string(method) + "_0", 2, renderer);
      ASSERT_RAN(r);
      int drawn = 0;
      for (int y = 0; y < 150; y++)
        for (int x = 0; x < 200; x++) drawn += !isBackground(r.at(x, y));
      EXPECT_EQ(drawn, 0) << "method " << method << " " << renderer;
    }
  }
}

TEST(ShapePixels, BadInputGivesOneMessagePerCauseAndGoesOn) {
  SceneRun r = run("bad_input", 3);
  ASSERT_RAN(r);
  for (const char* m : {"vertex(): called outside beginShape()", "endShape(): called without beginShape()",
                        "beginShape(): called again before endShape()", "vertex(nan, 0, 0): the coordinates",
                        "beginShape(TRIANGLES) needs at least 3 vertices, got 2", "beginShape(12345): not a shape kind",
                        "beginShape(POLYGON) needs at least 3 vertices, got 0", "): a normal needs a finite direction",
                        "): the weight must be a positive number", "strokeWeight(1e+09): more than 1024 pixels",
                        "popStyle(): missing a pushStyle()", "applyMatrix(): every entry must be a finite number",
                        "line(0, 0, nan, 10, 10, 0): the coordinates", "point(inf, 0, 0): the coordinates"})
    EXPECT_EQ(count(r.log, m), 1) << m << "\n" << r.log;
  EXPECT_TRUE(isRGB(r.at(100, 75), 200, 120, 80));  // the quad after the bad calls is drawn
}
