// The shared lighting source (runtime/shading/lighting.h, the float code both renderers run,
// compiled here as C++) against the double-precision reference runtime/shading/brdf.h, an
// independent text: the same function at the same float inputs agrees to float rounding
// (times the function's condition number), and no input, adversarial ones included, makes
// NaN or Inf. Then Processing's per-light sum (shadeLight, shadePoint, lightFlags) against
// values derived by hand.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "brdf_test_util.h"
#include "shading/shade.h"

namespace {

namespace ref = p3d::brdf;
namespace sh = p3d::shading;

constexpr int kSamples = 200000;

// The float result `got` is right when it is within float rounding of the double reference
// (tol (|want| + floor), tol growing with the function's condition number `cond` at the
// input: a float input is already rounded), or equal to within a few ulps to the reference's
// own float evaluation (brdf.h in float, tested on its own in test_values / test_properties):
// where float's range decides (1/n overflowing, say), both texts meet the same limit.
struct Check {
  long fails = 0;
  std::string first;
  double tol = 2e-6, floor = 1e-6;
  template <typename... A>
  void near(const char* what, double got, double want, double wantFloat, double cond, A... args) {
    if (!std::isfinite(cond)) cond = 0;
    const double t = tol + 1.2e-7 * std::min(cond, 1e4);
    if (std::isfinite(got) && std::abs(got - want) <= t * (std::abs(want) + floor)) return;
    if (std::isfinite(got) && std::abs(got - wantFloat) <= 4.8e-7 * (std::abs(wantFloat) + floor)) return;
    if (fails++ < 5) {
      std::ostringstream s;
      s.precision(9);
      s << "  " << what << "(";
      ((s << double(args) << " "), ...);
      s << ") = " << got << ", reference " << want << " (in float " << wantFloat << ", condition " << cond << ")\n";
      first += s.str();
    }
  }
};

// The relative condition number of reference function f at x (brdftest::relCond), 0 where it
// cannot be estimated.
template <size_t N, typename F>
double cond(F f, std::array<double, N> x) {
  for (double v : x)
    if (!std::isfinite(v)) return 0;
  return brdftest::relCond<N>(f, x);
}

float uniform(std::mt19937& rng, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }

// A random cosine, a quarter of them adversarial.
float cosine(std::mt19937& rng, const std::vector<float>& adv) {
  return brdftest::sample<float>(rng, adv, [](std::mt19937& r) { return uniform(r, -1.0f, 1.0f); });
}

TEST(SharedLighting, FresnelMatchesReference) {
  std::mt19937 rng(1);
  const auto adv = brdftest::adversarial<float>();
  Check d, c;
  for (int i = 0; i < kSamples; i++) {
    float cs = cosine(rng, adv);
    float n = brdftest::sample<float>(rng, adv, [](std::mt19937& r) { return uniform(r, 0.2f, 4.0f); });
    float k = brdftest::sample<float>(rng, adv, [](std::mt19937& r) { return uniform(r, 0.0f, 8.0f); });
    auto fd = [](std::array<double, 2> x) { return ref::fresnelDielectric(x[0], x[1]); };
    auto fc = [](std::array<double, 3> x) { return ref::fresnelConductor(x[0], x[1], x[2]); };
    d.near("fresnelDielectric", sh::fresnelDielectric(cs, n), fd({cs, n}), ref::fresnelDielectric(cs, n),
           cond<2>(fd, {cs, n}), cs, n);
    c.near("fresnelConductor", sh::fresnelConductor(cs, n, k), fc({cs, n, k}), ref::fresnelConductor(cs, n, k),
           cond<3>(fc, {cs, n, k}), cs, n, k);
  }
  EXPECT_EQ(d.fails, 0) << d.first;
  EXPECT_EQ(c.fails, 0) << c.first;
  // The spec's landmarks (shading-math section 1), in float.
  EXPECT_NEAR(sh::fresnelDielectric(1.0f, 1.5f), 0.04, 1e-7);
  EXPECT_NEAR(sh::fresnelDielectric(0.707106781f, 1.5f), 0.050239911, 1e-7);
  EXPECT_EQ(sh::fresnelDielectric(0.0f, 1.5f), 1.0f);
  EXPECT_EQ(sh::fresnelDielectric(0.7f, 1.0f / 1.5f), 1.0f);  // total internal reflection
  EXPECT_NEAR(sh::fresnelConductor(1.0f, 0.350409f, 2.71406f), 0.84747828, 1e-6);
  EXPECT_EQ(sh::fresnelDielectric(0.5f, 1e20f), 1.0f);  // no n^2 formed: no Inf / Inf
}

TEST(SharedLighting, DistributionsMatchReference) {
  std::mt19937 rng(2);
  const auto adv = brdftest::adversarial<float>();
  Check b, g, t, geo;
  for (int i = 0; i < kSamples; i++) {
    float cs = cosine(rng, adv);
    float m = brdftest::sample<float>(rng, adv, [](std::mt19937& r) { return uniform(r, 0.01f, 2.0f); });
    auto fb = [](std::array<double, 2> x) { return ref::beckmann(x[0], x[1]); };
    auto fg = [](std::array<double, 2> x) { return ref::gaussian(x[0], x[1]); };
    auto ft = [](std::array<double, 2> x) { return ref::trowbridgeReitz(x[0], x[1]); };
    b.near("beckmann", sh::beckmann(cs, m), fb({cs, m}), ref::beckmann(cs, m), cond<2>(fb, {cs, m}), cs, m);
    g.near("gaussian", sh::gaussian(cs, m), fg({cs, m}), ref::gaussian(cs, m), cond<2>(fg, {cs, m}), cs, m);
    t.near("trowbridgeReitz", sh::trowbridgeReitz(cs, m), ft({cs, m}), ref::trowbridgeReitz(cs, m),
           cond<2>(ft, {cs, m}), cs, m);
    float c2 = cosine(rng, adv), c3 = cosine(rng, adv), c4 = cosine(rng, adv);
    auto fgeo = [](std::array<double, 4> x) { return ref::geometry(x[0], x[1], x[2], x[3]); };
    geo.near("geometry", sh::geometry(cs, c2, c3, c4), fgeo({cs, c2, c3, c4}), ref::geometry(cs, c2, c3, c4),
             cond<4>(fgeo, {cs, c2, c3, c4}), cs, c2, c3, c4);
  }
  EXPECT_EQ(b.fails, 0) << b.first;
  EXPECT_EQ(g.fails, 0) << g.first;
  EXPECT_EQ(t.fails, 0) << t.first;
  EXPECT_EQ(geo.fails, 0) << geo.first;
  EXPECT_NEAR(sh::beckmannNormalized(1.0f, 0.2f), 7.95774715, 1e-5);
  EXPECT_NEAR(sh::beckmannNormalized(0.9f, 0.5f), 0.759370812, 1e-6);
  EXPECT_EQ(sh::beckmann(1e-20f, 0.5f), 0.0f);
  EXPECT_EQ(sh::beckmann(0.0f, 0.5f), 0.0f);
  // L at 80 degrees, V = N: H at 40 degrees, N.H = V.H = cos 40.
  EXPECT_NEAR(sh::geometry(0.766044443f, 1.0f, 0.173648178f, 0.766044443f), 0.347296355, 1e-6);
}

TEST(SharedLighting, PowerTermsAndVectorsMatchReference) {
  std::mt19937 rng(3);
  const auto adv = brdftest::adversarial<float>();
  Check p;
  for (int i = 0; i < kSamples; i++) {
    float cs = cosine(rng, adv);
    float n = brdftest::sample<float>(rng, adv, [](std::mt19937& r) { return uniform(r, 0.0f, 500.0f); });
    auto fp = [](std::array<double, 2> x) { return ref::phong(x[0], x[1]); };
    p.near("phong", sh::phong(cs, n), fp({cs, n}), ref::phong(cs, n), cond<2>(fp, {cs, n}), cs, n);
  }
  EXPECT_EQ(p.fails, 0) << p.first;
  EXPECT_EQ(sh::phong(1.0f, 0.0f), 1.0f);
  EXPECT_EQ(sh::phong(0.0f, 0.0f), 1.0f);  // pow(0, 0) = 1, as C
  EXPECT_EQ(sh::phong(-0.5f, 10.0f), 0.0f);  // the base clamped first
  EXPECT_EQ(sh::phong(0.5f, 1e6f), 0.0f);    // underflow, not NaN
  glm::vec3 H;
  ASSERT_TRUE(sh::halfVector({1, 0, 0}, {0, 1, 0}, H));
  EXPECT_NEAR(H.x, 0.707106781, 1e-7);
  EXPECT_NEAR(H.y, 0.707106781, 1e-7);
  EXPECT_FALSE(sh::halfVector({1, 0, 0}, {-1, 0, 0}, H));
  EXPECT_EQ(H, glm::vec3(0));
}

TEST(SharedLighting, CookTorranceMatchesReference) {
  std::mt19937 rng(4);
  Check ct;
  ct.tol = 2e-4;  // dozens of operations on rounded directions (their x, y are not in `cond`)
  auto unit = [&](float zmin) {
    for (;;) {
      glm::vec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, zmin, 1));
      float l = glm::length(v);
      if (l > 0.1f && l <= 1) return v / l;
    }
  };
  for (int i = 0; i < kSamples / 4; i++) {
    glm::vec3 N(0, 0, 1), L = unit(-0.2f), V = unit(-0.2f);
    float m = uniform(rng, 0.05f, 1.0f), n = uniform(rng, 0.2f, 3.0f), k = i % 2 ? uniform(rng, 0.5f, 8.0f) : 0.0f;
    // As a function of the angles' cosines and the material (the directions are unit).
    auto f = [&](std::array<double, 5> x) {
      glm::dvec3 Ld(L.x, L.y, x[0]), Vd(V.x, V.y, x[1]);
      return ref::cookTorrance(glm::dvec3(N), Ld / glm::length(Ld), Vd / glm::length(Vd), x[2], x[3], x[4]);
    };
    std::array<double, 5> x = {L.z, V.z, m, n, k};
    ct.near("cookTorrance", sh::cookTorrance(N, L, V, m, n, k), f(x), ref::cookTorrance(N, L, V, m, n, k),
            cond<5>(f, x), L.x, L.z, V.x, V.z, m, n, k);
  }
  EXPECT_EQ(ct.fails, 0) << ct.first;
  // Spec 3.4: L at 45 degrees, V = N, m = 0.3, n = 1.5: 0.0103148311.
  const float s = std::sqrt(0.5f);
  EXPECT_NEAR(sh::cookTorrance({0, 0, 1}, {s, 0, s}, {0, 0, 1}, 0.3f, 1.5f, 0.0f), 0.0103148311, 2e-8);
  EXPECT_EQ(sh::cookTorrance({0, 0, 1}, {0, s, -s}, {0, 0, 1}, 0.3f, 1.5f, 0.0f), 0.0f);  // N.L < 0
  EXPECT_TRUE(std::isfinite(sh::cookTorrance({0, 0, 1}, {1, 0, 1e-7f}, {-1, 0, 1e-7f}, 0.3f, 1.5f, 0.0f)));
}

