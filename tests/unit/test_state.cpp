// State semantics of P3D (Processing 4's PGraphicsOpenGL), checked on the
// recorded draw calls: no GL involved.
#include <gtest/gtest.h>

#include <cmath>

#include "processing.h"
#include "recording_renderer.h"

using namespace p3d;
using p3d::fake::freshSketch;

namespace {
void expectVec(glm::vec3 a, glm::vec3 b, float tol = 1e-6f) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
const DrawCall& lastDraw(fake::RecordingRenderer* r) { return r->draws.back(); }
}  // namespace

TEST(Defaults, MaterialMatchesPGraphicsOpenGLDefaultSettings) {
  auto* r = freshSketch();
  sphere(10);
  const Material& m = lastDraw(r).material;
  expectVec(glm::vec3(m.fill), glm::vec3(1));
  expectVec(m.ambient, glm::vec3(1));
  expectVec(m.specular, glm::vec3(125 / 255.0f));
  expectVec(m.emissive, glm::vec3(0));
  EXPECT_EQ(m.shininess, 1.0f);
  EXPECT_TRUE(m.hasStroke);
  expectVec(glm::vec3(m.stroke), glm::vec3(0));
  EXPECT_FALSE(lastDraw(r).lights.enabled);  // lights are off until a light call
}

TEST(Defaults, FirstFrameClearsTo204AndLaterFramesOnlyDepth) {
  auto* r = freshSketch();
  EXPECT_EQ(r->beginClears, 1);
  EXPECT_NEAR(ctx().state.backgroundColor.r, 204 / 255.0f, 1e-6);
  ctx().endFrame();
  ctx().beginFrame();
  EXPECT_EQ(r->beginClears, 1);  // the colour buffer persists without background()
}

TEST(Color, QuantizationTruncatesLikeColorCalc) {
  for (int v = 0; v <= 255; v++) EXPECT_EQ(quantize8(float(v)), v / 255.0f) << v;  // round trip
  EXPECT_EQ(quantize8(127.5f), 127 / 255.0f);  // truncation, not rounding
  EXPECT_EQ(quantize8(-3), 0.0f);
  EXPECT_EQ(quantize8(300), 1.0f);
  EXPECT_EQ(quantize8(NAN), 0.0f);
}

TEST(Material, AmbientFollowsFillUntilAmbientIsCalledThenNever) {
  auto* r = freshSketch();
  fill(10, 20, 30);
  sphere(1);
  expectVec(lastDraw(r).material.ambient, glm::vec3(10, 20, 30) / 255.0f);
  ambient(0, 128, 0);
  fill(200);
  sphere(1);
  expectVec(lastDraw(r).material.ambient, glm::vec3(0, 128, 0) / 255.0f);
  expectVec(glm::vec3(lastDraw(r).material.fill), glm::vec3(200 / 255.0f));
  // The flag survives frames: fill() keeps leaving ambient alone.
  ctx().endFrame();
  ctx().beginFrame();
  fill(50);
  sphere(1);
  expectVec(lastDraw(r).material.ambient, glm::vec3(0, 128, 0) / 255.0f);
}

TEST(Material, StatePersistsAcrossFrames) {
  auto* r = freshSketch();
  specular(255, 0, 0);
  shininess(20);
  emissive(0, 9, 0);
  sphereDetail(12);
  ctx().endFrame();
  ctx().beginFrame();
  sphere(1);
  const auto& d = lastDraw(r);
  expectVec(d.material.specular, glm::vec3(1, 0, 0));
  EXPECT_EQ(d.material.shininess, 20);
  expectVec(d.material.emissive, glm::vec3(0, 9 / 255.0f, 0));
  EXPECT_EQ(d.mesh->vertexCount(), 2 * 12 + 11 * 13);
}

