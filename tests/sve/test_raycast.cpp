// test_raycast.cpp - the ray-cast reference of speed-vs-error on its own (hand-computed
// pixels, the silhouette's area), against the independent rasterising reference of the pixel
// tests, and sphereDetailAuto()'s rules. No GL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "chapter_scenes.h"
#include "core/auto_detail.h"
#include "p3d_reference.h"
#include "processing.h"
#include "raycast_reference.h"
#include "recording_renderer.h"
#include "sve_scenes.h"

namespace rc = p3d::raycast;

namespace {

// A 401 x 301 sketch: the view axis runs through pixel (200, 150)'s centre, and so through the
// centre of a sphere at (200.5, 150.5, 0). That ray hits its front pole, where N = V = (0,0,1).
rc::SceneSpec poleScene(int model, double shininess) {
  rc::SceneSpec s;
  s.width = 401;
  s.height = 301;
  rc::LightSpec l;
  l.kind = rc::LightSpec::Directional;
  // L = -d = (sin 60, 0, cos 60): N.L = 0.5 at the pole.
  l.xyz = {-std::sqrt(0.75), 0, -0.5};
  l.specular = {255, 255, 255};
  s.lights = {l};
  rc::SphereSpec sp;
  sp.centre = {200.5, 150.5, 0};
  sp.fill = sp.ambient = {255, 255, 255};
  sp.specular = {100, 100, 100};
  sp.shininess = shininess;
  sp.model = model;
  s.spheres = {sp};
  return s;
}

}  // namespace

TEST(Raycast, MaterialBytesTruncateLikeColorCalc) {
  EXPECT_EQ(rc::colorByte(255), 255);
  EXPECT_EQ(rc::colorByte(100), 100);
  EXPECT_EQ(rc::colorByte(127.5), 127);  // emissive's map(200, 0, 400, 0, 255)
  EXPECT_EQ(rc::colorByte(-3), 0);
  EXPECT_EQ(rc::colorByte(300), 255);
}

TEST(Raycast, PolePixelByHandPhongModel) {
  // diffuse 255 * (N.L = 0.5) = 127.5; Phong: R = 2 (N.L) N - L = (-sin 60, 0, 0.5),
  // R.V = 0.5, 0.5^2 = 0.25, times k_s = 100: 25. Sum 152.5 in every channel.
  const rc::Image img = rc::render(poleScene(rc::kPhong, 2));
  ASSERT_EQ(img.sphereAt(200, 150), 0);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(img.at(200, 150)[k], 152.5, 1e-9);
}

TEST(Raycast, PolePixelByHandBlinnAndProcessing) {
  // H = normalize(L + V) is 30 degrees from N: N.H = cos 30, (cos 30)^2 = 0.75: 127.5 + 75.
  for (int model : {rc::kBlinn, rc::kProcessing}) {
    const rc::Image img = rc::render(poleScene(model, 2));
    for (int k = 0; k < 3; k++) EXPECT_NEAR(img.at(200, 150)[k], 202.5, 1e-9) << "model " << model;
  }
}

TEST(Raycast, PolePixelByHandPointLightWithFalloff) {
  // A point light on the view axis 100 px in front of the pole (eye-space distance 100):
  // N.L = 1, falloff 1 / (1 + 0.01 * 100) = 0.5: 255 * 0.5 = 127.5 (no lightSpecular).
  rc::SceneSpec s = poleScene(rc::kProcessing, 1);
  rc::LightSpec p;
  p.kind = rc::LightSpec::Point;
  p.xyz = {200.5, 150.5, 200};  // the pole is at z = 100 (radius 100)
  p.falloff = {1, 0.01, 0};
  s.lights = {p};
  const rc::Image img = rc::render(s);
  for (int k = 0; k < 3; k++) EXPECT_NEAR(img.at(200, 150)[k], 127.5, 1e-9);
}

TEST(Raycast, SilhouetteAreaIsPiRSquaredOnScreen) {
  // Centred on the view axis the outline is a circle of radius f r / sqrt(D^2 - r^2), f = eyeZ
  // = 150 / tan 30 = 259.81 px, D = eyeZ: 108.25 px for r = 100, 63.87 px for r = 60.
  for (double r : {60.0, 100.0}) {
    rc::SceneSpec s;
    rc::SphereSpec sp;
    sp.radius = r;
    s.spheres = {sp};
    const double f = rc::eyeZ(300), rPx = f * r / std::sqrt(f * f - r * r);
    EXPECT_NEAR(rc::projectedRadius(s, sp), rPx, 1e-9);
    const rc::Image img = rc::render(s);
    long covered = 0;
    for (int v : img.sphere) covered += v >= 0;
    // Counting pixel centres inside a circle misses its area by O(perimeter) at most and by
    // far less on average; 0.3 % is about a fifth of the perimeter's pixels.
    EXPECT_NEAR(double(covered), M_PI * rPx * rPx, 0.003 * M_PI * rPx * rPx) << "r = " << r;
  }
}

