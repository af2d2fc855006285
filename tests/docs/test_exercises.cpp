// test_exercises.cpp - the answers of the exercises at the end of the model and method pages
// (docs/shading/*.md) stay true: each is computed again here, from runtime/shading/brdf.h, from
// the chapter's formula as it is printed, or by running the example the exercise is about,
// and looked for on the English and the Japanese page. (The calculator lines of the answers
// are run by test_docs.cpp, like every command of the docs.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "core/png_io.h"
#include "markdown.h"
#include "shading/brdf.h"

namespace {

using namespace p3ddocs;
namespace brdf = p3d::brdf;

const double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180 / kPi; }
double rad(double deg) { return deg * kPi / 180; }

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The text of the page and of its Japanese translation; the answer must be on both.
void expectOnPage(const std::string& page, const std::string& answer) {
  for (const fs::path& p : {sourceDir() / page, sourceDir() / "docs/ja" / page.substr(5)}) {
    if (!fs::exists(p)) {
      ADD_FAILURE() << rel(p) << " is missing";
      continue;
    }
    EXPECT_NE(readFile(p).find(answer), std::string::npos) << rel(p) << " does not give the answer '" << answer << "'";
  }
}

// Half the peak of cos^n: the angle acos(0.5^(1/n)) in degrees.
double halfAngle(double n) { return deg(std::acos(std::pow(0.5, 1 / n))); }

TEST(Exercises, ProcessingSpecular) {
  // 1. specular.pde's default shininess 1: half at 60 degrees.
  EXPECT_NEAR(halfAngle(1), 60, 1e-9);
  expectOnPage("docs/shading/processing-specular.md", "**ξ = 60°**");
  // 2. shininess(500): cos = 0.5^(1/500), 3.02 degrees.
  expectOnPage("docs/shading/processing-specular.md", fmt("%.9f", std::pow(0.5, 1 / 500.0)));
  expectOnPage("docs/shading/processing-specular.md", "**ξ = " + fmt("%.2f", halfAngle(500)) + "°**");
  // 3. V = N, L 100 degrees from N: H is 50 degrees from N; P3D's ungated term times 255.
  const glm::dvec3 N(0, 0, 1), V = N, L(std::sin(rad(100)), 0, std::cos(rad(100)));
  glm::dvec3 H;
  ASSERT_TRUE(brdf::halfVector(L, V, H));
  const double sigma = brdf::blinnPhong(glm::dot(N, H), 1.0);
  EXPECT_NEAR(sigma, std::cos(rad(50)), 1e-12);
  expectOnPage("docs/shading/processing-specular.md", "**" + fmt("%.0f", 255 * sigma) + "**");
}

TEST(Exercises, Phong) {
  const char* page = "docs/shading/phong.md";
  // 1. Half-peak angles of fig13_03_phong's four exponents, each about half the last.
  std::string list;
  double last = 0;
  for (double n : {5.0, 20.0, 80.0, 320.0}) {
    const double a = halfAngle(n);
    if (last > 0) {
      EXPECT_NEAR(a / last, 0.5, 0.02) << "n = " << n;
    }
    list += std::string(list.empty() ? "" : ", ") + fmt("%.2f°", a);
    last = a;
  }
  expectOnPage(page, "**" + list + "**");
  // 2. Blinn's 4n matches Phong's n = 50 at gamma = 10 degrees better than any other multiple of 50.
  const double phong = brdf::phong(std::cos(rad(10)), 50.0);
  double best = 0, bestErr = 1e9;
  for (int k = 1; k <= 8; k++) {
    const double err = std::abs(brdf::blinnPhong(std::cos(rad(5)), 50.0 * k) - phong);
    if (err < bestErr) {
      bestErr = err;
      best = k;
    }
  }
  EXPECT_EQ(best, 4);
  EXPECT_LT(bestErr, 0.002);
  expectOnPage(page, "n′ = 4n = 200");
}