TEST(Lights, ResetEveryFrame) {
  auto* r = freshSketch();
  directionalLight(255, 255, 255, 0, 0, -1);
  lightSpecular(255, 255, 255);
  lightFalloff(1, 0.1f, 0);
  sphere(1);
  EXPECT_TRUE(lastDraw(r).lights.enabled);
  EXPECT_EQ(lastDraw(r).lights.count, 1);
  ctx().endFrame();
  ctx().beginFrame();
  sphere(1);
  EXPECT_FALSE(lastDraw(r).lights.enabled);
  EXPECT_EQ(lastDraw(r).lights.count, 0);
  expectVec(ctx().state.currentLightSpecular, glm::vec3(0));
  expectVec(ctx().state.currentFalloff, glm::vec3(1, 0, 0));
}

TEST(Lights, LightsIsHalfAmbientPlusHalfDirectionalTowardMinusZ) {
  auto* r = freshSketch();
  lightSpecular(255, 255, 255);
  lights();
  sphere(1);
  const LightSet& ls = lastDraw(r).lights;
  ASSERT_EQ(ls.count, 2);
  EXPECT_EQ(ls.light[0].kind, LightKind::Ambient);
  expectVec(ls.light[0].ambient, glm::vec3(0.5f));  // 127.5/255 exactly, not 128
  EXPECT_EQ(ls.light[1].kind, LightKind::Directional);
  expectVec(ls.light[1].diffuse, glm::vec3(0.5f));
  expectVec(ls.light[1].normal, glm::vec3(0, 0, -1));
  expectVec(ls.light[1].specular, glm::vec3(0));  // lights() resets lightSpecular first
}

TEST(Lights, LightSpecularAndFalloffAreCapturedAtCreation) {
  auto* r = freshSketch();
  pointLight(255, 255, 255, 0, 0, 0);  // before lightSpecular: no specular
  lightSpecular(255, 0, 0);
  lightFalloff(1, 0.5f, 0);
  pointLight(255, 255, 255, 0, 0, 0);
  directionalLight(255, 255, 255, 0, 0, -1);
  lightSpecular(0, 0, 255);  // changes nothing already created
  sphere(1);
  const LightSet& ls = lastDraw(r).lights;
  ASSERT_EQ(ls.count, 3);
  expectVec(ls.light[0].specular, glm::vec3(0));
  expectVec(ls.light[0].falloff, glm::vec3(1, 0, 0));
  expectVec(ls.light[1].specular, glm::vec3(1, 0, 0));
  expectVec(ls.light[1].falloff, glm::vec3(1, 0.5f, 0));
  expectVec(ls.light[2].specular, glm::vec3(1, 0, 0));
  expectVec(ls.light[2].falloff, glm::vec3(1, 0, 0));  // directional lights ignore falloff
}

TEST(Lights, FrozenInEyeSpaceWithTheModelviewAtCallTime) {
  auto* r = freshSketch(400, 300);
  const float eyeZ = 150.0f / std::tan(PI / 6);
  pointLight(255, 255, 255, 200, 150, 0);  // the screen centre on z = 0
  rotateY(HALF_PI);
  directionalLight(255, 255, 255, 0, 0, -1);  // rotated: now along -x in eye space
  translate(1000, 0, 0);                      // after the lights: moves neither
  sphere(1);
  const LightSet& ls = lastDraw(r).lights;
  ASSERT_EQ(ls.count, 2);
  expectVec(glm::vec3(ls.light[0].position), glm::vec3(0, 0, -eyeZ), 1e-3f);
  EXPECT_EQ(ls.light[0].position.w, 1.0f);
  expectVec(ls.light[1].normal, glm::vec3(-1, 0, 0), 1e-6f);
  EXPECT_EQ(ls.light[1].position.w, 0.0f);
}

TEST(Lights, NonUniformScaleSkewsDirectionsByTheInverseTranspose) {
  auto* r = freshSketch();
  scale(1, 2, 1);
  directionalLight(255, 255, 255, 1, 1, 0);
  sphere(1);
  // (M^-1)^T n = (1, 0.5, 0), normalised.
  expectVec(lastDraw(r).lights.light[0].normal, glm::normalize(glm::vec3(1, 0.5f, 0)), 1e-6f);
}