TEST(Raycast, AgreesWithTheRasterisingReferenceAtHighDetail) {
  // tests/reference (written independently: Processing's mesh rasterised per pixel centre)
  // under Phong shading at detail 200: the parallax error is ~90 (pi/200)^2 = 0.02 levels, so
  // the two references must agree to a tenth of a level inside the silhouette.
  p3dref::Scene ref = p3dpixels::shininessScene(p3dpixels::at("shininess", 200, 150));
  ref.spheres[0].detailU = ref.spheres[0].detailV = 200;
  ref.spheres[0].material.method = p3dref::ShadingMethod::Phong;
  const p3dref::Image raster = p3dref::render(ref);
  rc::SceneSpec s;
  for (const auto& sc : p3d::sve::chapterScenes())
    if (sc.name == "shininess") s = sc;
  const rc::Image ray = rc::render(s);
  double sum = 0, worst = 0;
  long n = 0, mismatch = 0;
  for (int y = 0; y < 300; y++)
    for (int x = 0; x < 400; x++) {
      const auto& p = raster.at(x, y);
      mismatch += p.covered != (ray.sphereAt(x, y) >= 0);
      if (!p.interior || ray.sphereAt(x, y) < 0) continue;
      for (int k = 0; k < 3; k++) {
        const double e = std::abs(p.exact[k] - ray.at(x, y)[k]);
        sum += e * e, n++, worst = std::max(worst, e);
      }
    }
  std::printf("ray-cast vs rasterised reference: RMSE %.4f, max %.4f levels, %ld pixels of coverage mismatch\n",
              n ? std::sqrt(sum / n) : 0.0, worst, mismatch);
  EXPECT_LE(mismatch, 20);  // the chords are 0.013 px inside the outline at detail 200
  ASSERT_GT(n, 30000);
  EXPECT_LT(std::sqrt(sum / n), 0.1);
  EXPECT_LT(worst, 1.0);
}

TEST(AutoDetail, PhongShadingOfTheChapterSphereByHand) {
  // Phong shading: 160 (pi/d)^2 <= sqrt(0.5^2 - 1/12) = 0.40825 -> d >= 62.19 -> 63; the
  // silhouette rule (108.25 px, sagitta 0.5 px) asks only 33.
  EXPECT_EQ(p3d::autoSphereDetail(108.25, p3d::ShadingMethod::Phong, 0.5), 63);
  // A tiny sphere: the shading rule still holds (the error inside does not depend on size).
  EXPECT_EQ(p3d::autoSphereDetail(2, p3d::ShadingMethod::Phong, 0.5), 63);
  // A huge one: the silhouette decides: pi / acos(1 - 0.5 / 2000) = pi / 0.022361 = 140.5 -> 141.
  EXPECT_EQ(p3d::autoSphereDetail(2000, p3d::ShadingMethod::Phong, 0.5), 141);
  // Flat shading cannot reach half a level under the cap: capped and said so.
  bool capped = false;
  EXPECT_EQ(p3d::autoSphereDetail(108.25, p3d::ShadingMethod::Flat, 0.5, 0, &capped), p3d::kAutoDetailMax);
  EXPECT_TRUE(capped);
  // Gouraud needs more for a steep highlight than without one.
  EXPECT_GT(p3d::autoSphereDetail(108, p3d::ShadingMethod::Gouraud, 0.5, 3.0),
            p3d::autoSphereDetail(108, p3d::ShadingMethod::Gouraud, 0.5, 0.0));
  // A looser target never asks for more.
  EXPECT_LE(p3d::autoSphereDetail(108, p3d::ShadingMethod::Gouraud, 2.0),
            p3d::autoSphereDetail(108, p3d::ShadingMethod::Gouraud, 0.5));
  // The eye inside the sphere: as fine as allowed, no NaN.
  EXPECT_EQ(p3d::autoSphereDetail(INFINITY, p3d::ShadingMethod::Phong, 0.5), p3d::kAutoDetailMax);
  // NaN size (unknown) and NaN target (the default): the shading rule alone.
  EXPECT_EQ(p3d::autoSphereDetail(NAN, p3d::ShadingMethod::Phong, NAN), 63);
}

TEST(AutoDetail, ProcessingsDefaultIsUntouchedAndSphereDetailEndsAuto) {
  auto* rec = p3d::fake::freshSketch();
  sphere(50);  // never opted in: Processing's lazy 30 x 30
  ASSERT_EQ(rec->draws.size(), 1u);
  EXPECT_EQ(rec->draws[0].mesh->triangleCount(), p3d::sphereMesh(30, 30).triangleCount());
  shadingMethod(PHONG_SHADING);
  sphereDetailAuto();
  translate(200, 150, 0);
  sphere(100);  // 108 px on screen under Phong shading: 63
  EXPECT_EQ(p3d::lastAutoSphereDetail(), 63);
  EXPECT_EQ(rec->draws[1].mesh->triangleCount(), p3d::sphereMesh(63, 63).triangleCount());
  sphereDetail(12);  // a fixed detail ends it
  sphere(100);
  EXPECT_EQ(rec->draws[2].mesh->triangleCount(), p3d::sphereMesh(12, 12).triangleCount());
}

TEST(AutoDetail, BadTargetsSayOnceAndUseADefault) {
  p3d::fake::freshSketch();
  testing::internal::CaptureStderr();
  sphereDetailAuto(NAN);
  sphereDetailAuto(-1);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("sphereDetailAuto(nan): the error must be a positive number of levels; using 0.5"), std::string::npos) << err;
  EXPECT_EQ(err.find("sphereDetailAuto(-1"), std::string::npos) << "one message per cause: " << err;
  EXPECT_FLOAT_EQ(p3d::ctx().state.sphereAutoTarget, 0.5f);
}
