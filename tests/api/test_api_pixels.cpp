// test_api_pixels.cpp - the 2D primitives, colour modes, depth hints and pixels[] drawn headless
// (api_scene.cpp, one case a frame, single-sampled) against values worked out by hand from
// Processing's definitions: coverage from the primitive's outline computed here in double
// (P3D's point counts and angles, PGraphics's quadratic corners), colours from colorCalc's
// arithmetic and P3D's lighting. Nothing here comes from the renderer under test.
//
// Set P3D_PIXELS_KEEP=<dir> to keep every frame's PNG there.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "api_cases.h"
#include "core/png_io.h"

namespace fs = std::filesystem;

namespace {

constexpr int W = 200, H = 150;

struct Frame {
  p3d::Image img;
  const uint8_t* at(int x, int y) const { return &img.rgba[(size_t(y) * W + size_t(x)) * 4]; }
};

struct SketchRun {
  int rc = -1;
  std::string log;
  std::map<std::string, Frame> frames;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path tempDir() {
  static fs::path dir = [] {
    std::string t = (fs::temp_directory_path() / "p3d-api-XXXXXX").string();
    if (!mkdtemp(t.data())) return fs::temp_directory_path();
    return fs::path(t);
  }();
  return dir;
}

// Runs `exe` for `frames` frames, every frame saved, with `log` its output; `events` (if not
// empty) is the --events file's text.
SketchRun runFrames(const std::string& exe, int frames, const std::string& tag, const std::string& events = "") {
  SketchRun r;
  fs::path dir = tempDir() / tag;
  fs::create_directories(dir);
  fs::path log = dir / "log.txt";
  std::string ev;
  if (!events.empty()) {
    std::ofstream(dir / "events.txt") << events;
    ev = " --events events.txt";
  }
  std::string cmd = "cd '" + dir.string() + "' && '" + exe + "' --headless --frames " + std::to_string(frames) + ev +
                    " --out 'f-####.png' > '" + log.string() + "' 2>&1";
  int st = std::system(cmd.c_str());
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.log = slurp(log);
  return r;
}

// Frame n of a run in tempDir()/tag (read once).
const Frame& frame(SketchRun& r, int n, const std::string& tag = "scene") {
  const std::string key = std::to_string(n);
  auto it = r.frames.find(key);
  if (it != r.frames.end()) return it->second;
  char name[32];
  std::snprintf(name, sizeof name, "f-%04d.png", n);
  Frame f;
  std::string err;
  (void)p3d::readPng((tempDir() / tag / name).string(), f.img, err);
  if (const char* keep = std::getenv("P3D_PIXELS_KEEP")) {
    fs::create_directories(keep);
    std::error_code ec;
    const std::string label = tag == "scene" ? apiCaseName(n) : tag + "-" + std::to_string(n);
    fs::copy_file(tempDir() / tag / name, fs::path(keep) / ("api-" + label + ".png"), fs::copy_options::overwrite_existing, ec);
  }
  return r.frames.emplace(key, std::move(f)).first->second;
}

SketchRun& scene() {
  static SketchRun r = runFrames(P3D_API_SCENE, kApiCaseCount, "scene");
  return r;
}

const Frame& sceneFrame(const char* name) {
  SketchRun& r = scene();
  EXPECT_EQ(r.rc, 0) << r.log;
  const Frame& f = frame(r, apiCaseFrame(name));
  EXPECT_EQ(f.img.width, W) << name;
  EXPECT_EQ(f.img.height, H) << name;
  return f;
}

#define FRAME(var, name)               \
  const Frame& var = sceneFrame(name); \
  ASSERT_EQ(var.img.width, W)

bool isRGB(const uint8_t* p, int r, int g, int b, int tol = 0) {
  return std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
}
bool isBackground(const uint8_t* p) { return isRGB(p, 32, 32, 32); }
bool isFill(const uint8_t* p) { return isRGB(p, 200, 120, 80); }

// The test light of api_scene.cpp on a surface facing +z: k_d (30/255 + N . -d / |d|), in levels.
double litLevel(int kd) {
  const double len = std::sqrt(0.3 * 0.3 + 0.4 * 0.4 + 0.866 * 0.866);
  return kd * (30.0 / 255 + 0.866 / len);
}

// A closed outline in pixel coordinates (double), and whether a point is inside (even-odd).
using Outline = std::vector<std::pair<double, double>>;

bool inside(const Outline& o, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) {
    const auto [xi, yi] = o[i];
    const auto [xj, yj] = o[j];
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

double distanceToOutline(const Outline& o, double x, double y) {
  double best = 1e300;
  for (size_t i = 0, j = o.size() - 1; i < o.size(); j = i++) {
    const double ax = o[j].first, ay = o[j].second, bx = o[i].first, by = o[i].second;
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0;
    t = std::fmax(0, std::fmin(1, t));
    best = std::fmin(best, std::hypot(x - (ax + t * dx), y - (ay + t * dy)));
  }
  return best;
}

// Pixels whose centre is inside `o` must have `in`, the others the background; pixel centres
// within `margin` of the outline (where float rounding may decide) are not judged.
int coverageErrors(const Frame& f, const Outline& o, const std::function<bool(const uint8_t*)>& in, double margin,
                   int* filled = nullptr) {
  int bad = 0, n = 0;
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      const double cx = x + 0.5, cy = y + 0.5;
      const bool want = inside(o, cx, cy);
      n += in(f.at(x, y));
      if (distanceToOutline(o, cx, cy) < margin) continue;
      if (want ? !in(f.at(x, y)) : !isBackground(f.at(x, y))) bad++;
    }
  if (filled) *filled = n;
  return bad;
}

Outline box(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

// P3D's ellipse outline (InGeometry.addEllipse): `accuracy` points at angles 0.5 degree times
// the integer part of a float accumulator stepping by 720 / accuracy; positions in double.
Outline p3dEllipse(double cx, double cy, double rx, double ry, int accuracy) {
  Outline o;
  const float inc = 720.0f / float(accuracy);
  float val = 0;
  for (int i = 0; i < accuracy; i++) {
    const double a = int(val) * 0.5 * M_PI / 180;
    o.push_back({cx + std::cos(a) * rx, cy + std::sin(a) * ry});
    val = std::fmod(val + inc, 720.0f);
  }
  return o;
}

// The accuracy P3D picks: min(200, max(20, (int)(2 pi |diagonal on screen| / 10))).
int accuracyFor(double w, double h) { return std::min(200, std::max(20, int(2 * M_PI * std::hypot(w, h) / 10))); }

}  // namespace

TEST(ApiPixels, SceneRunsSilently) {
  SketchRun& r = scene();
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.log, "");  // no message: none of the cases is bad input
}

TEST(ApiPixels, RectInEveryRectModeCoversItsBoxExactly) {
  // Corners on whole pixel coordinates: exactly the centres 40.5..159.5 x 30.5..119.5 inside.
  for (const char* name : {"rect_unlit", "rect_center", "rect_corners", "rect_radius", "quad"}) {
    FRAME(f, name);
    EXPECT_EQ(coverageErrors(f, box(40, 30, 160, 120), isFill, 0), 0) << name;
  }
}

TEST(ApiPixels, RectIsLitLikeAnyP3DShape) {
  FRAME(f, "rect_lit");
  int bad = 0;
  for (int y = 30; y < 120; y++)
    for (int x = 40; x < 160; x++)
      if (!isRGB(f.at(x, y), int(std::lround(litLevel(200))), int(std::lround(litLevel(120))),
                 int(std::lround(litLevel(80))), 1))
        bad++;
  EXPECT_EQ(bad, 0) << "want " << litLevel(200) << ", (100,75) is " << int(f.at(100, 75)[0]);
}

TEST(ApiPixels, SquareWithAStrokeHasAOnePixelOutline) {
  FRAME(f, "square_stroke");
  auto red = [&](int x, int y) { return isRGB(f.at(x, y), 255, 0, 0); };
  int row = 0, column = 0;
  for (int x = 40; x < 150; x++) row += red(x, 75);
  for (int y = 20; y < 130; y++) column += red(95, y);
  EXPECT_EQ(row, 2);     // the left and right sides, one pixel each
  EXPECT_EQ(column, 2);  // the top and bottom
  EXPECT_TRUE(isFill(f.at(95, 75)));
  EXPECT_TRUE(isBackground(f.at(30, 75)));
}

TEST(ApiPixels, RoundedRectHasQuadraticCorners) {
  // rect(40, 30, 120, 90, 30): each corner is PGraphics's quadraticVertex from (x2 - r, y1)
  // via the corner to (x2, y1 + r), i.e. B(t) = (1-t)^2 P0 + 2t(1-t) C + t^2 P1, drawn with
  // bezierDetail 20 segments.
  const double x1 = 40, y1 = 30, x2 = 160, y2 = 120, r = 30;
  Outline o;
  auto corner = [&](double p0x, double p0y, double cx, double cy, double p1x, double p1y) {
    for (int k = 0; k <= 20; k++) {
      const double t = k / 20.0;
      o.push_back({(1 - t) * (1 - t) * p0x + 2 * t * (1 - t) * cx + t * t * p1x,
                   (1 - t) * (1 - t) * p0y + 2 * t * (1 - t) * cy + t * t * p1y});
    }
  };
  corner(x2 - r, y1, x2, y1, x2, y1 + r);
  corner(x2, y2 - r, x2, y2, x2 - r, y2);
  corner(x1 + r, y2, x1, y2, x1, y2 - r);
  corner(x1, y1 + r, x1, y1, x1 + r, y1);
  FRAME(f, "rect_rounded");
  EXPECT_EQ(coverageErrors(f, o, isFill, 0.01), 0);
  EXPECT_TRUE(isBackground(f.at(41, 31)));  // the cut corner
  EXPECT_TRUE(isFill(f.at(50, 75)));
}

TEST(ApiPixels, EllipseHasP3DsPointCountAndCoverage) {
  // ellipse(100, 75, 100, 60): its box (50, 45)-(150, 105) on screen, diagonal 116.6 pixels:
  // (int)(2 pi 116.6 / 10) = 73 points.
  const int n = accuracyFor(100, 60);
  EXPECT_EQ(n, 73);
  const Outline o = p3dEllipse(100, 75, 50, 30, n);
  FRAME(f, "ellipse_unlit");
  int filled = 0;
  EXPECT_EQ(coverageErrors(f, o, isFill, 0.01, &filled), 0);
  // ... a 73-gon inscribed in the ellipse: within 0.5 % of pi a b = 4712.4 pixels
  EXPECT_NEAR(filled, M_PI * 50 * 30, 0.005 * M_PI * 50 * 30);
  // ... and not the 20-point minimum, which would leave out visibly more (1.6 % of the area)
  EXPECT_GT(coverageErrors(f, p3dEllipse(100, 75, 50, 30, 20), isFill, 0.01), 10);
}

TEST(ApiPixels, EllipseIsLitWithTheCurrentNormal) {
  FRAME(f, "ellipse_lit");
  EXPECT_TRUE(isRGB(f.at(100, 75), int(std::lround(litLevel(200))), int(std::lround(litLevel(120))),
                    int(std::lround(litLevel(80))), 1))
      << int(f.at(100, 75)[0]) << " " << int(f.at(100, 75)[1]) << " " << int(f.at(100, 75)[2]);
  EXPECT_TRUE(isBackground(f.at(100, 40)));
}

TEST(ApiPixels, CircleInCornerMode) {
  FRAME(f, "circle_corner");
  EXPECT_EQ(coverageErrors(f, p3dEllipse(100, 75, 50, 50, accuracyFor(100, 100)), isFill, 0.01), 0);
}

TEST(ApiPixels, ArcsAreClockwiseOnScreenFromTheXAxis) {
  {
    FRAME(f, "arc_pie");  // 0 .. PI/2: the lower right quarter (y points down)
    EXPECT_TRUE(isFill(f.at(120, 95)));
    EXPECT_TRUE(isFill(f.at(139, 81)));   // 10 degrees below the x axis, radius 40
    EXPECT_TRUE(isBackground(f.at(80, 95)));
    EXPECT_TRUE(isBackground(f.at(120, 55)));
    EXPECT_TRUE(isBackground(f.at(139, 68)));  // 10 degrees above
  }
  {
    FRAME(f, "arc_negative");  // -PI/2 .. 0: moved by a turn, the upper right quarter
    EXPECT_TRUE(isFill(f.at(120, 55)));
    EXPECT_TRUE(isBackground(f.at(120, 95)));
    EXPECT_TRUE(isBackground(f.at(80, 55)));
  }
}

TEST(ApiPixels, TriangleCoversItsArea) {
  FRAME(f, "triangle");
  EXPECT_EQ(coverageErrors(f, {{40, 120}, {100, 30}, {160, 120}}, isFill, 0.01), 0);
}

TEST(ApiPixels, ColourModesGiveColorCalcsLevels) {
  {
    // HSB(120, 100, 100) is pure green; HSB(240, 50, 100): h = 2/3, which = 4, f ~ 0,
    // p = 0.5, t ~ 0.5: (int)(255 * 0.5) = 127 -> (127, 127, 255)
    FRAME(f, "hsb_fill");
    EXPECT_TRUE(isRGB(f.at(50, 75), 0, 255, 0));
    EXPECT_TRUE(isRGB(f.at(150, 75), 127, 127, 255));
  }
  {
    FRAME(f, "rgb1_fill");  // colorMode(RGB, 1): fill(1, 0.5, 0) -> (255, (int)127.5, 0)
    EXPECT_TRUE(isRGB(f.at(100, 75), 255, 127, 0));
  }
  {
    FRAME(f, "hex_background");
    EXPECT_TRUE(isRGB(f.at(3, 3), 0x33, 0x66, 0x99));
  }
  {
    FRAME(f, "background_alpha");  // background(200, 0): the canvas stays opaque
    EXPECT_TRUE(isRGB(f.at(3, 3), 200, 200, 200));
    EXPECT_EQ(f.at(3, 3)[3], 255);
  }
  {
    FRAME(f, "hex_fill_alpha");  // 0x80FF0000 over black: 255 * 128/255
    EXPECT_TRUE(isRGB(f.at(100, 75), 128, 0, 0, 1)) << int(f.at(100, 75)[0]);
  }
}

TEST(ApiPixels, DepthHints) {
  // The near red rect (z = 50) covers the far blue one (z = -50) on screen entirely: the
  // blue spans about (49.5, 35.3)-(150.5, 114.7), the red (18.7, 18.1)-(181.3, 131.9).
  {
    FRAME(f, "depth_default");
    EXPECT_TRUE(isRGB(f.at(100, 75), 255, 0, 0));
  }
  {
    FRAME(f, "depth_disabled");  // hint(DISABLE_DEPTH_TEST): the later blue is on top
    EXPECT_TRUE(isRGB(f.at(100, 75), 0, 0, 255));
    EXPECT_TRUE(isRGB(f.at(25, 75), 255, 0, 0));
  }
  {
    FRAME(f, "depth_mask");  // the red wrote no depth: the blue behind it shows
    EXPECT_TRUE(isRGB(f.at(100, 75), 0, 0, 255));
    EXPECT_TRUE(isRGB(f.at(25, 75), 255, 0, 0));
  }
}

TEST(ApiPixels, DepthSortDrawsTheFarShapeFirst) {
  // A red rect of alpha 128/255 at z = 20, drawn first, then an opaque blue one at z = -20
  // behind it. Blending is src a + dst (1 - a) with a = 128/255.
  const double a = 128.0 / 255;
  {
    // hint(ENABLE_DEPTH_SORT): blue is drawn first, red blends over it: (255 a, 0, 255 (1 - a))
    FRAME(f, "depth_sort");
    EXPECT_TRUE(isRGB(f.at(100, 75), int(std::lround(255 * a)), 0, int(std::lround(255 * (1 - a))), 1))
        << int(f.at(100, 75)[0]) << " " << int(f.at(100, 75)[1]) << " " << int(f.at(100, 75)[2]);
  }
  {
    // in the order drawn: red blends over the background (32) and hides the blue behind it
    FRAME(f, "depth_unsorted");
    const int r = int(std::lround(255 * a + 32 * (1 - a))), gb = int(std::lround(32 * (1 - a)));
    EXPECT_TRUE(isRGB(f.at(100, 75), r, gb, gb, 1))
        << int(f.at(100, 75)[0]) << " " << int(f.at(100, 75)[1]) << " " << int(f.at(100, 75)[2]);
    EXPECT_TRUE(isRGB(f.at(50, 75), 0, 0, 255));  // outside the red: blue
  }
}

TEST(ApiPixels, PixelsArrayRoundTrip) {
  {
    FRAME(f, "pixels_gradient");  // pixels[x + y * width] = color(x, y, 100), then a white rect
    int bad = 0;
    for (int y = 0; y < H; y++)
      for (int x = 0; x < W; x++) {
        const bool rect = x >= 90 && x < 110 && y >= 65 && y < 85;
        if (rect ? !isRGB(f.at(x, y), 255, 255, 255) : !isRGB(f.at(x, y), x, y, 100)) bad++;
      }
    EXPECT_EQ(bad, 0);
  }
  {
    FRAME(f, "pixels_set_get");  // get() read the red; set() wrote it at (150, 75) only
    EXPECT_TRUE(isRGB(f.at(150, 75), 255, 0, 0));
    EXPECT_TRUE(isBackground(f.at(151, 75)));
    EXPECT_TRUE(isBackground(f.at(150, 74)));
    EXPECT_TRUE(isRGB(f.at(50, 75), 255, 0, 0));
  }
}

TEST(ApiPixels, BezierIsFilledBetweenTheCurveAndItsChord) {
  // B(t) of (40,30) (180,30) (180,120) (40,120) with 20 segments, closed by the chord.
  Outline o;
  for (int k = 0; k <= 20; k++) {
    const double t = k / 20.0, u = 1 - t;
    o.push_back({u * u * u * 40 + 3 * u * u * t * 180 + 3 * u * t * t * 180 + t * t * t * 40,
                 u * u * u * 30 + 3 * u * u * t * 30 + 3 * u * t * t * 120 + t * t * t * 120});
  }
  FRAME(f, "bezier_fill");
  EXPECT_EQ(coverageErrors(f, o, isFill, 0.01), 0);
}

namespace {
// The colours that cover at least 2 % of the pixels that are not the background: the faces
// of a box, without its edge pixels (multisampled there).
std::vector<uint32_t> dominantColours(const p3d::Image& img, uint32_t background) {
  std::map<uint32_t, int> n;
  int total = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4) {
    const uint32_t c = (uint32_t(img.rgba[i]) << 16) | (uint32_t(img.rgba[i + 1]) << 8) | img.rgba[i + 2];
    if (c == background) continue;
    n[c]++;
    total++;
  }
  std::vector<uint32_t> out;
  for (auto [c, k] : n)
    if (k * 50 >= total) out.push_back(c);
  return out;
}
}  // namespace