TEST(Lights, NinthLightIsIgnoredWithOneMessage) {
  auto* r = freshSketch();
  for (int frame = 0; frame < 3; frame++) {
    for (int i = 0; i < 9; i++) pointLight(10, 10, 10, 0, 0, 0);
    sphere(1);
    EXPECT_EQ(lastDraw(r).lights.count, 8);
    ctx().endFrame();
    ctx().beginFrame();
  }
  EXPECT_EQ(warnCount("lights:max"), 3);  // seen each frame, printed once (warnOnce)
}

TEST(Lights, ZeroDirectionGivesADarkLightNotNaN) {
  auto* r = freshSketch();
  directionalLight(255, 255, 255, 0, 0, 0);
  sphere(1);
  expectVec(lastDraw(r).lights.light[0].normal, glm::vec3(0));
  EXPECT_EQ(warnCount("directionalLight:direction"), 1);
}

TEST(Lights, SpotConeClampsTo90DegreesAndKeepsConcentration) {
  auto* r = freshSketch();
  spotLight(255, 255, 255, 0, 0, 0, 0, 0, -1, PI, 2);
  sphere(1);
  EXPECT_EQ(lastDraw(r).lights.light[0].spotCos, 0.0f);
  EXPECT_EQ(lastDraw(r).lights.light[0].spotExp, 2.0f);
}

TEST(Camera, DefaultIsATranslationAndTheProjectionFlipsY) {
  freshSketch(400, 300);
  const State& s = ctx().state;
  const float eyeZ = 150.0f / std::tan(PI / 6);  // (h/2) / tan(fov/2) = 259.8076
  EXPECT_NEAR(eyeZ, 259.8076f, 1e-3f);
  glm::mat4 expect(1);
  expect[3] = glm::vec4(-200, -150, -eyeZ, 1);
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++) EXPECT_NEAR(s.camera[c][r], expect[c][r], 1e-3f) << c << r;
  EXPECT_NEAR(s.projection[0][0], 2 * eyeZ / 400, 1e-5f);
  EXPECT_NEAR(s.projection[1][1], -std::sqrt(3.0f), 1e-5f);
  EXPECT_NEAR(s.projection[2][2], -101.0f / 99.0f, 1e-5f);
  EXPECT_NEAR(s.projection[3][2], -(20.0f / 99.0f) * eyeZ, 1e-3f);
  EXPECT_EQ(s.projection[2][3], -1.0f);
  // The z = 0 plane maps one unit to one pixel with (w/2, h/2) at the centre.
  glm::vec4 clip = s.projection * s.camera * glm::vec4(300, 150, 0, 1);
  EXPECT_NEAR((clip.x / clip.w + 1) * 200, 300, 1e-3f);
}

TEST(Camera, ModelviewResetsToTheCameraEachFrame) {
  freshSketch();
  translate(50, 0, 0);
  pushMatrix();
  ctx().endFrame();
  ctx().beginFrame();
  EXPECT_EQ(ctx().state.modelview, ctx().state.camera);
  EXPECT_TRUE(ctx().state.matrixStack.empty());
}

TEST(Transform, PopWithoutPushWarnsOnceAndKeepsTheMatrix) {
  freshSketch();
  translate(5, 0, 0);
  glm::mat4 before = ctx().state.modelview;
  for (int i = 0; i < 10; i++) popMatrix();
  EXPECT_EQ(ctx().state.modelview, before);
  EXPECT_EQ(warnCount("popMatrix:underflow"), 10);
}

TEST(Transform, NormalMatrixIsDefinedForFlatScalesAndKeepsOrientation) {
  glm::mat3 flat = normalMatrix(glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 0, 0),
                                          glm::vec4(0, 0, 0, 1)));
  expectVec(flat * glm::vec3(0.6f, 0, 0.8f), glm::vec3(0, 0, 0.8f));  // every normal becomes ±z
  glm::mat4 mirror(1);
  mirror[0][0] = -1;
  // Same direction as (M^-1)^T: the x component flips, nothing else.
  expectVec(normalMatrix(mirror) * glm::vec3(1, 1, 1), glm::vec3(-1, 1, 1));
}