TEST(Exercises, Blinn) {
  const char* page = "docs/shading/blinn.md";
  // 1. n = 2/m^2 for m = 0.1, and the power and the Gaussian within 0.001 at cos = 0.995.
  const double m = 0.1, n = 2 / (m * m);
  EXPECT_NEAR(n, 200, 1e-9);
  EXPECT_NEAR(brdf::blinnPhong(0.995, n), brdf::gaussian(0.995, m), 0.001);
  expectOnPage(page, "**n = 2/m² = 200**");
  // 2. Trowbridge-Reitz below the Gaussian near the peak.
  EXPECT_LT(brdf::trowbridgeReitz(0.995, m), brdf::gaussian(0.995, m));
  expectOnPage(page, "**" + fmt("%.3f", brdf::trowbridgeReitz(0.995, m)) + "**");
  // 3. The ungated leak at n = 50, far below one level.
  const double leak = brdf::blinnPhong(std::cos(rad(50)), 50.0);
  EXPECT_LT(leak, 1 / 255.0);
  expectOnPage(page, "**" + fmt("%.1f", leak * 1e10) + " × 10⁻¹⁰**");
}

// The chapter's eq. 13.4 as printed, with its "-".
double fresnelAsPrinted(double theta1, double eta) {
  const double theta2 = std::asin(std::sin(theta1) / eta);
  const double rs = std::pow(std::sin(theta1 - theta2), 2) / std::pow(std::sin(theta1 + theta2), 2);
  const double rp = std::pow(std::tan(theta1 - theta2), 2) / std::pow(std::tan(theta1 + theta2), 2);
  return 0.5 * (rs - rp);
}

TEST(Exercises, CookTorrance) {
  const char* page = "docs/shading/cook-torrance.md";
  // 1. The off-specular peak: L at 45 degrees, V on the mirror side; the largest rho_s over
  //    whole degrees is at 75, and 45, 60, 75 grow.
  int peak = 0;
  double best = -1;
  for (int v = 0; v <= 89; v++) {
    const double r = brdf::cookTorranceAngles(45.0, double(v), 180.0, 0.3, 1.5, 0.0);
    if (r > best) {
      best = r;
      peak = v;
    }
  }
  EXPECT_EQ(peak, 75);
  const double r45 = brdf::cookTorranceAngles(45.0, 45.0, 180.0, 0.3, 1.5, 0.0);
  EXPECT_GT(best, 2 * r45);
  expectOnPage(page, "**" + std::to_string(peak) + "°**");
  // 2. The typo: (Rs - Rp)/2 at 45 degrees, and 0 head-on; the corrected value from brdf.h.
  const double typo = fresnelAsPrinted(rad(45), 1.5);
  expectOnPage(page, "**" + fmt("%.4f", typo) + "**");
  expectOnPage(page, "**" + fmt("%.4f", brdf::fresnelDielectric(std::cos(rad(45)), 1.5)) + "**");
  EXPECT_LT(std::abs(fresnelAsPrinted(1e-4, 1.5)), 1e-9);
  EXPECT_NEAR(brdf::fresnelDielectric(1.0, 1.5), 0.04, 1e-12);
  const double theta2 = deg(std::asin(std::sin(rad(45)) / 1.5));
  expectOnPage(page, fmt("%.2f°", theta2));
}

TEST(Exercises, FlatShading) {
  const char* page = "docs/shading/flat-shading.md";
  const int d = 12;
  const double off = 180.0 / d;  // half a facet of the equator
  expectOnPage(page, "**" + fmt("%.0f", off) + "°**");
  expectOnPage(page, "**" + fmt("%.3f", brdf::phong(std::cos(rad(2 * off)), 20.0)) + "**");
  auto triangles = [](int d) { return 2 * d * (d - 1); };
  expectOnPage(page, "= " + std::to_string(triangles(12)) + " ");
  expectOnPage(page, std::to_string(triangles(24)));
}

// The nearest vertex normal to a peak at a quad's centre of sphereDetail(d).
double worstDelta(int d) { return std::sqrt(std::pow(kPi / d, 2) + std::pow(kPi / (2 * d), 2)); }

