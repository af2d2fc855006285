// Shared helpers of the brdf tests: the float/double type list, tolerances, adversarial inputs.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "shading/brdf.h"

namespace brdftest {

using Types = ::testing::Types<float, double>;

struct TypeNames {
  template <typename T>
  static std::string GetName(int) {
    return std::is_same_v<T, float> ? "float" : "double";
  }
};

template <typename T>
using Vec3 = glm::vec<3, T>;

// Tolerance for comparing with a reference value given to 9 significant digits (spec) or
// derived exactly: 1e-8 relative in double (a 9-digit value is within 5e-9 of the truth),
// 1e-5 in float (the reference values' float tolerance), plus the input rounding amplified by the
// relative condition number `cond` of the function at that input (|x f'(x) / f(x)|).
template <typename T>
double relTol(double cond = 0) {
  return std::is_same_v<T, float> ? 1e-5 + cond * 1.2e-7 : 1e-8 + cond * 2.3e-16;
}

// Relative condition number sum_i |x_i df/dx_i / f|, by central differences on the double
// implementation `f` (a callable taking std::array<double, N>).
template <size_t N, typename Fn>
double relCond(Fn f, std::array<double, N> x) {
  double f0 = f(x);
  if (f0 == 0) return 0;
  double sum = 0;
  for (size_t i = 0; i < N; ++i) {
    if (x[i] == 0) continue;
    double h = std::abs(x[i]) * 1e-6;
    auto xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    sum += std::abs(x[i] * (f(xp) - f(xm)) / (2 * h) / f0);
  }
  return sum;
}

template <typename T>
constexpr bool kIsFloat = std::is_same_v<T, float>;

// EXPECT_REL(T, got, want, cond): |got - want| <= relTol<T>(cond) |want|.
template <typename T>
::testing::AssertionResult relNear(const char* ge, const char* we, const char*, double g, double w,
                                   double cond) {
  double t = relTol<T>(cond);
  if (std::abs(g - w) <= t * std::abs(w)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << ge << " = " << g << ", want " << we << " = " << w << " (rel err "
         << std::abs(g - w) / std::abs(w) << ", tol " << t << ")";
}
#define EXPECT_REL(T, got, want, ...) \
  EXPECT_PRED_FORMAT3(brdftest::relNear<T>, double(got), double(want), double(__VA_ARGS__))

template <typename T>
bool isFinite(T x) {
  return std::isfinite(x);
}

// Adversarial scalars: signed zeros, denormals, the smallest normal, epsilon neighbourhoods
// of 0 and +-1, the special thresholds of the functions, huge values, infinities and NaN.
template <typename T>
std::vector<T> adversarial() {
  using L = std::numeric_limits<T>;
  std::vector<T> v = {T(0),
                      -T(0),
                      L::denorm_min(),
                      -L::denorm_min(),
                      L::min(),
                      -L::min(),
                      T(1e-30),
                      T(-1e-30),
                      T(1e-20),
                      T(1e-10),
                      T(-1e-10),
                      L::epsilon(),
                      -L::epsilon(),
                      T(1) - L::epsilon(),
                      T(1) + L::epsilon(),
                      -(T(1) - L::epsilon()),
                      -(T(1) + L::epsilon()),
                      T(0.5),
                      T(-0.5),
                      T(1),
                      T(-1),
                      T(2),
                      T(-2),
                      T(1e-3),
                      T(1e3),
                      T(1e10),
                      T(1e20),
                      T(-1e20),
                      T(1e30),
                      L::max(),
                      -L::max(),
                      L::infinity(),
                      -L::infinity(),
                      L::quiet_NaN(),
                      T(3.7320508),
                      T(0.70710678),
                      T(0.74535599),
                      T(1.5),
                      T(1) / T(1.5)};
  return v;
}

// A random scalar: with probability 1/4 an adversarial value, else `typical()`.
template <typename T, typename Rng, typename Typical>
T sample(Rng& rng, const std::vector<T>& adv, Typical typical) {
  std::uniform_int_distribution<int> pick(0, 3);
  if (pick(rng) == 0) {
    std::uniform_int_distribution<size_t> i(0, adv.size() - 1);
    return adv[i(rng)];
  }
  return typical(rng);
}

}  // namespace brdftest
