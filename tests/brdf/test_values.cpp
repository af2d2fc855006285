// Values and limits of runtime/shading/brdf.h, in float and double: reference values computed
// in 40-digit arithmetic for this project, values derived by hand (the
// derivation is written beside each), and the ill-posed and degenerate inputs.
#include <array>
#include <cmath>
#include <complex>
#include <limits>

#include "brdf_test_util.h"
#include "shading/metals.h"

using namespace p3d::brdf;
using brdftest::relCond;
using brdftest::Vec3;

namespace {

template <typename T>
class BrdfValues : public ::testing::Test {};
TYPED_TEST_SUITE(BrdfValues, brdftest::Types, brdftest::TypeNames);

template <typename T>
constexpr T kInf = std::numeric_limits<T>::infinity();
template <typename T>
constexpr T kNaN = std::numeric_limits<T>::quiet_NaN();
template <typename T>
constexpr T kDen = std::numeric_limits<T>::denorm_min();

double cosd(double deg) { return std::cos(deg * M_PI / 180); }
double sind(double deg) { return std::sin(deg * M_PI / 180); }

double fdD(std::array<double, 2> x) { return fresnelDielectric(x[0], x[1]); }
double fcD(std::array<double, 3> x) { return fresnelConductor(x[0], x[1], x[2]); }
double dpiD(std::array<double, 2> x) { return beckmannNormalized(x[0], x[1]); }

// ---- Fresnel, dielectric --------------------------------------------------------------------
TYPED_TEST(BrdfValues, FresnelDielectricSpecTable) {
  using T = TypeParam;
  // Spec 1.1 table: F(c, n) at c = 1, .9, .8, .7, .5, .2, .1, .01, 1e-4, 0.
  const double c[10] = {1, .9, .8, .7, .5, .2, .1, .01, 1e-4, 0};
  const double f15[10] = {0.04,        0.0407918879, 0.043894736, 0.0509169356, 0.0891867128,
                          0.338894391, 0.57159252,   0.943752543, 0.999418816,  1};
  const double f1333[10] = {0.0203731878, 0.0209209387, 0.023147509, 0.0284163732, 0.0596909192,
                            0.298132016,  0.539842101,  0.939077859, 0.999370115,  1};
  for (int i = 0; i < 10; ++i) {
    EXPECT_REL(T, fresnelDielectric(T(c[i]), T(1.5)), f15[i], relCond<2>(fdD, {c[i], 1.5}));
    EXPECT_REL(T, fresnelDielectric(T(c[i]), T(1.333)), f1333[i], relCond<2>(fdD, {c[i], 1.333}));
  }
  // n = 1/1.5 (inside glass): 0.04, 0.046332648, 0.1141411, then TIR. The same seen as
  // "from inside" with n = 1.5 and a negative cosine.
  const double fin[4] = {0.04, 0.046332648, 0.1141411, 1};
  for (int i = 0; i < 4; ++i) {
    double cond = relCond<2>(fdD, {c[i], 1 / 1.5});
    EXPECT_REL(T, fresnelDielectric(T(c[i]), T(1) / T(1.5)), fin[i], cond);
    EXPECT_REL(T, fresnelDielectric(T(-c[i]), T(1.5)), fin[i], cond);
  }
  // The three forms agree: n = 1.5 at 10, 45, 60, 75, 85, 89.9 degrees.
  const double deg[6] = {10, 45, 60, 75, 85, 89.9};
  const double fa[6] = {0.040015485, 0.050239911, 0.0891867128,
                        0.253060563, 0.612799645, 0.989911877};
  for (int i = 0; i < 6; ++i)
    EXPECT_REL(T, fresnelDielectric(T(cosd(deg[i])), T(1.5)), fa[i],
               relCond<2>(fdD, {cosd(deg[i]), 1.5}));
}

TYPED_TEST(BrdfValues, FresnelDielectricNormalIncidenceAndGrazing) {
  using T = TypeParam;
  // F0 = ((n-1)/(n+1))^2: catches the textbook's "-" (which gives 0 here).
  EXPECT_REL(T, fresnelDielectric(T(1), T(1.333)), 0.0203731878, 0);
  EXPECT_REL(T, fresnelDielectric(T(1), T(1.5)), 0.04, 0);
  EXPECT_REL(T, fresnelDielectric(T(1), T(2)), 1.0 / 9, 0);
  EXPECT_REL(T, fresnelDielectric(T(1), T(2.42)), 0.172394925, 0);
  // Hand: n = 4 gives F0 = (3/5)^2 = 0.36, and from inside at normal incidence the same F0.
  EXPECT_REL(T, fresnelDielectric(T(1), T(4)), 0.36, 0);
  EXPECT_REL(T, fresnelDielectric(T(-1), T(1.5)), 0.04, 0);
  // Grazing: exactly 1, for every n; 1e-4 from grazing: 0.999418816.
  EXPECT_EQ(fresnelDielectric(T(0), T(1.5)), T(1));
  EXPECT_EQ(fresnelDielectric(-T(0), T(1.5)), T(1));
  EXPECT_EQ(fresnelDielectric(T(0), T(1.0001)), T(1));
  EXPECT_EQ(fresnelDielectric(T(0), T(0.5)), T(1));
  EXPECT_REL(T, fresnelDielectric(T(1e-4), T(1.5)), 0.999418816, 0);
  EXPECT_GT(fresnelDielectric(kDen<T>, T(1.5)), T(0.99999));
  // Slope at grazing dF/dc|0 = -5.81377674 for n = 1.5: steep, so c's rounding
  // matters there. Hand check of the number: F = rs^2 (1 + b^2)/2 with rs = (c-g)/(c+g),
  // b = (cg - s^2)/(cg + s^2) and g -> g0 = sqrt(n^2 - 1) (dg/dc = c/g = 0 at c = 0): to first
  // order rs^2 = 1 - 4c/g0 and b^2 = 1 - 4c g0, so F = 1 - 4c/g0 - 2c g0 and
  // dF/dc = -(4 + 2 g0^2)/g0 = -2 (n^2 + 1)/sqrt(n^2 - 1) = -6.5/sqrt(1.25) = -5.81377674.
  EXPECT_NEAR(-2 * (2.25 + 1) / std::sqrt(1.25), -5.81377674, 1e-8);
  if constexpr (!brdftest::kIsFloat<T>) {
    double h = 1e-8;
    EXPECT_NEAR((fresnelDielectric(h, 1.5) - 1) / h / -5.81377674, 1, 1e-6);
  }
  // Just past the ends of [-1, 1]: clamped.
  EXPECT_EQ(fresnelDielectric(T(1) + std::numeric_limits<T>::epsilon(), T(1.5)),
            fresnelDielectric(T(1), T(1.5)));
  EXPECT_EQ(fresnelDielectric(T(7), T(1.5)), fresnelDielectric(T(1), T(1.5)));
  EXPECT_EQ(fresnelDielectric(T(-1.5), T(1.5)), fresnelDielectric(T(-1), T(1.5)));
  EXPECT_EQ(fresnelDielectric(kInf<T>, T(1.5)), fresnelDielectric(T(1), T(1.5)));
  EXPECT_EQ(fresnelDielectric(-kInf<T>, T(1.5)), fresnelDielectric(T(-1), T(1.5)));
}

TYPED_TEST(BrdfValues, FresnelDielectricHandDerived) {
  using T = TypeParam;
  // Brewster: cos tB = 1/sqrt(1+n^2), cos tt = sin tB, so rp = 0 and
  // rs = (1 - n^2)/(1 + n^2); F = rs^2/2 = (1/2)(1.25/3.25)^2 = 25/338 for n = 1.5
  // (spec: tB = 56.3099325 deg, cos = 0.554700196, F = 0.073964497).
  double cB = 1 / std::sqrt(1 + 1.5 * 1.5);
  EXPECT_NEAR(cB, 0.554700196, 1e-9);
  EXPECT_REL(T, fresnelDielectric(T(cB), T(1.5)), 25.0 / 338, relCond<2>(fdD, {cB, 1.5}));
  // n = sqrt 2 at 45 deg: sin^2 tt = (1/2)/2 = 1/4, cos tt = sqrt3/2;
  // rs = (1 - sqrt3)/(1 + sqrt3), rs^2 = (2 - sqrt3)^2 = 7 - 4 sqrt3;
  // rp = (1 - sqrt3/2)/(1 + sqrt3/2) = (2 - sqrt3)^2 = 7 - 4 sqrt3, rp^2 = (7 - 4 sqrt3)^2;
  // F = ((7 - 4 sqrt3) + (7 - 4 sqrt3)^2)/2 = 0.0384757729.
  double a = 7 - 4 * std::sqrt(3.0);
  EXPECT_REL(T, fresnelDielectric(T(std::sqrt(0.5)), T(std::sqrt(2.0))), (a + a * a) / 2,
             relCond<2>(fdD, {std::sqrt(0.5), std::sqrt(2.0)}));
  // n = 1: no interface, F = 0 exactly for every c != 0 (rs has the factor n - 1).
  for (T c : {T(1), T(0.5), T(1e-3), T(1e-30), T(-0.3), kDen<T>}) {
    EXPECT_EQ(fresnelDielectric(c, T(1)), T(0)) << c;
  }
  // Reciprocity (hand): the reflectance is the same seen from both sides of the interface,
  // F(c, n) = F(-cos tt, n) with cos tt = sqrt(1 - (1 - c^2)/n^2).
  for (double c : {0.9, 0.6, 0.3, 0.05}) {
    double ct = std::sqrt(1 - (1 - c * c) / 2.25);
    EXPECT_REL(T, fresnelDielectric(T(-ct), T(1.5)), fresnelDielectric(c, 1.5),
               relCond<2>(fdD, {-ct, 1.5}) + 1);
  }
}

TYPED_TEST(BrdfValues, FresnelDielectricTotalInternalReflection) {
  using T = TypeParam;
  // Inside glass (n = 1/1.5): critical cos = sqrt(1 - 1/2.25) = sqrt5/3 = 0.745355992.
  const double cc = std::sqrt(5.0) / 3;
  EXPECT_NEAR(cc, 0.745355992, 1e-9);
  EXPECT_NEAR(std::acos(cc) * 180 / M_PI, 41.8103149, 1e-7);
  // Below the critical cosine: exactly 1, from both descriptions.
  for (double c : {cc * (1 - 1e-6), 0.7, 0.3, 1e-6}) {
    EXPECT_EQ(fresnelDielectric(T(c), T(1) / T(1.5)), T(1)) << c;
    EXPECT_EQ(fresnelDielectric(T(-c), T(1.5)), T(1)) << c;
  }
  if constexpr (!brdftest::kIsFloat<T>) {
    // Spec 1.1: F(cc - 1e-9) = 1, F(cc + 1e-9) = 0.999663362 (continuous, infinite slope);
    // the slope makes the 9th digit depend on the last bit of c, so 1e-7 here.
    EXPECT_EQ(fresnelDielectric(cc - 1e-9, 1 / 1.5), 1.0);
    EXPECT_NEAR(fresnelDielectric(cc + 1e-9, 1 / 1.5), 0.999663362, 1e-7);
    EXPECT_NEAR(fresnelDielectric(-(cc + 1e-9), 1.5), 0.999663362, 1e-7);
  }
  // Just above: below 1, and approaching 1 as c -> cc.
  T f1 = fresnelDielectric(T(cc * (1 + 1e-2)), T(1) / T(1.5));
  T f2 = fresnelDielectric(T(cc * (1 + 1e-4)), T(1) / T(1.5));
  EXPECT_LT(f1, f2);
  EXPECT_LT(f2, T(1));
  EXPECT_GT(f2, T(0.9));
  // n = 4 is past 2 + sqrt3: F dips below F0 = 0.36 (spec: 0.357777778 at 57.46 deg).
  EXPECT_REL(T, fresnelDielectric(T(cosd(57.46)), T(4)), 0.357777778,
             relCond<2>(fdD, {cosd(57.46), 4}));
  // The same dip seen from inside (n = 1/4 < 2 - sqrt3): by reciprocity F(-ct, 4) at the
  // refracted cosine ct = sqrt(1 - sin^2(57.46)/16) is the same 0.357777778, below F0 = 0.36.
  double ct = std::sqrt(1 - sind(57.46) * sind(57.46) / 16);
  EXPECT_REL(T, fresnelDielectric(T(ct), T(0.25)), 0.357777778, relCond<2>(fdD, {ct, 0.25}));
  EXPECT_LT(fresnelDielectric(T(ct), T(0.25)), fresnelDielectric(T(1), T(0.25)));
}

TYPED_TEST(BrdfValues, FresnelDielectricIllPosedAndHuge) {
  using T = TypeParam;
  // (c = 0, n = 1): limit along c -> 0 is 1, along n -> 1 is 0; we follow pbrt-v4: 1.
  EXPECT_EQ(fresnelDielectric(T(0), T(1)), T(1));
  // n <= 0 is treated as n = 1 (no interface): 0, and 1 at grazing.
  EXPECT_EQ(fresnelDielectric(T(0.5), T(0)), T(0));
  EXPECT_EQ(fresnelDielectric(T(0.5), T(-2)), T(0));
  EXPECT_EQ(fresnelDielectric(T(-0.5), -kInf<T>), T(0));
  EXPECT_EQ(fresnelDielectric(T(0), T(-2)), T(1));
  // NaN in: 0 out. n = +Inf: perfect mirror, 1 (from either side).
  EXPECT_EQ(fresnelDielectric(kNaN<T>, T(1.5)), T(0));
  EXPECT_EQ(fresnelDielectric(T(0.5), kNaN<T>), T(0));
  EXPECT_EQ(fresnelDielectric(T(0.5), kInf<T>), T(1));
  EXPECT_EQ(fresnelDielectric(T(-0.5), kInf<T>), T(1));
  // Huge n (1e20 in float: n^2 overflows in the naive CT form and gives NaN): F0 rounds to 1;
  // at c = 1/n (Brewster for huge n, rp ~ 0) F = rs^2 (1 + b^2)/2 ~ 1/2 (hand: rs -> -1, b -> 0).
  EXPECT_EQ(fresnelDielectric(T(1), T(1e20)), T(1));
  EXPECT_REL(T, fresnelDielectric(T(1e-20), T(1e20)), 0.5, 0);
  for (T c : {T(0.5), T(1e-10), T(1e-30), kDen<T>, T(-1), T(-0.5), T(-kDen<T>)}) {
    for (T n : {T(1e20), std::numeric_limits<T>::max(), T(1e-20), std::numeric_limits<T>::min(),
                kDen<T>}) {
      T f = fresnelDielectric(c, n);
      EXPECT_TRUE(f >= T(0) && f <= T(1)) << c << " " << n << " -> " << f;
    }
  }
  // Denormal relative index from inside (1/n overflows): TIR limit 1.
  EXPECT_EQ(fresnelDielectric(T(-0.5), kDen<T>), T(1));
}

// ---- Fresnel, conductor ----------------------------------------------------------------------
// Independent reference: pbrt-v4 FrComplex in std::complex<long double>.
long double frComplexRef(long double c, long double n, long double k) {
  using C = std::complex<long double>;
  C eta(n, k);
  long double s2 = 1 - c * c;
  C ct = std::sqrt(C(1) - C(s2) / (eta * eta));
  C rparl = (eta * c - ct) / (eta * c + ct), rperp = (c - eta * ct) / (c + eta * ct);
  return (std::norm(rparl) + std::norm(rperp)) / 2;
}

TYPED_TEST(BrdfValues, FresnelConductorNormalIncidence) {
  using T = TypeParam;
  // F0 = ((n-1)^2 + k^2)/((n+1)^2 + k^2) for every preset, and a few by hand:
  // n = 1, k = 1: 1/5; eta = 1, k = 2 sqrt(r)/sqrt(1-r) with r = 0.9 gives k = 6 and
  // F0 = 36/40 = 0.9 (pbrt-v4's reflectance round trip).
  for (const MetalPreset& m : kMetals)
    for (int i = 0; i < 3; ++i) {
      double n = m.n[i], k = m.k[i];
      double want = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
      EXPECT_REL(T, fresnelConductor(T(1), T(n), T(k)), want, relCond<3>(fcD, {1, n, k}))
          << m.symbol << i;
    }
  EXPECT_REL(T, fresnelConductor(T(1), T(1), T(1)), 0.2, 0);
  EXPECT_REL(T, fresnelConductor(T(1), T(1), T(6)), 0.9, 0);
  // Au@550 (0.350409, 2.71406) -> 0.84747828, a value computed beforehand from unrounded n, k:
  // with the printed 6-digit n, k the exact F0 is 0.847477936, so that value holds to 1e-6 only.
  EXPECT_NEAR(fresnelConductor(T(1), T(0.350409), T(2.71406)), 0.84747828, 1e-6);
  EXPECT_REL(T, fresnelConductor(T(1), T(0.350409), T(2.71406)), 0.8474779360138357, 0);
}

TYPED_TEST(BrdfValues, FresnelConductorAngles) {
  using T = TypeParam;
  // Spec 1.2: Au@550 at c = 1, .8, .5, .2, .05, 0 (to 1e-6, the n, k rounding above).
  const double c[6] = {1, .8, .5, .2, .05, 0};
  const double want[6] = {0.84747828, 0.846222427, 0.843334105, 0.880647574, 0.961193678, 1};
  for (int i = 0; i < 6; ++i) {
    T f = fresnelConductor(T(c[i]), T(0.350409), T(2.71406));
    EXPECT_NEAR(f, want[i], brdftest::kIsFloat<T> ? 2e-6 : 1e-6) << c[i];
    EXPECT_REL(T, f, double(frComplexRef(c[i], 0.350409L, 2.71406L)),
               relCond<3>(fcD, {c[i], 0.350409, 2.71406}));
  }
  // Metals are not monotone: Al@650 dips to 0.835354577 at 82.37 deg (spec), below F0.
  T dip = fresnelConductor(T(cosd(82.37)), T(1.47477), T(7.79411));
  EXPECT_NEAR(dip, 0.835354577, 1e-6);
  EXPECT_LT(dip, fresnelConductor(T(1), T(1.47477), T(7.79411)));
  // Hand: eta = i (n = 0, k = 1) reflects everything: w = sqrt(eta^2 - s^2) = i sqrt(1 + s^2)
  // is imaginary, so |c - w| = |c + w| and |eta^2 c - w| = |-c - w| = |c + w|: F = 1.
  for (T cc : {T(1), T(0.7), T(0.2), T(1e-6)})
    EXPECT_NEAR(fresnelConductor(cc, T(0), T(1)), 1, 1e-6);
}

TYPED_TEST(BrdfValues, FresnelConductorLimits) {
  using T = TypeParam;
  const T eps = brdftest::kIsFloat<T> ? T(2e-6) : T(1e-13);
  // k = 0 reproduces the dielectric for c > 0, including total internal reflection (n < 1).
  for (T n : {T(1.5), T(1.333), T(2.42), T(1), T(1) / T(1.5), T(0.3), T(4)})
    for (T c : {T(1), T(0.9), T(0.7), T(0.5), T(0.1), T(1e-3), T(1e-6)})
      EXPECT_NEAR(fresnelConductor(c, n, T(0)), fresnelDielectric(c, n), eps) << c << " " << n;
  // Grazing: exactly 1; cos clamped to [0, 1] (light cannot come from inside a metal).
  EXPECT_EQ(fresnelConductor(T(0), T(0.2), T(3)), T(1));
  EXPECT_EQ(fresnelConductor(T(-0.5), T(0.2), T(3)), T(1));
  EXPECT_EQ(fresnelConductor(T(1.5), T(0.2), T(3)), fresnelConductor(T(1), T(0.2), T(3)));
  EXPECT_EQ(fresnelConductor(T(0), T(1), T(0)), T(1));  // n = 1, k = 0 at grazing: 1
  // NaN -> 0; Inf index -> 1; negative n, k clamped to 0 (eta = 0: limit F = 1).
  EXPECT_EQ(fresnelConductor(kNaN<T>, T(0.2), T(3)), T(0));
  EXPECT_EQ(fresnelConductor(T(0.5), kNaN<T>, T(3)), T(0));
  EXPECT_EQ(fresnelConductor(T(0.5), T(0.2), kNaN<T>), T(0));
  EXPECT_EQ(fresnelConductor(T(0.5), kInf<T>, T(3)), T(1));
  EXPECT_EQ(fresnelConductor(T(0.5), T(0.2), kInf<T>), T(1));
  EXPECT_EQ(fresnelConductor(T(0.5), T(1.5), T(-1)), fresnelConductor(T(0.5), T(1.5), T(0)));
  EXPECT_NEAR(fresnelConductor(T(1), T(0), T(0)), 1, 1e-6);
  EXPECT_NEAR(fresnelConductor(T(0.5), T(-3), T(0)), 1, 1e-6);
  // Huge and tiny indices (squares overflow / underflow without the scaling): in [0, 1].
  for (T c : {T(1), T(0.5), T(1e-10), T(1e-20), T(1e-30), kDen<T>})
    for (T n : {T(0), kDen<T>, T(1e-20), T(1), T(1e20), std::numeric_limits<T>::max()})
      for (T k : {T(0), kDen<T>, T(1e-20), T(1), T(1e20), std::numeric_limits<T>::max()}) {
        T f = fresnelConductor(c, n, k);
        EXPECT_TRUE(f >= T(0) && f <= T(1)) << c << " " << n << " " << k << " -> " << f;
      }
  EXPECT_NEAR(fresnelConductor(T(1), T(1e20), T(1e20)), 1, 4 * std::numeric_limits<T>::epsilon());
  // n = 1e20, k = 0 is the dielectric n = 1e20: F ~ 1/2 at c = 1/n (see the dielectric test).
  EXPECT_NEAR(fresnelConductor(T(1e-20), T(1e20), T(0)), 0.5, 1e-5);
}

// ---- Distributions ---------------------------------------------------------------------------
TYPED_TEST(BrdfValues, BeckmannSpecTable) {
  using T = TypeParam;
  // Spec 3.1: D_pi at c = 1, .99, .95, .9, .7, .5, .2 for m = 0.05, 0.2, 0.5, 1; the chapter's
  // D is pi/4 times it. digits = significant digits printed (0: "~0", not compared).
  struct Row {
    double m;
    double v[7];
    int digits[7];
  };
  const Row rows[4] = {{0.05,
                        {127.323954, 0.0393726354, 2.6712807e-17, 3.46195984e-39, 8.2e-179, 0, 0},
                        {9, 9, 8, 9, 2, 0, 0}},
                       {0.2,
                        {7.95774715, 4.98655862, 0.656054176, 0.0344374884, 1.65912189e-10,
                         3.41054651e-31, 1.3e-257},
                        {9, 9, 9, 9, 9, 9, 2}},
                       {0.5,
                        {1.27323954, 1.22207425, 1.01471186, 0.759370812, 0.0824963644,
                         0.000125168866, 1.61629219e-39},
                        {9, 9, 9, 9, 9, 9, 9}},
                       {1.0,
                        {0.318309886, 0.324706821, 0.350782134, 0.383714795, 0.468206221,
                         0.253563457, 7.51039154e-09},
                        {9, 9, 9, 9, 9, 9, 9}}};
  const double c[7] = {1, .99, .95, .9, .7, .5, .2};
  const double tiny = brdftest::kIsFloat<T> ? 1e-30 : 1e-300;
  for (const Row& r : rows)
    for (int i = 0; i < 7; ++i) {
      T dpi = beckmannNormalized(T(c[i]), T(r.m)), d4 = beckmann(T(c[i]), T(r.m));
      EXPECT_GE(dpi, T(0));
      if (r.digits[i] == 0 || r.v[i] < tiny) {  // underflows (float: to 0 or a subnormal)
        EXPECT_LE(dpi, T(tiny));
        continue;
      }
      double cond = relCond<2>(dpiD, {c[i], r.m});
      double tol = std::max(brdftest::relTol<T>(cond), 0.51 * std::pow(10.0, 1 - r.digits[i]));
      EXPECT_NEAR(dpi / r.v[i], 1, tol) << "m " << r.m << " c " << c[i];
      EXPECT_NEAR(d4 / (r.v[i] * M_PI / 4), 1, tol) << "m " << r.m << " c " << c[i];
    }
  // Spec 7 #19.
  EXPECT_REL(T, beckmannNormalized(T(1), T(0.2)), 7.95774715, 0);
  EXPECT_REL(T, beckmannNormalized(T(0.9), T(0.5)), 0.759370812, relCond<2>(dpiD, {0.9, 0.5}));
  EXPECT_REL(T, beckmannNormalized(T(0.7), T(1.0)), 0.468206221, relCond<2>(dpiD, {0.7, 1.0}));
}

TYPED_TEST(BrdfValues, BeckmannHandDerived) {
  using T = TypeParam;
  // Peak: tan 0 = 0, so D(1) = 1/(4 m^2) (chapter) and 1/(pi m^2) (normalised).
  for (T m : {T(0.05), T(0.3), T(1), T(2)}) {
    EXPECT_REL(T, beckmann(T(1), m), 1 / (4 * double(m) * double(m)), 0);
    EXPECT_REL(T, beckmannNormalized(T(1), m), 1 / (M_PI * double(m) * double(m)), 0);
  }
  // m = 1 at 45 deg: tan^2 = 1, cos^4 = 1/4: D_pi = e^-1/(pi/4) = 4/(pi e) = 0.468398652,
  // above D_pi(1) = 1/pi: for m > 1/sqrt2 the peak is off the normal.
  double c45 = std::sqrt(0.5);
  EXPECT_REL(T, beckmannNormalized(T(c45), T(1)), 4 / (M_PI * M_E), relCond<2>(dpiD, {c45, 1}));
  EXPECT_GT(beckmannNormalized(T(c45), T(1)), beckmannNormalized(T(1), T(1)));
  // At cos^2 = 1/(2 m^2) (the maximum for m > 1/sqrt2): m = 1 -> 45 deg, checked around it.
  EXPECT_GT(beckmannNormalized(T(c45), T(1)), beckmannNormalized(T(cosd(44)), T(1)));
  EXPECT_GT(beckmannNormalized(T(c45), T(1)), beckmannNormalized(T(cosd(46)), T(1)));
}

TYPED_TEST(BrdfValues, BeckmannDegenerate) {
  using T = TypeParam;
  // Spec 7 #20: cos = 1e-20, 0, -0.3 give exactly 0 (the naive float form gives NaN).
  for (T c : {T(1e-20), T(0), -T(0), T(-0.3), kDen<T>, std::numeric_limits<T>::min(), T(1e-10),
              -kInf<T>, kNaN<T>}) {
    EXPECT_EQ(beckmann(c, T(0.5)), T(0)) << c;
    EXPECT_EQ(beckmannNormalized(c, T(0.5)), T(0)) << c;
  }
  // cos > 1 clamps to 1.
  EXPECT_EQ(beckmann(T(1.5), T(0.5)), beckmann(T(1), T(0.5)));
  EXPECT_EQ(beckmann(kInf<T>, T(0.5)), beckmann(T(1), T(0.5)));
  // m -> 0 and m = 0: clamped to 1e-3, a finite spike 1/(4e-6) = 250000 at the normal, 0 off it.
  for (T m : {T(0), -T(0), T(-1), T(1e-20), kDen<T>, -kInf<T>, T(1e-3)}) {
    EXPECT_REL(T, beckmann(T(1), m), 250000, 0) << m;
    EXPECT_EQ(beckmann(T(0.999), m), T(0)) << m;
  }
  // m NaN -> 0; m huge clamped to 1e3: D(1) = 1/(4e6), finite everywhere down to tiny cos.
  EXPECT_EQ(beckmann(T(1), kNaN<T>), T(0));
  EXPECT_REL(T, beckmann(T(1), kInf<T>), 2.5e-7, 0);
  for (T c : {T(1e-2), T(1e-3), T(1e-4), T(1e-5), T(1e-8)}) {
    T d = beckmann(c, T(1e3));
    EXPECT_TRUE(std::isfinite(d) && d >= T(0)) << c;
  }
}

TYPED_TEST(BrdfValues, GaussianAndTrowbridgeReitz) {
  using T = TypeParam;
  // Both peak at exactly 1 at xi = 0 (acos 1 = 0; m^2/(m^2 + 0) = 1), whatever m.
  for (T m : {T(0), T(1e-3), T(0.1), T(0.5), T(1), T(3), T(1e3), kInf<T>}) {
    EXPECT_EQ(gaussian(T(1), m), T(1)) << m;
    EXPECT_EQ(trowbridgeReitz(T(1), m), T(1)) << m;
  }
  // Gaussian, hand: xi = pi/3 (c = 1/2), m = 1: exp(-(pi/3)^2) = 0.333997186; xi = m: e^-1.
  EXPECT_REL(T, gaussian(T(0.5), T(1)), std::exp(-(M_PI / 3) * (M_PI / 3)), 2);
  EXPECT_REL(T, gaussian(T(std::cos(0.3)), T(0.3)), std::exp(-1.0), 100);
  // Trowbridge-Reitz, hand: m = 1 is uniform (denominator c^2 + s^2 = 1): 1 for every c > 0;
  // m = 1/2, c = 1/2: (1/4 / (1/4 * 1/4 + 3/4))^2 = (4/13)^2 = 16/169;
  // m = 2, c -> 0: (m^2 / (0 + 1))^2 = m^4 = 16.
  for (T c : {T(0.9), T(0.5), T(1e-3), kDen<T>}) EXPECT_REL(T, trowbridgeReitz(c, T(1)), 1, 0);
  EXPECT_REL(T, trowbridgeReitz(T(0.5), T(0.5)), 16.0 / 169, 0);
  EXPECT_REL(T, trowbridgeReitz(T(1e-10), T(2)), 16, 0);
  // cos <= 0 or NaN -> 0; m = 0 / NaN / huge guarded.
  for (T c : {T(0), -T(0), T(-0.5), -kInf<T>, kNaN<T>}) {
    EXPECT_EQ(gaussian(c, T(0.3)), T(0));
    EXPECT_EQ(trowbridgeReitz(c, T(0.3)), T(0));
  }
  EXPECT_EQ(gaussian(T(0.5), kNaN<T>), T(0));
  EXPECT_EQ(trowbridgeReitz(T(0.5), kNaN<T>), T(0));
  EXPECT_EQ(gaussian(T(0.99), T(0)), T(0));  // m -> 1e-3: exp(-(0.1415/1e-3)^2) = 0
  EXPECT_GE(trowbridgeReitz(T(0.99), T(0)), T(0));
  EXPECT_LE(trowbridgeReitz(T(1e-10), kInf<T>), T(1e12));  // m clamped to 1e3: <= m^4
  EXPECT_GT(gaussian(T(1e-6), kInf<T>), T(0.99));          // m = 1e3: nearly flat
}

// ---- Geometry ----------------------------------------------------------------------------------
template <typename T>
T geometryOf(double thetaL, double thetaV) {
  // N = z, L and V in the xz plane; a negative angle puts the vector on the other side.
  Vec3<T> N(0, 0, 1), L(T(sind(thetaL)), 0, T(cosd(thetaL))),
      V(T(sind(thetaV)), 0, T(cosd(thetaV)));
  Vec3<T> H;
  EXPECT_TRUE(halfVector(L, V, H));
  return geometry(glm::dot(N, H), glm::dot(N, V), glm::dot(N, L), glm::dot(V, H));
}

TYPED_TEST(BrdfValues, GeometrySpecCases) {
  using T = TypeParam;
  // Spec 3.3 / 7 #24: L = V = N -> 1; mirror pair at 60 -> 1; L at 80, V = N -> 0.347296355
  // (hand: N.H = V.H = cos 40, so G = 2 cos 80 = 0.347296355); L at 60, V at 85 on the other
  // side -> 0.565933905 (N.H = cos 12.5, V.H = cos 72.5, G = 2 N.H N.V / V.H).
  EXPECT_EQ(geometryOf<T>(0, 0), T(1));
  EXPECT_EQ(geometryOf<T>(60, -60), T(1));
  EXPECT_REL(T, geometryOf<T>(80, 0), 0.347296355, 10);
  EXPECT_REL(T, geometryOf<T>(80, 0), 2 * cosd(80), 10);
  EXPECT_REL(T, geometryOf<T>(60, -85), 0.565933905, 30);
  EXPECT_REL(T, geometryOf<T>(60, -85), 2 * cosd(12.5) * cosd(85) / cosd(72.5), 30);
}

TYPED_TEST(BrdfValues, GeometryLimits) {
  using T = TypeParam;
  // H = N (mirror configuration): N.V = N.L = V.H, so both ratios are 2: G = 1.
  for (T c : {T(1), T(0.5), T(0.01)}) EXPECT_EQ(geometry(T(1), c, c, c), T(1));
  // G ~ N.V as N.V -> 0 (hand: 2 N.H N.V / V.H); this cancels the 1/(N.V) of the BRDF.
  for (T t : {T(1e-3), T(1e-10), T(1e-30)})
    EXPECT_REL(T, geometry(T(0.9), t, T(0.7), T(0.8)), 2 * 0.9 * double(t) / 0.8, 4);
  // Zero where N.V <= 0, N.L <= 0, V.H <= 0 (L = -V) or N.H <= 0; NaN -> 0.
  EXPECT_EQ(geometry(T(0.9), T(0), T(0.7), T(0.8)), T(0));
  EXPECT_EQ(geometry(T(0.9), T(0.5), T(-0.1), T(0.8)), T(0));
  EXPECT_EQ(geometry(T(0.9), T(0.5), T(0.7), T(0)), T(0));
  EXPECT_EQ(geometry(T(0.9), T(0.5), T(0.7), -T(0)), T(0));
  EXPECT_EQ(geometry(T(-0.2), T(0.5), T(0.7), T(0.8)), T(0));
  EXPECT_EQ(geometry(kNaN<T>, T(0.5), T(0.7), T(0.8)), T(0));
  EXPECT_EQ(geometry(T(0.9), T(0.5), T(0.7), kNaN<T>), T(0));
  // Denormal V.H: the ratios would overflow; G is 1. Out-of-range cosines are clamped.
  EXPECT_EQ(geometry(T(0.5), T(0.5), T(0.5), kDen<T>), T(1));
  EXPECT_EQ(geometry(T(2), T(2), T(2), T(2)), T(1));
  EXPECT_EQ(geometry(kInf<T>, kInf<T>, kInf<T>, kInf<T>), T(1));
  EXPECT_EQ(geometry(T(0.5), kDen<T>, T(0.5), T(1)), T(kDen<T> * 1));
}

// ---- Phong and Blinn ---------------------------------------------------------------------------
TYPED_TEST(BrdfValues, PowerTerms) {
  using T = TypeParam;
  for (auto f : {&phong<T>, &blinnPhong<T>}) {
    // Spec 7 #31/#32: (1, n) = 1 for n = 0, 1, 1e6; (0.5, 1e6) = 0 (underflow, not NaN);
    // (-0.5, 10) = 0 and (-0.5, 10.5) = 0 (raw pow: 0.0009765625 and NaN).
    EXPECT_EQ(f(T(1), T(0)), T(1));
    EXPECT_EQ(f(T(1), T(1)), T(1));
    EXPECT_EQ(f(T(1), T(1e6)), T(1));
    EXPECT_EQ(f(T(0.5), T(1e6)), T(0));
    EXPECT_EQ(f(T(-0.5), T(10)), T(0));
    EXPECT_EQ(f(T(-0.5), T(10.5)), T(0));
    // pow(0, 0) = 1; n < 0 is treated as 0, so 1 for every base (the caller masks by N.L > 0).
    EXPECT_EQ(f(T(0), T(0)), T(1));
    EXPECT_EQ(f(T(-0.5), T(0)), T(1));
    EXPECT_EQ(f(T(0.3), T(-5)), T(1));
    EXPECT_EQ(f(T(0), T(-5)), T(1));
    EXPECT_EQ(f(T(0.3), -kInf<T>), T(1));
    // Huge / infinite exponents: 0 below 1, 1 at 1. Base above 1 clamped to 1.
    EXPECT_EQ(f(T(0.9999), T(1e30)), T(0));
    EXPECT_EQ(f(T(0.9999), kInf<T>), T(0));
    EXPECT_EQ(f(T(1), kInf<T>), T(1));
    EXPECT_EQ(f(T(1.5), T(1e6)), T(1));
    EXPECT_EQ(f(kInf<T>, T(3)), T(1));
    EXPECT_EQ(f(kDen<T>, T(2)), T(0));
    EXPECT_EQ(f(kDen<T>, T(0)), T(1));
    // NaN -> 0.
    EXPECT_EQ(f(kNaN<T>, T(0)), T(0));
    EXPECT_EQ(f(T(0.5), kNaN<T>), T(0));
    // Spec 4: cos(1 deg)^500 = 0.926669576, cos(5 deg)^500 = 0.148632235 (x^n has cond = n in x).
    EXPECT_REL(T, f(T(cosd(1)), T(500)), 0.926669576, 500);
    EXPECT_REL(T, f(T(cosd(5)), T(500)), 0.148632235, 500);
    // Half maximum at acos(0.5^(1/n)): 21.0873503 deg (n = 10), 6.73827186 deg (n = 100).
    EXPECT_REL(T, f(T(cosd(21.0873503)), T(10)), 0.5, 10 + 1e8 * 0.4 * 5e-8);
    EXPECT_REL(T, f(T(cosd(6.73827186)), T(100)), 0.5, 100 + 1e8 * 0.14 * 5e-9);
  }
  // Spec 4: 0.999999^1e6 = 0.367879257 exactly, but float(0.999999) = 0.99999898672103882
  // gives 0.363026489 (-1.3 %): input quantisation, not pow.
  if constexpr (!brdftest::kIsFloat<T>)
    EXPECT_REL(T, phong(0.999999, 1e6), 0.367879257, 1e6);
  else
    EXPECT_NEAR(phong(0.999999f, 1e6f), 0.363026489, 4e-8);
}

TYPED_TEST(BrdfValues, PhongVersusBlinnFourTimesRule) {
  using T = TypeParam;
  // Spec 4: max over alpha of |cos^n alpha - cos^(4n)(alpha/2)| (the angle N-H is half the
  // angle R-V in the plane): n = 10 -> 0.0142458144, n = 100 -> 0.00136015359.
  const double n[2] = {10, 100}, want[2] = {0.0142458144, 0.00136015359};
  for (int j = 0; j < 2; ++j) {
    double best = 0;
    for (int i = 0; i <= 200000; ++i) {
      double a = (M_PI / 2) * i / 200000;
      double d = std::abs(double(phong(T(std::cos(a)), T(n[j]))) -
                          double(blinnPhong(T(std::cos(a / 2)), T(4 * n[j]))));
      best = std::max(best, d);
    }
    EXPECT_NEAR(best, want[j], brdftest::kIsFloat<T> ? 2e-5 : 1e-8) << n[j];
  }
}

// ---- Vectors -----------------------------------------------------------------------------------
TYPED_TEST(BrdfValues, HalfVector) {
  using T = TypeParam;
  Vec3<T> H;
  const double r = std::sqrt(0.5);
  // Spec 7 #38.
  ASSERT_TRUE(halfVector(Vec3<T>(1, 0, 0), Vec3<T>(0, 1, 0), H));
  EXPECT_REL(T, H.x, r, 0);
  EXPECT_REL(T, H.y, r, 0);
  EXPECT_EQ(H.z, T(0));
  ASSERT_TRUE(halfVector(Vec3<T>(0, 0, 1), Vec3<T>(0, 0, 1), H));
  EXPECT_EQ(H, Vec3<T>(0, 0, 1));
  ASSERT_TRUE(halfVector(Vec3<T>(T(0.6), 0, T(0.8)), Vec3<T>(T(-0.6), 0, T(0.8)), H));
  EXPECT_EQ(H, Vec3<T>(0, 0, 1));
  // Spec 7 #39: L = -V -> false, H = 0 (no NaN).
  H = Vec3<T>(7);
  EXPECT_FALSE(halfVector(Vec3<T>(1, 0, 0), Vec3<T>(-1, 0, 0), H));
  EXPECT_EQ(H, Vec3<T>(0));
  EXPECT_FALSE(halfVector(Vec3<T>(0), Vec3<T>(0), H));
  EXPECT_EQ(H, Vec3<T>(0));
  // Light direction (0,0,0): H = V, finite (cookTorrance then gives 0 since N.L = 0).
  ASSERT_TRUE(halfVector(Vec3<T>(0), Vec3<T>(0, 0, 1), H));
  EXPECT_EQ(H, Vec3<T>(0, 0, 1));
  // Non-finite -> false, H = 0.
  EXPECT_FALSE(halfVector(Vec3<T>(kNaN<T>, 0, 0), Vec3<T>(0, 0, 1), H));
  EXPECT_EQ(H, Vec3<T>(0));
  EXPECT_FALSE(halfVector(Vec3<T>(kInf<T>, 0, 0), Vec3<T>(0, 0, 1), H));
  EXPECT_FALSE(halfVector(Vec3<T>(kInf<T>, 0, 0), Vec3<T>(-kInf<T>, 0, 0), H));
  const T big = std::numeric_limits<T>::max();
  EXPECT_FALSE(halfVector(Vec3<T>(big, 0, 0), Vec3<T>(big, 0, 0), H));  // L + V overflows
  // Huge and denormal (but finite) sums still normalise: scaled before the length.
  ASSERT_TRUE(halfVector(Vec3<T>(T(1e30), 0, 0), Vec3<T>(0, T(1e30), 0), H));
  EXPECT_REL(T, H.x, r, 0);
  ASSERT_TRUE(halfVector(Vec3<T>(kDen<T>, 0, 0), Vec3<T>(0, kDen<T>, 0), H));
  EXPECT_REL(T, H.y, r, 0);
  // Near-opposite (1e-3 rad): well conditioned; equals the double result for the same inputs.
  Vec3<T> L(1, 0, 0), V(T(-std::cos(1e-3)), T(std::sin(1e-3)), 0);
  ASSERT_TRUE(halfVector(L, V, H));
  glm::dvec3 Hd;
  ASSERT_TRUE(halfVector(glm::dvec3(L), glm::dvec3(V), Hd));
  EXPECT_LT(glm::length(glm::dvec3(H) - Hd), brdftest::kIsFloat<T> ? 1e-6 : 1e-15);
}

TYPED_TEST(BrdfValues, Reflect) {
  using T = TypeParam;
  // Hand: L at angle t in the xz plane, N = z: R = 2 cos t z - L = (-sin t, 0, cos t).
  Vec3<T> N(0, 0, 1);
  for (double t : {0.0, 30.0, 60.0, 89.0}) {
    Vec3<T> L(T(sind(t)), 0, T(cosd(t)));
    Vec3<T> R = p3d::brdf::reflect(L, N);
    EXPECT_NEAR(R.x, -sind(t), 1e-6);
    EXPECT_NEAR(R.z, cosd(t), 1e-6);
    EXPECT_EQ(R, glm::reflect(-L, N));  // glm takes the incident direction
  }
  // L below the surface: R points into it (why phong needs the N.L mask); still finite.
  Vec3<T> R = p3d::brdf::reflect(Vec3<T>(0, 0, -1), N);
  EXPECT_EQ(R, Vec3<T>(0, 0, -1));
  // Non-finite results -> 0.
  EXPECT_EQ(p3d::brdf::reflect(Vec3<T>(kNaN<T>, 0, 0), N), Vec3<T>(0));
  EXPECT_EQ(p3d::brdf::reflect(Vec3<T>(kInf<T>, 0, 0), Vec3<T>(1, 0, 0)), Vec3<T>(0));
  const T big = std::numeric_limits<T>::max();
  EXPECT_EQ(p3d::brdf::reflect(Vec3<T>(0, 0, big), N), Vec3<T>(0));  // 2 big overflows
}

// ---- Cook-Torrance -----------------------------------------------------------------------------
TYPED_TEST(BrdfValues, CookTorranceSpecValue) {
  using T = TypeParam;
  // Spec 3.4 / 7 #27: L at 45, V = N, m = 0.3, n = 1.5: N.H = V.H = cos 22.5 = 0.923879533,
  // F = 0.0404375468, G = 1, D_4 = 0.566646478, rho_s = 0.0103148311.
  Vec3<T> N(0, 0, 1), L(T(sind(45)), 0, T(cosd(45))), V(0, 0, 1), H;
  ASSERT_TRUE(halfVector(L, V, H));
  EXPECT_REL(T, glm::dot(N, H), 0.923879533, 1);
  EXPECT_REL(T, fresnelDielectric(glm::dot(V, H), T(1.5)), 0.0404375468, 1);
  EXPECT_REL(T, beckmann(glm::dot(N, H), T(0.3)), 0.566646478, 20);
  EXPECT_EQ(geometry(glm::dot(N, H), glm::dot(N, V), glm::dot(N, L), glm::dot(V, H)), T(1));
  EXPECT_REL(T, cookTorrance(N, L, V, T(0.3), T(1.5), T(0)), 0.0103148311, 20);
  EXPECT_REL(T, cookTorranceAngles(T(45), T(0), T(0), T(0.3), T(1.5), T(0)), 0.0103148311, 20);
  // = F D_pi G / (4 (N.L)(N.V)): the chapter's D_4 with F/pi is the modern BRDF.
  double modern = 0.0404375468 * beckmannNormalized(0.923879533, 0.3) / (4 * cosd(45));
  EXPECT_NEAR(modern, 0.0103148311, 1e-10);
  // Symmetric in L and V (Helmholtz reciprocity) and in the sign of the azimuth.
  EXPECT_REL(T, cookTorranceAngles(T(0), T(45), T(0), T(0.3), T(1.5), T(0)), 0.0103148311, 20);
  EXPECT_REL(T, cookTorranceAngles(T(30), T(50), T(120), T(0.3), T(1.5), T(0)),
             cookTorranceAngles(T(50), T(30), T(-120), T(0.3), T(1.5), T(0)), 100);
  // phi = 180 and a negative theta_V are the same configuration.
  EXPECT_REL(T, cookTorranceAngles(T(60), T(85), T(180), T(0.3), T(1.5), T(0)),
             cookTorranceAngles(T(60), T(-85), T(0), T(0.3), T(1.5), T(0)), 100);
}

TYPED_TEST(BrdfValues, CookTorranceHandDerived) {
  using T = TypeParam;
  // L = V = N: H = N, N.H = V.H = 1, G = 1, D_4 = 1/(4 m^2), F = F0:
  // rho_s = F0 / (4 pi m^2); n = 1.5, m = 0.3: 0.04 / (0.36 pi) = 0.0353677651.
  EXPECT_REL(T, cookTorranceAngles(T(0), T(0), T(0), T(0.3), T(1.5), T(0)), 0.04 / (0.36 * M_PI),
             0);
  // The same with gold at 550 nm (k > 0 takes the conductor Fresnel): F0 = 0.847477936.
  EXPECT_REL(T, cookTorranceAngles(T(0), T(0), T(0), T(0.3), T(0.350409), T(2.71406)),
             0.8474779360138357 / (0.36 * M_PI), 4);
  // Grazing view: G = 2 N.H N.V / V.H there, so rho_s -> (F/pi) D 2 N.H / (V.H N.L), finite.
  // L at 45, V at 90 (same side): H at 67.5 deg, V.H = cos 22.5.
  double NH = cosd(67.5), VH = cosd(22.5), NL = cosd(45);
  double limit = fresnelDielectric(VH, 1.5) / M_PI * beckmann(NH, 0.3) * 2 * NH / (VH * NL);
  // 1e-3 deg from grazing: within 1e-2 (D's slope there is d ln D/d xi = -357 per radian).
  T nearGrazing = cookTorranceAngles(T(45), T(90 - 1e-3), T(0), T(0.3), T(1.5), T(0));
  EXPECT_NEAR(double(nearGrazing) / limit, 1, 1e-2);
  EXPECT_EQ(cookTorranceAngles(T(45), T(90), T(0), T(0.3), T(1.5), T(0)), T(0));  // N.V = 0
  for (T eps : {T(1e-10), T(1e-30), kDen<T>}) {
    Vec3<T> N(0, 0, 1), L(T(sind(45)), 0, T(cosd(45))), V(1, 0, eps);
    T v = cookTorrance(N, L, V, T(0.3), T(1.5), T(0));
    EXPECT_TRUE(std::isfinite(v) && v >= T(0)) << eps;
    if (eps >= T(1e-30)) {
      EXPECT_NEAR(double(v) / limit, 1, 1e-4) << eps;
    }
  }
}

TYPED_TEST(BrdfValues, CookTorranceDegenerate) {
  using T = TypeParam;
  const T m = T(0.3), n = T(1.5);
  // Spec 7 #29: exactly 0 when N.L <= 0 or N.V <= 0 (cos 90 deg is exactly 0 here).
  EXPECT_EQ(cookTorranceAngles(T(90), T(0), T(0), m, n, T(0)), T(0));
  EXPECT_EQ(cookTorranceAngles(T(0), T(90), T(0), m, n, T(0)), T(0));
  EXPECT_EQ(cookTorranceAngles(T(100), T(10), T(0), m, n, T(0)), T(0));
  EXPECT_EQ(cookTorranceAngles(T(10), T(-100), T(0), m, n, T(0)), T(0));
  EXPECT_EQ(cookTorranceAngles(T(10), T(180), T(0), m, n, T(0)), T(0));
  Vec3<T> N(0, 0, 1), L(T(0.6), 0, T(0.8)), V(T(-0.6), 0, T(0.8));
  // L = -V (one of them below), zero vectors, NaN and Inf: 0.
  EXPECT_EQ(cookTorrance(N, L, -L, m, n, T(0)), T(0));
  EXPECT_EQ(cookTorrance(N, Vec3<T>(0), V, m, n, T(0)), T(0));
  EXPECT_EQ(cookTorrance(Vec3<T>(0), L, V, m, n, T(0)), T(0));
  EXPECT_EQ(cookTorrance(N, Vec3<T>(kNaN<T>), V, m, n, T(0)), T(0));
  EXPECT_EQ(cookTorrance(N, L, V, kNaN<T>, n, T(0)), T(0));
  EXPECT_EQ(cookTorrance(N, L, V, m, kNaN<T>, T(0)), T(0));
  EXPECT_EQ(cookTorrance(N, L, V, m, n, kNaN<T>), T(0));
  EXPECT_EQ(cookTorranceAngles(kNaN<T>, T(0), T(0), m, n, T(0)), T(0));
  EXPECT_EQ(cookTorranceAngles(T(0), kInf<T>, T(0), m, n, T(0)), T(0));
  // m = 0 (clamped to 1e-3): finite; the mirror pair (H = N, G = 1) gets the spike
  // (F(V.H)/pi) (1/(4 1e-6)) / (N.L N.V) with V.H = N.L = N.V = 0.8.
  EXPECT_REL(T, cookTorrance(N, L, V, T(0), n, T(0)),
             fresnelDielectric(0.8, 1.5) / (4 * M_PI * 1e-6) / (0.8 * 0.8), 100);
  EXPECT_EQ(cookTorrance(N, L, Vec3<T>(0, 0, 1), T(0), n, T(0)), T(0));  // off the spike
  // Huge index, huge / denormal vectors, and the divergent mirror-grazing pair: finite.
  EXPECT_TRUE(std::isfinite(cookTorrance(N, L, V, m, T(1e20), T(0))));
  EXPECT_TRUE(std::isfinite(cookTorrance(N, L, V, m, T(1e20), T(1e20))));
  const T big = std::numeric_limits<T>::max();
  EXPECT_TRUE(std::isfinite(cookTorrance(Vec3<T>(0, 0, big), L, V, m, n, T(0))));
  EXPECT_TRUE(std::isfinite(cookTorrance(N, Vec3<T>(kDen<T>, 0, kDen<T>), V, m, n, T(0))));
  const T e = T(1e-30);
  T grazingPair = cookTorrance(N, Vec3<T>(-1, 0, e), Vec3<T>(1, 0, e), T(1e-3), n, T(0));
  EXPECT_TRUE(std::isfinite(grazingPair) && grazingPair > T(0));
}

// ---- Metals ------------------------------------------------------------------------------------
TEST(BrdfMetals, PresetsAndLookup) {
  // Spec 2 values, exactly.
  const MetalPreset* fe = findMetal("Fe");
  ASSERT_NE(fe, nullptr);
  EXPECT_STREQ(fe->source, "Johnson & Christy 1974");
  EXPECT_EQ(fe->n[0], 2.91143);
  EXPECT_EQ(fe->k[2], 2.767);
  EXPECT_EQ(findMetal("fe"), fe);
  EXPECT_EQ(findMetal("FE"), fe);
  EXPECT_EQ(findMetal("iron"), fe);
  EXPECT_EQ(findMetal("Iron"), fe);
  EXPECT_EQ(findMetal("aluminum"), findMetal("Al"));
  EXPECT_EQ(findMetal("ALUMINIUM"), findMetal("al"));
  EXPECT_EQ(findMetal("gold")->n[1], 0.350409);
  EXPECT_EQ(findMetal("silver")->k[0], 4.12877);
  EXPECT_EQ(findMetal("copper")->n[2], 1.16581);
  EXPECT_EQ(findMetal("Xx"), nullptr);
  EXPECT_EQ(findMetal(""), nullptr);
  EXPECT_EQ(findMetal("F"), nullptr);
  // F0 per channel against values computed beforehand (to 2e-6: they were computed from
  // unrounded n, k; e.g. Cu at 550 nm: 0.634137886 printed, 0.634136986 from the 6-digit n, k).
  const char* sym[5] = {"Fe", "Al", "Au", "Ag", "Cu"};
  const double f0[5][3] = {{0.531226777, 0.51235941, 0.495828546},
                           {0.91178632, 0.921026668, 0.924019904},
                           {0.940126607, 0.84747828, 0.385709338},
                           {0.96960269, 0.959807912, 0.918329021},
                           {0.941124724, 0.634137886, 0.55252772}};
  for (int i = 0; i < 5; ++i) {
    const MetalPreset* m = findMetal(sym[i]);
    ASSERT_NE(m, nullptr);
    EXPECT_EQ(m, &kMetals[i]);
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_NEAR(fresnelConductor(1.0, m->n[ch], m->k[ch]) / f0[i][ch], 1, 2e-6) << sym[i] << ch;
      EXPECT_NEAR(fresnelConductor(1.0f, float(m->n[ch]), float(m->k[ch])) / f0[i][ch], 1, 1e-5);
    }
  }
}

}  // namespace