TEST(Exercises, GouraudWorstCaseDetail) {
  const char* page = "docs/shading/gouraud-shading.md";
  int first = 0;
  for (int d = 3; d <= 256 && !first; d++)
    if (brdf::phong(std::cos(2 * worstDelta(d)), 60.0) >= 0.5) first = d;
  EXPECT_EQ(first, 47);
  expectOnPage(page, "**d = " + std::to_string(first) + "**");
  for (int d : {first - 1, first}) {
    expectOnPage(page, fmt("%.9f", std::cos(2 * worstDelta(d))));
    expectOnPage(page, fmt("δ = %.2f°", deg(worstDelta(d))));
  }
}

// fig13_09_gouraud_vs_phong: the brightest red of the left sphere at the details the answer
// names, from one headless run that presses UP up to each of them and saves the frame.
TEST(Exercises, GouraudHighlightInTheExample) {
  const fs::path dir = fs::temp_directory_path() / ("p3d-exercise-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // Frame 1: detail 10, Gouraud on the left; frame 2: s, Phong on the left; frame 3: s again;
  // then each next frame presses UP up to the next detail (10 + presses) and saves itself.
  const std::vector<int> details = {11, 19, 20, 47, 49, 50, 54, 59, 63, 87, 88, 89, 90, 91, 92,
                                    93, 94, 95, 96, 97, 98, 99, 100};
  std::string events = "1 save f1.png\n2 key s\n2 save f2.png\n3 key s\n3 save f3.png\n";
  std::map<int, int> frameOf;
  int frame = 3, detail = 10;
  for (int d : details) {
    frame++;
    for (; detail < d; detail++) events += std::to_string(frame) + " key UP\n";
    events += std::to_string(frame) + " save f" + std::to_string(frame) + ".png\n";
    frameOf[d] = frame;
  }
  {
    FILE* out = std::fopen((dir / "steps.events").c_str(), "w");
    ASSERT_NE(out, nullptr);
    std::fputs(events.c_str(), out);
    std::fclose(out);
  }
  const RunResult r = run("build/bin/fig13_09_gouraud_vs_phong --headless --mouse 420,60 --events steps.events --out last.png", dir);
  ASSERT_EQ(r.status, 0) << r.output;
  // The left sphere: centre (150, 175), radius 120 in the 600 x 350 window; rows 45..300 hold
  // no label.
  auto redMax = [&](int frame) {
    p3d::Image img;
    std::string error;
    EXPECT_TRUE(p3d::readPng((dir / ("f" + std::to_string(frame) + ".png")).string(), img, error)) << error;
    int best = 0;
    for (int y = 45; y < 300 && img.width == 600; y++)
      for (int x = 20; x < 280; x++) best = std::max<int>(best, img.rgba[(size_t(y) * img.width + x) * 4]);
    return best;
  };
  auto at = [&](int d) { return redMax(frameOf.at(d)); };
  const int gouraud10 = redMax(1), phong10 = redMax(2);
  EXPECT_EQ(redMax(3), gouraud10) << "s twice is back to the start";
  EXPECT_EQ(phong10, 255);
  EXPECT_LT(gouraud10, phong10 / 2) << "detail 10: Gouraud's brightest red";
  EXPECT_LE(at(11), 60);
  EXPECT_EQ(at(19), 255);
  EXPECT_LE(at(20), 130);
  // From 47 on at least half the peak (0.51 * 255) above the body (the worst case, answer 1;
  // the details sampled include the dimmest seen, 49 and 54); 255 at every detail from 88.
  for (int d : {47, 49, 50, 54, 59, 63}) EXPECT_GE(at(d), 0.51 * 255 + 20) << "detail " << d;
  EXPECT_LT(at(87), 255);
  for (int d = 88; d <= 100; d++) EXPECT_EQ(at(d), 255) << "detail " << d;
  const char* page = "docs/shading/gouraud-shading.md";
  expectOnPage(page, std::to_string(gouraud10) + " ");
  expectOnPage(page, "**88**");
  fs::remove_all(dir);
}

TEST(Exercises, PhongShading) {
  const char* page = "docs/shading/phong-shading.md";
  const double len = std::cos(rad(20));  // |(a + b)/2| for unit a, b 40 degrees apart
  expectOnPage(page, "**" + fmt("%.3f", len) + "**");
  expectOnPage(page, "**" + fmt("%.3f", brdf::blinnPhong(len, 50.0)) + "**");
}

}  // namespace
