// Properties of runtime/shading/brdf.h over random and adversarial inputs, in float and
// double: never NaN or Inf, values in the documented range, the monotonicity that holds, the
// identities between functions, and the energy (normalisation) of the distributions.
//
// Each function gets kSamples = 1,000,000 samples per type (2,000,000 in all), a quarter of
// the arguments drawn from brdftest::adversarial() (signed zeros, denormals, 1 +- eps, huge,
// +-Inf, NaN, thresholds), the rest from the physically meaningful range. Failures are
// counted and the first few printed, so one bad region does not flood the log.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

#include "brdf_test_util.h"

using namespace p3d::brdf;
using brdftest::kIsFloat;
using brdftest::Vec3;

namespace {

constexpr int kSamples = 1000000;

template <typename T>
class BrdfProperties : public ::testing::Test {};
TYPED_TEST_SUITE(BrdfProperties, brdftest::Types, brdftest::TypeNames);

// Collects failures of one property: count, and the first five as text.
struct Failures {
  long count = 0;
  std::string first;
  template <typename... A>
  void add(const char* what, A... args) {
    if (count++ < 5) {
      std::ostringstream s;
      s.precision(9);
      s << "  " << what << ":";
      ((s << " " << double(args)), ...);
      first += s.str() + "\n";
    }
  }
};
#define EXPECT_NO_FAILURES(f) EXPECT_EQ((f).count, 0) << (f).first

template <typename T>
bool inUnit(T v) {
  return v >= T(0) && v <= T(1);
}  // false for NaN

template <typename T>
struct Gen {
  std::mt19937_64 rng;
  std::vector<T> adv = brdftest::adversarial<T>();
  explicit Gen(uint64_t seed) : rng(seed) {}
  T uniform(double lo, double hi) { return T(std::uniform_real_distribution<double>(lo, hi)(rng)); }
  T logUniform(double lo, double hi) { return T(std::exp(uniform(std::log(lo), std::log(hi)))); }
  // A cosine: mostly [-1.2, 1.2], some very close to 0 and 1.
  T cosine() {
    return brdftest::sample<T>(rng, adv, [this](auto&) {
      int kind = std::uniform_int_distribution<int>(0, 3)(rng);
      if (kind == 0) return T(1) - logUniform(1e-12, 1);
      if (kind == 1) return logUniform(1e-30, 1);
      return uniform(-1.2, 1.2);
    });
  }
  T index() {
    return brdftest::sample<T>(rng, adv, [this](auto&) { return logUniform(0.05, 50); });
  }
  T rough() {
    return brdftest::sample<T>(rng, adv, [this](auto&) { return logUniform(1e-4, 3); });
  }
  T expo() {
    return brdftest::sample<T>(rng, adv, [this](auto&) { return logUniform(1e-3, 1e7); });
  }
  T angle() {
    return brdftest::sample<T>(rng, adv, [this](auto&) { return uniform(-200, 200); });
  }
  Vec3<T> dir() {  // a unit vector, or (1 in 4) an adversarial one
    if (std::uniform_int_distribution<int>(0, 3)(rng) == 0)
      return Vec3<T>(brdftest::sample<T>(rng, adv, [this](auto&) { return uniform(-1, 1); }),
                     brdftest::sample<T>(rng, adv, [this](auto&) { return uniform(-1, 1); }),
                     brdftest::sample<T>(rng, adv, [this](auto&) { return uniform(-1, 1); }));
    double z = uniform(-1, 1), p = uniform(0, 2 * M_PI), r = std::sqrt(1 - z * z);
    return Vec3<T>(T(r * std::cos(p)), T(r * std::sin(p)), T(z));
  }
};

TYPED_TEST(BrdfProperties, FresnelDielectricRangeAndReciprocity) {
  using T = TypeParam;
  Gen<T> g(1);
  Failures range, recip;
  for (int i = 0; i < kSamples; ++i) {
    T c = g.cosine(), n = g.index();
    T f = fresnelDielectric(c, n);
    if (!inUnit(f)) range.add("F(c,n)", c, n, f);
    // From outside at c and from inside at the refracted cosine: the same reflectance.
    // (c > 0.3: near grazing outside is the critical angle inside, with infinite slope.)
    if (c > T(0.3) && c <= T(1) && n > T(0.2) && n < T(5)) {
      double s2t = (1 - double(c) * c) / (double(n) * n);
      if (s2t < 0.98) {
        T ct = T(std::sqrt(1 - s2t));
        T back = fresnelDielectric(-ct, n);
        if (!(std::abs(double(back) - f) <= (brdftest::kIsFloat<T> ? 2e-5 : 1e-12)))
          recip.add("F(c,n) vs F(-ct,n)", c, n, f, back);
      }
    }
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(recip);
}

TYPED_TEST(BrdfProperties, FresnelDielectricMonotone) {
  using T = TypeParam;
  // Non-increasing in c on [0, 1] for 2 - sqrt3 <= n <= 2 + sqrt3 = 3.7320508 (the upper bound
  // computed beforehand; below 1 the bound is its reciprocal, the same interface seen from inside:
  // n = 0.234 rises from 0.3772 at c = 0.9776 to F0 = 0.385), with the TIR plateau for n < 1.
  // 1000 indices x 1000 sorted cosines.
  Gen<T> g(2);
  Failures f;
  const double slack = brdftest::kIsFloat<T> ? 4e-7 : 1e-15;
  for (int j = 0; j < 1000; ++j) {
    T n = j == 0 ? T(0.26794920) : j == 1 ? T(3.7320508) : g.uniform(0.26794920, 3.7320508);
    std::vector<T> cs(1000);
    for (T& c : cs) c = g.uniform(0, 1);
    cs[0] = 0;
    cs[1] = 1;
    std::sort(cs.begin(), cs.end());
    T prev = fresnelDielectric(cs[0], n);
    for (size_t i = 1; i < cs.size(); ++i) {
      T cur = fresnelDielectric(cs[i], n);
      if (cur > prev * T(1 + slack) + T(slack)) f.add("F rises", n, cs[i - 1], cs[i], prev, cur);
      prev = cur;
    }
  }
  EXPECT_NO_FAILURES(f);
}

// pbrt-v4 FrComplex in long double: the independent reference for the conductor.
long double frComplexRef(long double c, long double n, long double k) {
  using C = std::complex<long double>;
  C eta(n, k);
  C ct = std::sqrt(C(1) - C(1 - c * c) / (eta * eta));
  C rparl = (eta * c - ct) / (eta * c + ct), rperp = (c - eta * ct) / (c + eta * ct);
  return (std::norm(rparl) + std::norm(rperp)) / 2;
}

TYPED_TEST(BrdfProperties, FresnelConductorRangeReferenceAndDielectricLimit) {
  using T = TypeParam;
  Gen<T> g(3);
  Failures range, ref, diel;
  const double refTol = brdftest::kIsFloat<T> ? 3e-6 : 1e-12;
  for (int i = 0; i < kSamples; ++i) {
    T c = g.cosine(), n = g.index(),
      k = brdftest::sample<T>(g.rng, g.adv, [&](auto&) { return g.logUniform(1e-3, 20); });
    T f = fresnelConductor(c, n, k);
    if (!inUnit(f)) range.add("F(c,n,k)", c, n, k, f);
    bool physical =
        c > T(1e-3) && c <= T(1) && n > T(0.05) && n < T(50) && k > T(1e-3) && k < T(50);
    if (physical && (i & 7) == 0) {
      long double want = frComplexRef(c, n, k);
      if (!(std::abs(double(f) - double(want)) <= refTol))
        ref.add("vs FrComplex", c, n, k, f, double(want));
    }
    if (physical && (i & 7) == 1) {  // k = 0 is the dielectric
      T fc = fresnelConductor(c, n, T(0)), fd = fresnelDielectric(c, n);
      if (!(std::abs(double(fc) - fd) <= refTol)) diel.add("k=0 vs dielectric", c, n, fc, fd);
    }
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(ref);
  EXPECT_NO_FAILURES(diel);
}

TYPED_TEST(BrdfProperties, BeckmannRangeAndRatio) {
  using T = TypeParam;
  Gen<T> g(4);
  Failures range, ratio;
  for (int i = 0; i < kSamples; ++i) {
    T c = g.cosine(), m = g.rough();
    T d4 = beckmann(c, m), dpi = beckmannNormalized(c, m);
    if (!(std::isfinite(d4) && d4 >= T(0))) range.add("D4", c, m, d4);
    if (!(std::isfinite(dpi) && dpi >= T(0))) range.add("Dpi", c, m, dpi);
    if (!(c > T(0)) && (d4 != T(0) || dpi != T(0))) range.add("cos<=0 not 0", c, m, d4);
    // D_pi / D_4 = 4 / pi wherever both are normal numbers.
    if (d4 > T(1e-30) && !(std::abs(double(dpi) / d4 / (4 / M_PI) - 1) < 1e-6))
      ratio.add("Dpi/D4", c, m, d4, dpi);
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(ratio);
}

TYPED_TEST(BrdfProperties, BeckmannMonotone) {
  using T = TypeParam;
  // Decreasing in xi (increasing in c = cos xi) iff m <= 1/sqrt2; and for m = 1 not:
  // D(cos 45 deg) > D(1).
  Gen<T> g(5);
  Failures f;
  const double slack = brdftest::kIsFloat<T> ? 1e-6 : 1e-14;
  for (int j = 0; j < 1000; ++j) {
    T m = j == 0 ? T(0.70710678) : g.logUniform(1e-3, 0.70710678);
    std::vector<T> cs(1000);
    for (T& c : cs) c = g.uniform(0, 1);
    cs[0] = 1;
    std::sort(cs.begin(), cs.end());
    T prev = beckmann(cs[0], m);
    for (size_t i = 1; i < cs.size(); ++i) {
      T cur = beckmann(cs[i], m);
      // Not compared where exp(-tan^2/m^2) is subnormal (D < 1e-30 in float, 1e-290 in
      // double): those D have few significant bits.
      if (prev > T(kIsFloat<T> ? 1e-30 : 1e-290) && cur < prev * T(1 - slack))
        f.add("D falls with c", m, cs[i - 1], cs[i], prev, cur);
      prev = cur;
    }
  }
  EXPECT_NO_FAILURES(f);
  EXPECT_GT(beckmann(T(std::sqrt(0.5)), T(1)), beckmann(T(1), T(1)));
}

TYPED_TEST(BrdfProperties, GaussianAndTrowbridgeReitzRangeAndShape) {
  using T = TypeParam;
  Gen<T> g(6);
  Failures range, mono;
  for (int i = 0; i < kSamples; ++i) {
    T c = g.cosine(), m = g.rough();
    T ga = gaussian(c, m), tr = trowbridgeReitz(c, m);
    if (!inUnit(ga)) range.add("gaussian", c, m, ga);
    double mc = std::clamp(std::isnan(double(m)) ? 1.0 : double(m), 1e-3, 1e3);
    if (!(std::isfinite(tr) && tr >= T(0) && tr <= T(std::max(1.0, mc * mc * mc * mc) * 1.0001)))
      range.add("trowbridgeReitz", c, m, tr);
    // Shape: both peak at c = 1; gaussian is non-increasing in xi for every m; TR is
    // non-increasing in xi for m < 1 and non-decreasing for m > 1 (d/dc of c^2 (m^2-1)).
    if (c > T(0) && c < T(1) && std::isfinite(m)) {
      T c2 = std::min(T(1), c + (T(1) - c) * T(0.5));  // a larger cosine
      T ga2 = gaussian(c2, m), tr2 = trowbridgeReitz(c2, m);
      const double s = brdftest::kIsFloat<T> ? 1e-5 : 1e-13;
      if (ga2 < ga * T(1 - s)) mono.add("gaussian rises with xi", c, m, ga, ga2);
      if (m < T(0.999) && tr2 < tr * T(1 - s)) mono.add("TR(m<1) rises with xi", c, m, tr, tr2);
      if (m > T(1.001) && tr2 > tr * T(1 + s)) mono.add("TR(m>1) falls with xi", c, m, tr, tr2);
    }
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(mono);
}

TYPED_TEST(BrdfProperties, GeometryRange) {
  using T = TypeParam;
  Gen<T> g(7);
  Failures f;
  for (int i = 0; i < kSamples; ++i) {
    T nh = g.cosine(), nv = g.cosine(), nl = g.cosine(), vh = g.cosine();
    T G = geometry(nh, nv, nl, vh);
    if (!inUnit(G)) f.add("G", nh, nv, nl, vh, G);
    if ((!(nv > T(0)) || !(nl > T(0)) || !(vh > T(0))) && G != T(0))
      f.add("G not 0", nh, nv, nl, vh, G);
  }
  // From real configurations: G in [0, 1] and 1 at H = N.
  for (int i = 0; i < kSamples / 4; ++i) {
    Vec3<T> N(0, 0, 1), L = g.dir(), V = g.dir(), H;
    if (!halfVector(L, V, H)) continue;
    T G = geometry(glm::dot(N, H), glm::dot(N, V), glm::dot(N, L), glm::dot(V, H));
    if (!inUnit(G)) f.add("G(config)", L.x, L.z, V.x, V.z, G);
  }
  EXPECT_NO_FAILURES(f);
}

TYPED_TEST(BrdfProperties, PowerTermsRangeAndMonotone) {
  using T = TypeParam;
  Gen<T> g(8);
  Failures range, mono;
  for (int i = 0; i < kSamples; ++i) {
    T x = g.cosine(), n = g.expo();
    T p = phong(x, n), b = blinnPhong(x, n);
    if (!inUnit(p)) range.add("phong", x, n, p);
    if (!inUnit(b)) range.add("blinnPhong", x, n, b);
    // Non-decreasing in the base, non-increasing in the exponent (bases in [0, 1]).
    if (x >= T(0) && x < T(1) && n >= T(0) && std::isfinite(n)) {
      T x2 = x + (T(1) - x) * T(0.5), n2 = n * T(2);
      if (phong(x2, n) < p) mono.add("phong falls with base", x, n);
      if (phong(x, n2) > p) mono.add("phong rises with exponent", x, n);
    }
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(mono);
}

TYPED_TEST(BrdfProperties, VectorsFiniteAndUnit) {
  using T = TypeParam;
  Gen<T> g(9);
  Failures half, refl;
  const double eps = 8 * std::numeric_limits<T>::epsilon();
  for (int i = 0; i < kSamples; ++i) {
    Vec3<T> L = g.dir(), V = g.dir(), H(T(7));
    if (i % 16 == 0) V = -L;  // exactly opposite
    bool ok = halfVector(L, V, H);
    if (ok) {
      if (!brdftest::isFinite(H.x) || !brdftest::isFinite(H.y) || !brdftest::isFinite(H.z) ||
          !(std::abs(double(glm::length(glm::dvec3(H))) - 1) <= eps))
        half.add("H not unit", L.x, L.y, L.z, V.x, V.y, V.z);
    } else if (H != Vec3<T>(T(0))) {
      half.add("false but H != 0", L.x, V.x);
    }
    if (i % 16 == 0 && ok && L == -V) half.add("L = -V accepted", L.x, L.y, L.z);
    Vec3<T> R = p3d::brdf::reflect(L, V);
    if (!brdftest::isFinite(R.x) || !brdftest::isFinite(R.y) || !brdftest::isFinite(R.z))
      refl.add("R", L.x, V.x);
  }
  EXPECT_NO_FAILURES(half);
  EXPECT_NO_FAILURES(refl);
}

TYPED_TEST(BrdfProperties, CookTorranceFiniteMaskedAndModernForm) {
  using T = TypeParam;
  Gen<T> g(10);
  Failures range, mask, modern;
  for (int i = 0; i < kSamples; ++i) {
    Vec3<T> N(0, 0, 1), L = g.dir(), V = g.dir();
    if (i % 8 == 0) N = g.dir();
    T m = g.rough(), n = g.index(), k = (i & 1) ? T(0) : g.index();
    T rho = cookTorrance(N, L, V, m, n, k);
    if (!(std::isfinite(rho) && rho >= T(0))) range.add("rho", L.x, L.z, V.x, V.z, m, n, k, rho);
    if ((!(glm::dot(N, L) > T(0)) || !(glm::dot(N, V) > T(0))) && rho != T(0))
      mask.add("rho not 0 below the horizon", L.z, V.z, rho);
    // The chapter's (F/pi) D_4 G/((N.L)(N.V)) is the modern F D_pi G/(4 (N.L)(N.V)).
    T NL = glm::dot(N, L), NV = glm::dot(N, V);
    bool unit = std::abs(glm::length(glm::dvec3(L)) - 1) < 1e-6 &&
                std::abs(glm::length(glm::dvec3(V)) - 1) < 1e-6;
    if (i % 4 == 1 && unit && N == Vec3<T>(0, 0, 1) && NL > T(0.05) && NV > T(0.05) &&
        m > T(0.05) && m < T(2) && n > T(0.1) && n < T(40) && std::isfinite(k)) {
      Vec3<T> H;
      halfVector(L, V, H);
      T NH = glm::dot(N, H), VH = glm::dot(V, H);
      double F = k > T(0) ? fresnelConductor(VH, n, k) : fresnelDielectric(VH, n);
      double want =
          F * beckmannNormalized(NH, m) * geometry(NH, NV, NL, VH) / (4 * double(NL) * NV);
      double tol = brdftest::kIsFloat<T> ? 1e-5 : 1e-12;
      if (!(std::abs(double(rho) - want) <= tol * want + 1e-30)) modern.add("vs modern", rho, want);
    }
  }
  // From angles, including adversarial degrees (NaN, Inf, 1e30, 90 exactly).
  for (int i = 0; i < kSamples; ++i) {
    T rho = cookTorranceAngles(g.angle(), g.angle(), g.angle(), g.rough(), g.index(),
                               (i & 1) ? T(0) : g.index());
    if (!(std::isfinite(rho) && rho >= T(0))) range.add("rho(angles)", rho);
  }
  EXPECT_NO_FAILURES(range);
  EXPECT_NO_FAILURES(mask);
  EXPECT_NO_FAILURES(modern);
}

// ---- Energy: integral of D cos(xi) over the hemisphere ---------------------------------------
// dw = sin(xi) dxi dphi and D does not depend on phi, so the integral is
// 2 pi * int_0^{pi/2} D(cos xi) cos xi sin xi dxi, by composite Simpson with 20000 intervals
// (D evaluated in T, summed in double). Analytically (x = tan^2 xi, dx = 2 tan xi sec^2 xi dxi):
// int exp(-x/m^2)/(4 m^2) 2 pi dx/2 = pi/4 for the chapter's D, 1 for D_pi.
template <typename T, typename Fn>
double hemisphereIntegral(Fn D) {
  const int n = 20000;
  const double h = (M_PI / 2) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    double xi = i * h;
    double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += w * double(D(T(std::cos(xi)))) * std::cos(xi) * std::sin(xi);
  }
  return 2 * M_PI * sum * h / 3;
}

TYPED_TEST(BrdfProperties, DistributionEnergy) {
  using T = TypeParam;
  for (double m : {0.1, 0.3, 0.6, 1.0}) {
    double i4 = hemisphereIntegral<T>([m](T c) { return beckmann(c, T(m)); });
    double ipi = hemisphereIntegral<T>([m](T c) { return beckmannNormalized(c, T(m)); });
    EXPECT_NEAR(i4, M_PI / 4, 1e-4) << "chapter D, m = " << m;
    EXPECT_NEAR(ipi, 1.0, 1e-4) << "normalised D, m = " << m;
    // Cook-Torrance 1982's 1/(m^2 cos^4) would integrate to pi: 4x the chapter's.
    EXPECT_NEAR(4 * i4, M_PI, 4e-4) << m;
  }
  // The Blinn distributions are not normalised; they are 1 at xi = 0.
  for (double m : {0.1, 0.3, 0.6, 1.0}) {
    EXPECT_EQ(gaussian(T(1), T(m)), T(1));
    EXPECT_EQ(trowbridgeReitz(T(1), T(m)), T(1));
  }
}

}  // namespace