TEST(ApiPixels, LiteralPortReadsMousePressedAsTheVariable) {
  // examples/press_to_light: `if (mousePressed) lights();` and `void mousePressed() { presses++; }`.
  // Pressed at frame 3, released at frame 6.
  SketchRun r = runFrames(P3D_PRESS_TO_LIGHT, 7, "press", "3 press LEFT\n6 release LEFT\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  const uint32_t bg = 0x333333;  // background(51)
  // Frame 2, not pressed: no lights, so every face is the fill exactly: HSB(0, 0.6, 1) in
  // colorMode(HSB, 8, 1, 1) is (255, (int)(255 * 0.4f), (int)(255 * 0.4f)) = (255, 101, 101).
  auto before = dominantColours(frame(r, 2, "press").img, bg);
  ASSERT_EQ(before.size(), 1u);
  EXPECT_EQ(before[0], 0xFF6565u);
  // Frame 4, pressed: lit, so the three visible faces have three shades; and the press called
  // mousePressed() once, which moved the hue on.
  auto during = dominantColours(frame(r, 4, "press").img, bg);
  EXPECT_EQ(during.size(), 3u);
  for (uint32_t c : during) EXPECT_NE(c, 0xFF6565u);
  // Frame 7, released: unlit again, in the next hue: HSB(1/8, 0.6, 1): which = 0.75, so
  // g = 1 - 0.6 (1 - 0.75) = 0.85: (255, 216, 101).
  auto after = dominantColours(frame(r, 7, "press").img, bg);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(after[0], 0xFFD865u);
}

TEST(ApiPixels, A2DSketchIsDrawnAsTheSameSketchInP3D) {
  SketchRun a = runFrames(P3D_API_SKETCH_2D, 1, "sketch2d");
  SketchRun b = runFrames(P3D_API_SKETCH_P3D, 1, "sketchp3d");
  ASSERT_EQ(a.rc, 0) << a.log;
  ASSERT_EQ(b.rc, 0) << b.log;
  const p3d::Image& ia = frame(a, 1, "sketch2d").img;
  const p3d::Image& ib = frame(b, 1, "sketchp3d").img;
  ASSERT_EQ(ia.width, W);
  EXPECT_TRUE(ia.rgba == ib.rgba);
  // The 2D one says once that its 6-pixel outline would have joined corners in Processing.
  auto count = [](const std::string& t, const std::string& w) {
    int n = 0;
    for (size_t i = t.find(w); i != std::string::npos; i = t.find(w, i + 1)) n++;
    return n;
  };
  EXPECT_EQ(count(a.log, "joins the corners of thick outlines"), 1) << a.log;
  EXPECT_EQ(count(b.log, "joins the corners"), 0) << b.log;
}