TEST(Sphere, DefaultDetailIs30x30Lazily) {
  auto* r = freshSketch();
  EXPECT_EQ(ctx().state.sphereU, 0);
  sphere(50);
  EXPECT_EQ(ctx().state.sphereU, 30);
  EXPECT_EQ(lastDraw(r).mesh->vertexCount(), 959);
  EXPECT_EQ(lastDraw(r).mesh->triangleCount(), 1768);
}

TEST(Sphere, RadiusScalesPositionsButNotNormals) {
  auto* r = freshSketch();
  translate(200, 150, 0);
  sphere(100);
  const DrawCall& d = lastDraw(r);
  expectVec(glm::vec3(d.modelview[0]), glm::vec3(100, 0, 0));
  expectVec(d.normalMatrix * glm::vec3(0, 0, 1), glm::vec3(0, 0, 1));
  EXPECT_TRUE(d.cullBackFaces);  // the eye is outside and nothing is clipped
}

TEST(Sphere, ZeroRadiusDrawsNothing) {
  auto* r = freshSketch();
  sphere(0);
  EXPECT_TRUE(r->draws.empty());
}

TEST(Sphere, NoBackFaceCullingWhenTheEyeIsInsideOrNearPlaneClips) {
  auto* r = freshSketch(400, 300);
  translate(200, 150, 0);
  sphere(1000);  // contains the eye (at z = 259.8)
  EXPECT_FALSE(lastDraw(r).cullBackFaces);
  sphere(240);  // eye outside, but the sphere crosses the near plane (z = 233.8 in world)
  EXPECT_FALSE(lastDraw(r).cullBackFaces);
  sphere(200);
  EXPECT_TRUE(lastDraw(r).cullBackFaces);
  scale(-1, 1, 1);  // mirrored: the winding flips
  sphere(50);
  EXPECT_FALSE(lastDraw(r).cullBackFaces);
}

TEST(Box, UnitBoxScaledAndOutwardWithNegativeSizes) {
  auto* r = freshSketch();
  box(10, 20, -30);
  const DrawCall& d = lastDraw(r);
  EXPECT_EQ(d.mesh->triangleCount(), 12);
  EXPECT_EQ(d.mesh->vertexCount(), 24);
  expectVec(glm::vec3(d.modelview[2]), glm::vec3(0, 0, -30));
  // A +z face normal is flipped by the sign of d, as addBox does: it stays outward.
  expectVec(d.normalMatrix * glm::vec3(0, 0, 1), glm::vec3(0, 0, -1));
}

TEST(Style, NoFillAndNoStrokeDrawNothing) {
  auto* r = freshSketch();
  noFill();
  noStroke();
  sphere(10);
  box(10);
  EXPECT_TRUE(r->draws.empty());
}

TEST(Environment, SizeTwiceWarnsAndKeepsTheFirst) {
  freshSketch(400, 300);
  size(640, 480);
  EXPECT_EQ(width, 400);
  EXPECT_EQ(height, 300);
  EXPECT_EQ(warnCount("size:twice"), 1);
}

TEST(Environment, MapIsProcessingsFloatFormula) {
  EXPECT_FLOAT_EQ(map(0, 0, 400, 1, 500), 1);
  EXPECT_FLOAT_EQ(map(400, 0, 400, 1, 500), 500);
  EXPECT_FLOAT_EQ(map(200, 0, 400, 1, -1), 0);
  EXPECT_FLOAT_EQ(map(-100, 0, 400, 1, 500), 1 - 124.75f);  // no clamping, as in Processing
  EXPECT_EQ(constrain(5, 0, 3), 3);
  EXPECT_FLOAT_EQ(min(3, 2.5f), 2.5f);
  EXPECT_FLOAT_EQ(dist(0, 0, 3, 4), 5);
  EXPECT_FLOAT_EQ(lerp(2, 4, 0.25f), 2.5f);
  EXPECT_FLOAT_EQ(sq(3), 9);
  EXPECT_FLOAT_EQ(radians(180), PI);
}

TEST(Environment, InsertFrameZeroPads) {
  EXPECT_EQ(insertFrame("out/f-####.png", 7), "out/f-0007.png");
  EXPECT_EQ(insertFrame("f-##.png", 12345), "f-12345.png");
  EXPECT_EQ(insertFrame("plain.png", 3), "plain.png");
}