// Adversarial input never gives NaN or Inf (Cook-Torrance is capped where the model diverges).
TEST(SharedLighting, NeverNaNOrInf) {
  const auto adv = brdftest::adversarial<float>();
  long bad = 0;
  std::string first;
  auto check = [&](const char* what, float v, float a, float b) {
    if (std::isfinite(v)) return;
    if (bad++ < 5) first += std::string("  ") + what + "(" + std::to_string(a) + ", " + std::to_string(b) + ")\n";
  };
  for (float a : adv)
    for (float b : adv) {
      check("fresnelDielectric", sh::fresnelDielectric(a, b), a, b);
      for (float k : {0.0f, 1.0f, 1e30f}) check("fresnelConductor", sh::fresnelConductor(a, b, k), a, b);
      check("beckmann", sh::beckmann(a, b), a, b);
      check("gaussian", sh::gaussian(a, b), a, b);
      check("trowbridgeReitz", sh::trowbridgeReitz(a, b), a, b);
      check("phong", sh::phong(a, b), a, b);
      check("geometry", sh::geometry(a, b, a, b), a, b);
      check("geometry", sh::geometry(b, a, 1, a), a, b);
      if (std::isfinite(a) && std::isfinite(b)) check("safeNormalize", sh::safeNormalize({a, b, 0}).x, a, b);
    }
  EXPECT_EQ(bad, 0) << first;
}

