// test_cpu_vertex.cpp - the C++ vertex pass (runtime/render/cpu_vertex.h) on single vertices
// whose lit colour and window position are worked out by hand: the viewport transform, 1/w,
// Lambert at normal incidence, Processing's highlight at its peak, falloff, the spot cone,
// the chapter's models against brdf.h, and degenerate input (zero normals, a light at the
// point, a vertex at the eye). tests/raycast compares it with the GL shader over 87 scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mesh.h"
#include "render/cpu_vertex.h"
#include "shading/brdf.h"

namespace {

using glm::vec3;
using glm::vec4;
using p3d::DrawCall;
using p3d::Light;
using p3d::LightKind;
using p3d::PassVertex;

constexpr int kW = 400, kH = 300;

// A mesh of the given vertices, each with its own normal (no triangles: the pass needs none).
p3d::Mesh points(const std::vector<vec3>& p, const std::vector<vec3>& n) {
  p3d::Mesh m;
  for (size_t i = 0; i < p.size(); i++) {
    m.positions.insert(m.positions.end(), {p[i].x, p[i].y, p[i].z});
    m.normals.insert(m.normals.end(), {n[i].x, n[i].y, n[i].z});
  }
  return m;
}

// Identity modelview and projection: clip = eye, w = 1.
DrawCall call(const p3d::Mesh& m) {
  DrawCall dc;
  dc.mesh = &m;
  dc.cullBackFaces = true;
  dc.material.specular = vec3(0);
  dc.material.ambient = vec3(0);
  return dc;
}

void addLight(DrawCall& dc, const Light& l) {
  dc.lights.enabled = true;
  dc.lights.light[size_t(dc.lights.count++)] = l;
}

Light directional(vec3 towardScene, vec3 diffuse, vec3 specular = vec3(0)) {
  Light l;
  l.kind = LightKind::Directional;
  l.position = vec4(0, 0, 0, 0);
  l.normal = towardScene;
  l.diffuse = diffuse;
  l.specular = specular;
  return l;
}

PassVertex one(const DrawCall& dc) {
  std::vector<PassVertex> out;
  p3d::cpuVertexPass(dc, kW, kH, nullptr, out);
  EXPECT_EQ(out.size(), 1u);
  return out.empty() ? PassVertex{} : out[0];
}

void expectColour(const PassVertex& v, vec3 want, float tol = 0.0f) {
  for (int c = 0; c < 3; c++) EXPECT_NEAR(v.colour[c], want[c], tol) << "channel " << c;
}

TEST(CpuVertexPass, UnlitIsTheFillAndTheViewportTransformIsExact) {
  p3d::Mesh m = points({{0.5f, -0.5f, 0.25f}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(0.2f, 0.4f, 0.6f, 0.8f);
  PassVertex v = one(dc);
  EXPECT_EQ(v.colour, dc.material.fill);
  // x = 0.5 * 200 + 200, y = -0.5 * 150 + 150, depth = 0.25 * 0.5 + 0.5, 1/w = 1: all exact.
  EXPECT_EQ(v.window, vec4(300.0f, 75.0f, 0.625f, 1.0f));
}

TEST(CpuVertexPass, PerspectiveDividesByW) {
  p3d::Mesh m = points({{1, 0.5f, -2}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  dc.projection = glm::mat4(1);
  dc.projection[2][3] = -1;  // w = -z
  dc.projection[3][3] = 0;
  PassVertex v = one(dc);
  // w = 2: ndc (0.5, 0.25, -1) -> (300, 187.5, 0), 1/w = 0.5.
  EXPECT_EQ(v.window, vec4(300.0f, 187.5f, 0.0f, 0.5f));
}

TEST(CpuVertexPass, LambertAtNormalIncidenceIsTheFillPlusEmissive) {
  p3d::Mesh m = points({{0, 0, -5}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(0.5f, 0.25f, 1.0f, 1.0f);
  dc.material.emissive = vec3(0.125f, 0, 0);
  addLight(dc, directional({0, 0, -1}, vec3(1)));
  PassVertex v = one(dc);
  expectColour(v, {0.625f, 0.25f, 1.0f});
  EXPECT_EQ(v.colour.a, 1.0f);
}

TEST(CpuVertexPass, ProcessingHighlightAtItsPeakIsKsTimesTheLight) {
  // P = (0, 0, -10): the view direction is +z, L = +z, so H = N and (N.H)^shine = 1 for any
  // shine; with kd 0.25 and ks 0.5 the colour is 0.25 + 0.5.
  p3d::Mesh m = points({{0, 0, -10}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(0.25f, 0.25f, 0.25f, 1);
  dc.material.specular = vec3(0.5f);
  dc.material.shininess = 200;
  addLight(dc, directional({0, 0, -1}, vec3(1), vec3(1)));
  expectColour(one(dc), vec3(0.75f), 1e-6f);
  // The light edge-on (L = +x): no Lambert, and H = normalize(x + z): with shine 4,
  // (N.H)^4 = (1/sqrt 2)^4 = 1/4, so ks / 4 (Processing has no N.L gate).
  dc.lights.light[0].normal = vec3(-1, 0, 0);
  dc.material.shininess = 4;
  expectColour(one(dc), vec3(0.125f), 1e-6f);
}

TEST(CpuVertexPass, FalloffAndAmbientOfAPointLight) {
  // A point light at the eye, the vertex 2 units in front facing it: L = N, d = 2, falloff
  // 1 / (1 + 0.5 d + 0.25 d^2) = 1/3, on both the diffuse and the ambient term.
  p3d::Mesh m = points({{0, 0, -2}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(0.9f, 0.6f, 0.3f, 1);
  dc.material.ambient = vec3(1.0f);
  Light l;
  l.kind = LightKind::Point;
  l.position = vec4(0, 0, 0, 1);
  l.diffuse = vec3(1);
  l.ambient = vec3(0.3f);
  l.falloff = vec3(1, 0.5f, 0.25f);
  addLight(dc, l);
  expectColour(one(dc), (vec3(0.9f, 0.6f, 0.3f) + vec3(0.3f)) / 3.0f, 1e-6f);
}

TEST(CpuVertexPass, SpotLightsNothingOutsideItsCone) {
  p3d::Mesh m = points({{0, 0, -2}, {3, 0, -2}}, {{0, 0, 1}, {0, 0, 1}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(1);
  Light l;
  l.kind = LightKind::Spot;
  l.position = vec4(0, 0, 0, 1);
  l.normal = vec3(0, 0, -1);
  l.diffuse = vec3(1);
  l.spotCos = std::cos(0.5f);  // 28.6 degrees
  l.spotExp = 2;
  addLight(dc, l);
  std::vector<PassVertex> out;
  p3d::cpuVertexPass(dc, kW, kH, nullptr, out);
  ASSERT_EQ(out.size(), 2u);
  expectColour(out[0], vec3(1), 1e-6f);  // on the axis: cos^2 0 = 1, N.L = 1
  expectColour(out[1], vec3(0));         // 56 degrees off the axis
}

TEST(CpuVertexPass, ChapterModelsAreBrdfH) {
  // N = +z, the light 60 degrees off it in x, the eye straight above (P on the -z axis).
  p3d::Mesh m = points({{0, 0, -4}}, {{0, 0, 1}});
  const vec3 L(std::sin(1.0471976f), 0, std::cos(1.0471976f)), N(0, 0, 1), V(0, 0, 1);
  DrawCall dc = call(m);
  dc.material.fill = vec4(0);
  dc.material.specular = vec3(1);
  dc.material.shininess = 20;
  dc.material.roughness = 0.3f;
  dc.material.iorN = vec3(0.2f, 0.9f, 1.1f);  // a conductor (gold-like) per channel
  dc.material.iorK = vec3(3.5f, 2.4f, 1.8f);
  addLight(dc, directional(-L, vec3(0), vec3(1)));
  vec3 H;
  ASSERT_TRUE(p3d::brdf::halfVector(L, V, H));
  dc.material.specularModel = p3d::SpecularModel::Phong;
  expectColour(one(dc), vec3(p3d::brdf::phong(glm::dot(p3d::brdf::reflect(L, N), V), 20.0f)), 1e-6f);
  dc.material.specularModel = p3d::SpecularModel::Blinn;
  expectColour(one(dc), vec3(p3d::brdf::blinnPhong(H.z, 20.0f)), 1e-6f);
  dc.material.specularModel = p3d::SpecularModel::BlinnGaussian;
  expectColour(one(dc), vec3(p3d::brdf::gaussian(H.z, 0.3f)), 1e-6f);
  dc.material.specularModel = p3d::SpecularModel::BlinnTrowbridgeReitz;
  expectColour(one(dc), vec3(p3d::brdf::trowbridgeReitz(H.z, 0.3f)), 1e-6f);
  dc.material.specularModel = p3d::SpecularModel::CookTorrance;
  vec3 ct;
  for (int c = 0; c < 3; c++)
    ct[c] = 3.14159265f * 0.5f * p3d::brdf::cookTorrance(N, L, V, 0.3f, dc.material.iorN[c], dc.material.iorK[c]);
  expectColour(one(dc), ct, 1e-5f);
  EXPECT_GT(ct.r, 0.0f);
  // The light below the surface: none of the chapter's models lights it.
  dc.lights.light[0].normal = vec3(0, 0, 1);
  expectColour(one(dc), vec3(0));
}

TEST(CpuVertexPass, DegenerateInputGivesNoNaN) {
  // A zero normal takes the direction toward the eye; a vertex at the eye has none either
  // (then +z). Both face the light along +z: the full fill.
  p3d::Mesh m = points({{0, 0, -2}, {0, 0, 0}}, {{0, 0, 0}, {0, 0, 0}});
  DrawCall dc = call(m);
  dc.material.fill = vec4(1, 0.5f, 0.25f, 1);
  addLight(dc, directional({0, 0, -1}, vec3(1)));
  std::vector<PassVertex> out;
  p3d::cpuVertexPass(dc, kW, kH, nullptr, out);
  ASSERT_EQ(out.size(), 2u);
  expectColour(out[0], vec3(1, 0.5f, 0.25f), 1e-6f);
  expectColour(out[1], vec3(1, 0.5f, 0.25f), 1e-6f);
  // A point light exactly at the vertex has no direction: no diffuse light, and no NaN.
  p3d::Mesh at = points({{1, 1, -3}}, {{0, 0, 1}});
  DrawCall dp = call(at);
  dp.material.fill = vec4(1);
  Light l;
  l.kind = LightKind::Point;
  l.position = vec4(1, 1, -3, 1);
  l.diffuse = vec3(1);
  addLight(dp, l);
  PassVertex v = one(dp);
  for (int c = 0; c < 4; c++) EXPECT_TRUE(std::isfinite(v.colour[c]));
  expectColour(v, vec3(0));
}

TEST(CpuVertexPass, ListedVerticesInTheirOrder) {
  p3d::Mesh m = points({{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}}, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  DrawCall dc = call(m);
  const std::vector<uint32_t> ids = {2, 0};
  std::vector<PassVertex> out;
  p3d::cpuVertexPass(dc, kW, kH, &ids, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].window.x, 400.0f);
  EXPECT_EQ(out[1].window.x, 0.0f);
}

TEST(CpuVertexPass, TakesGouraudAndUnlitOnly) {
  p3d::Mesh m = points({{0, 0, 0}}, {{0, 0, 1}});
  DrawCall dc = call(m);
  EXPECT_TRUE(p3d::cpuVertexPassTakes(dc));
  addLight(dc, directional({0, 0, -1}, vec3(1)));
  EXPECT_TRUE(p3d::cpuVertexPassTakes(dc));
  dc.material.shadingMethod = p3d::ShadingMethod::Phong;
  EXPECT_FALSE(p3d::cpuVertexPassTakes(dc));
  dc.material.shadingMethod = p3d::ShadingMethod::Flat;
  EXPECT_FALSE(p3d::cpuVertexPassTakes(dc));
  dc.mesh = nullptr;
  EXPECT_FALSE(p3d::cpuVertexPassTakes(dc));
}

}  // namespace