// Processing's sum for one point, derived by hand. Eye at the origin; the point P = (0, 0, -100)
// with N = (0, 0, 1) facing the eye.
sh::MaterialParams plainMaterial() {
  sh::MaterialParams m{};
  m.kd = {0.5f, 0.25f, 1.0f, 1.0f};
  m.ka = {0.2f, 0.2f, 0.2f};
  m.ks = {0.5f, 0.5f, 0.5f};
  m.ke = {0.01f, 0.02f, 0.03f};
  m.shininess = 1;
  m.roughness = 0.3f;
  m.iorN = glm::vec3(1.5f);
  m.iorK = glm::vec3(0);
  m.specularModel = PROCESSING_SPECULAR;
  return m;
}

TEST(SharedLighting, ShadePointByHand) {
  const glm::vec3 P(0, 0, -100), N(0, 0, 1);
  sh::MaterialParams m = plainMaterial();
  // A directional light straight down -z: L = (0, 0, 1), N.L = 1, and Processing's half vector
  // normalize(L - P/|P|) = (0, 0, 1): N.H = 1, so every term is the light's colour.
  sh::LightParams d{};
  d.position = {0, 0, -1, 0};
  d.normal = {0, 0, -1};
  d.diffuse = {1, 1, 1};
  d.specular = {0.4f, 0.4f, 0.4f};
  d.falloff = {1, 0, 0};
  d.flags = sh::LIGHT_DIRECTIONAL | sh::LIGHT_DIFFUSE | sh::LIGHT_SPECULAR;
  glm::vec3 c = sh::shadePoint(m, &d, 1, false, P, N);
  // k_d 1 + k_s 0.4 + k_e
  EXPECT_NEAR(c.r, 0.5 + 0.5 * 0.4 + 0.01, 1e-6);
  EXPECT_NEAR(c.g, 0.25 + 0.5 * 0.4 + 0.02, 1e-6);
  EXPECT_NEAR(c.b, 1.0 + 0.5 * 0.4 + 0.03, 1e-6);
  // Only the terms the flags switch on: diffuse alone.
  d.flags = sh::LIGHT_DIRECTIONAL | sh::LIGHT_DIFFUSE;
  c = sh::shadePoint(m, &d, 1, false, P, N);
  EXPECT_NEAR(c.r, 0.5 + 0.01, 1e-6);
  // A point light 100 above the point, falloff 1 / (1 + 0.01 d) = 1/2, a spot along -y with
  // cos cutoff 0.5 and exponent 2 pointing at it: spot factor 1^2 = 1. L = (0, 1, 0): N.L = 0,
  // so no diffuse; Processing's specular has no N.L gate: H = normalize(L + (0, 0, 1)),
  // N.H = 1/sqrt(2), to the power 1 -> 0.7071. Ambient 0.3 * falloff.
  sh::LightParams s{};
  s.position = {0, 100, -100, 1};
  s.normal = {0, -1, 0};
  s.ambient = {0.3f, 0.3f, 0.3f};
  s.diffuse = {1, 1, 1};
  s.specular = {1, 1, 1};
  s.falloff = {1, 0.01f, 0};
  s.spotCos = 0.5f;
  s.spotExp = 2;
  s.flags = sh::LIGHT_AMBIENT | sh::LIGHT_DIFFUSE | sh::LIGHT_SPECULAR | sh::LIGHT_FALLOFF | sh::LIGHT_SPOT;
  c = sh::shadePoint(m, &s, 1, false, P, N);
  EXPECT_NEAR(c.r, 0.2 * 0.3 * 0.5 + 0.5 * 0.5 * 0.70710678 + 0.01, 1e-6);
  // The chapter's Blinn has the N.L gate: no highlight there.
  m.specularModel = BLINN_SPECULAR;
  c = sh::shadePoint(m, &s, 1, false, P, N);
  EXPECT_NEAR(c.r, 0.2 * 0.3 * 0.5 + 0.01, 1e-6);
  // Outside the cone (axis turned away): only the ambient term, which no cone limits.
  s.normal = {0, 1, 0};
  c = sh::shadePoint(m, &s, 1, false, P, N);
  EXPECT_NEAR(c.r, 0.2 * 0.3 * 0.5 + 0.01, 1e-6);
  // A light at the point itself: no direction, no NaN.
  s.position = {0, 0, -100, 1};
  s.falloff = {1, 0, 0};
  EXPECT_TRUE(std::isfinite(sh::shadePoint(m, &s, 1, false, P, N).r));
}

TEST(SharedLighting, LightFlagsKeepWhatCanContribute) {
  p3d::Material mat;  // Processing's defaults: white fill and ambient, specular 125
  p3d::Light a;
  a.kind = p3d::LightKind::Ambient;
  a.ambient = glm::vec3(0.5f);
  EXPECT_EQ(sh::lightFlags(a, mat), sh::LIGHT_AMBIENT);
  p3d::Light d;
  d.kind = p3d::LightKind::Directional;
  d.diffuse = glm::vec3(1);
  EXPECT_EQ(sh::lightFlags(d, mat), sh::LIGHT_DIFFUSE | sh::LIGHT_DIRECTIONAL);  // lightSpecular 0
  d.specular = glm::vec3(1);
  EXPECT_EQ(sh::lightFlags(d, mat), sh::LIGHT_DIFFUSE | sh::LIGHT_SPECULAR | sh::LIGHT_DIRECTIONAL);
  mat.specular = glm::vec3(0);
  EXPECT_EQ(sh::lightFlags(d, mat), sh::LIGHT_DIFFUSE | sh::LIGHT_DIRECTIONAL);
  p3d::Light s;
  s.kind = p3d::LightKind::Spot;
  s.diffuse = glm::vec3(1);
  s.spotExp = 0;  // Processing lights a spot of concentration 0 as a point light
  EXPECT_EQ(sh::lightFlags(s, mat), sh::LIGHT_DIFFUSE);
  s.spotExp = 2;
  s.falloff = {1, 0.1f, 0};
  EXPECT_EQ(sh::lightFlags(s, mat), sh::LIGHT_DIFFUSE | sh::LIGHT_SPOT | sh::LIGHT_FALLOFF);
  mat.fill = glm::vec4(0, 0, 0, 1);
  EXPECT_EQ(sh::lightFlags(s, mat), 0);  // nothing to reflect: the light adds nothing
}

}  // namespace
