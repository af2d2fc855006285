// brdf.h - the chapter's specular reflection models (section 13.2), header-only, for float
// and double: the independent reference. The renderers never include it: they run
// runtime/shading/lighting.h, the same stable forms written once in float for C++ and GLSL,
// which tests/brdf/test_shared.cpp holds to this text in double (`brdf` prints this one,
// `brdf --float` that one). The corrections to the chapter's formulas are explained below
// and in docs/shading/*.md, with their sources (Blinn 1977, Cook and Torrance 1982, pbrt-v4).
//
// Conventions shared by every function:
//  * No input makes NaN or Inf: NaN, +-Inf, negative, denormal and huge arguments all give
//    a finite value in the documented range. A NaN argument gives 0 ("contributes nothing").
//  * Cosines are clamped to their range ([-1, 1] or [0, 1]) first, so a dot product of unit
//    vectors that rounds to 1.0000001 is harmless.
//  * Every sqrt, pow, division and normalisation is guarded by the test written beside it.
//  * Directions point away from the surface: L to the light, V to the eye, N the normal.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace p3d::brdf {

template <typename T> inline constexpr T kPi = T(3.14159265358979323846L);
// Roughness m is clamped to [kMinRoughness, kMaxRoughness]: m = 0 would be a delta (0/0),
// and above 1e3 the distributions' values (up to ~m^2) would leave the float range.
template <typename T> inline constexpr T kMinRoughness = T(1e-3);
template <typename T> inline constexpr T kMaxRoughness = T(1e3);

namespace detail {
template <typename T> inline bool isNaN(T x) { return x != x; }
template <typename T> inline T clampT(T x, T lo, T hi) { return x < lo ? lo : (x > hi ? hi : x); }
template <typename T> inline bool finite3(const glm::vec<3, T>& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
// |u|^2 / |v|^2 of two complex numbers, via hypot (no overflow, no underflow of squares).
// Every caller has |u| <= |v| analytically, so v = 0 means u = 0 too: that limit is 1.
template <typename T> inline T absRatio2(T ur, T ui, T vr, T vi) {
  T den = std::hypot(vr, vi);
  if (!(den > T(0))) return T(1);
  T r = std::hypot(ur, ui) / den;
  return std::min(r * r, T(1));
}
// Principal square root a + ib of x + iy with y >= 0 (then a >= 0 and b >= 0).
template <typename T> inline void csqrtUpper(T x, T y, T& a, T& b) {
  T r = std::hypot(x, y);
  if (x >= T(0)) {
    a = std::sqrt((r + x) / T(2));
    b = a > T(0) ? y / (T(2) * a) : T(0);
  } else {
    b = std::sqrt((r - x) / T(2));  // > 0 because x < 0
    a = y / (T(2) * b);
  }
}
// sin and cos of an angle in degrees, exact at multiples of 90 (cos 90 deg = 0, not 6e-17).
template <typename T> inline void sinCosDeg(T deg, T& s, T& c) {
  T x = std::fmod(deg, T(360));            // exact; NaN/Inf stay NaN
  T q = std::round(x / T(90));             // quadrant, -4..4
  T y = (x - T(90) * q) * (kPi<T> / T(180));  // |y| <= pi/4
  T sy = std::sin(y), cy = std::cos(y);
  int iq = std::isfinite(q) ? ((int(q) % 4) + 4) % 4 : 0;
  switch (iq) {
    case 0: s = sy; c = cy; break;
    case 1: s = cy; c = -sy; break;
    case 2: s = -sy; c = -cy; break;
    default: s = -cy; c = sy; break;
  }
}
}  // namespace detail

// ---- Fresnel reflectance F_lambda ------------------------------------------------------------
// The chapter (13.4): F = 1/2 { sin^2(t1-t2)/sin^2(t1+t2) - tan^2(t1-t2)/tan^2(t1+t2) }.
// Corrected: the "-" is a typo for "+" (the two ratios are Rs and Rp, F = (Rs+Rp)/2), and the
// angle form is 0/0 at t1 = 0 and needs t2 = asin(sin t1 / n), NaN under total internal
// reflection. So we use Cook-Torrance 1982's cosine form, c = cos t1, g = n cos t2:
//   g^2 = n^2 - sin^2 t1 = (n-1)(n+1) + c^2     (g^2 <= 0: total internal reflection, F = 1)
//   (n^2 - s^2 when n < c: each form is the one that does not round away small g^2)
//   rs = (c - g)/(c + g) = -(n^2 - 1)/(c + g)^2  (no cancellation for n near 1)
//   rp = -rs (c g - s^2)/(c g + s^2),  s^2 = (1 - c)(1 + c),   F = (rs^2 + rp^2) / 2.
// For n > 1 every term is divided by n first, so no n^2 is formed (n = 1e20 in float is fine).
// Equal to pbrt-v4 FrDielectric to rounding.
//   cosTheta: clamped to [-1, 1]; < 0 means the ray arrives from inside (n -> 1/n, c -> |c|).
//   n: relative index n_t / n_i. n <= 0 is treated as n = 1 (no interface, as the GLSL
//      mirror); n = +Inf is a perfect mirror, F = 1. NaN -> 0.
//   c = 0 (grazing) gives 1 for every n, including the ill-posed (c = 0, n = 1): pbrt-v4's
//   choice (the limit along c -> 0); n = 1 with c != 0 gives exactly 0.
//   Range [0, 1]. Non-increasing in c only for 2 - sqrt(3) <= n <= 2 + sqrt(3) (F dips below
//   F0 outside; the bound below 1 is the one above seen from the other side).
template <typename T> T fresnelDielectric(T cosTheta, T n) {
  using detail::isNaN;
  if (isNaN(cosTheta) || isNaN(n)) return T(0);
  if (!(n > T(0))) n = T(1);
  T c = detail::clampT(cosTheta, T(-1), T(1));
  if (c == T(0)) return T(1);                        // grazing (also catches -0)
  T eta = n;
  if (c < T(0)) { c = -c; eta = T(1) / n; }          // from inside: swap the media
  // Scale by rho = max(eta, 1): ir = 1/rho, e = eta/rho (eta = +Inf gives ir = 0: F = 1).
  T ir = eta > T(1) ? T(1) / eta : T(1), e = eta > T(1) ? T(1) : eta;
  T cr = c * ir, s2 = (T(1) - c) * (T(1) + c);     // s2 = sin^2 t1; 1 - c exact near 1
  T n2m1 = (e - ir) * (e + ir);                      // (n^2 - 1) / rho^2
  // (g / rho)^2, from whichever form rounds less: n^2 - s^2 when n < c, else (n^2 - 1) + c^2.
  T g2 = eta < c ? eta * eta - s2 : n2m1 + cr * cr;
  if (eta < T(1) && !(g2 > T(0))) return T(1);       // total internal reflection
  T g = std::sqrt(std::max(g2, T(0)));               // g2 = 0 only by underflow (n = 1)
  T gpc = g + cr;                                    // (g + c) / rho > 0
  T rs = -(n2m1 / gpc) / gpc;                        // (c - g)/(c + g), |rs| <= 1
  T cg = c * g, s2r = s2 * ir;                       // c g / rho, s^2 / rho
  T den = cg + s2r;                                  // > 0 (both >= 0, not both 0)
  T b = den > T(0) ? detail::clampT((cg - s2r) / den, T(-1), T(1)) : T(1);  // -rp / rs
  return detail::clampT(rs * rs * (T(1) + b * b) / T(2), T(0), T(1));
}

// Conductor (metal) with complex index eta = n + ik: the same formula in complex
// numbers (as pbrt-v4 FrComplex), w = eta cos t2 = sqrt(eta^2 - sin^2 t1) (principal root,
// Re w >= 0 and Im w >= 0):
//   Rs = |c - w|^2/|c + w|^2 = |eta^2 - 1|^2/|c + w|^4,
//   Rp = Rs |c w - s^2|^2/|c w + s^2|^2,   F = (Rs + Rp) / 2,
// every term divided by rho = max(n, k, 1) first, so no square overflows; with k = 0 the
// steps are the dielectric's above (equal to rounding; under TIR ~1 instead of exactly 1).
//   cosTheta: clamped to [0, 1] (light cannot come from inside a metal); c = 0 gives 1.
//   n, k: negative values are clamped to 0 (eta = 0 is the limit F = 1); +Inf gives 1;
//   NaN -> 0. F0 = ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
//   Range [0, 1]. Not monotone in c (metals dip before grazing).
template <typename T> T fresnelConductor(T cosTheta, T n, T k) {
  using detail::isNaN;
  if (isNaN(cosTheta) || isNaN(n) || isNaN(k)) return T(0);
  T c = detail::clampT(cosTheta, T(0), T(1));
  if (c == T(0)) return T(1);
  n = std::max(n, T(0));
  k = std::max(k, T(0));
  const T inf = std::numeric_limits<T>::infinity();
  if (n == inf || k == inf) return T(1);
  T rho = std::max(std::max(n, k), T(1));
  T ir = T(1) / rho, ne = n / rho, ke = k / rho, cr = c * ir;
  T s2 = (T(1) - c) * (T(1) + c);
  T zr = (ne - ir) * (ne + ir) - ke * ke, zi = T(2) * ne * ke;  // (eta^2 - 1) / rho^2
  // Re (w / rho)^2 = (n^2 - k^2 - s^2) / rho^2, rounded as in the dielectric.
  T wr2 = n < c ? (ne - ke) * (ne + ke) - s2 * ir * ir : zr + cr * cr;
  T a, b;                                                       // w / rho = a + ib
  detail::csqrtUpper(wr2, zi, a, b);
  T v = std::hypot(cr + a, b);                                  // |c + w| / rho
  T rs = v > T(0) ? std::min(std::hypot(zr, zi) / v / v, T(1)) : T(1);  // |rs|
  T s2r = s2 * ir;
  T Rs = rs * rs;
  T Rp = Rs * detail::absRatio2(c * a - s2r, c * b, c * a + s2r, c * b);
  return detail::clampT((Rs + Rp) / T(2), T(0), T(1));
}

// ---- Microfacet distributions D(xi), xi = angle between N and H --------------------------------
namespace detail {
// Shared guards: returns false when the result is 0 (cos <= 0 or NaN), clamps c and m.
template <typename T> inline bool prepDistribution(T& c, T& m) {
  if (!(c > T(0)) || isNaN(m)) return false;
  c = std::min(c, T(1));
  m = clampT(m, kMinRoughness<T>, kMaxRoughness<T>);
  return true;
}
// exp(-tan^2 xi / m^2) / (scale m^2 cos^4 xi) with tan^2 = (1-c)(1+c)/c^2 (never tan(acos c)).
template <typename T> inline T beckmannScaled(T c, T m, T scale) {
  if (!prepDistribution(c, m)) return T(0);
  T c2 = c * c;
  if (!(c2 > T(0))) return T(0);                     // tiny cos: c^2 underflows; D is 0
  T tan2 = (T(1) - c) * (T(1) + c) / c2;             // may be +Inf for tiny c: fine
  T e = std::exp(-(tan2 / m) / m);
  if (!(e > T(0))) return T(0);                      // exp underflow: no 0 * Inf below
  T q = T(1) / (m * c2);                             // finite: e > 0 needs c >~ 1e-4 / m
  return e * q * q / scale;
}
}  // namespace detail

// The chapter's Beckmann distribution (13.5), exactly as printed:
//   D = 1/(4 m^2 cos^4 xi) exp(-(tan xi / m)^2).
// It is NOT normalised: the integral of D cos xi over the hemisphere is pi/4, not 1. That is
// right only together with the F/pi of (13.3): (F/pi) D_4 = F D_pi / 4, the modern microfacet
// BRDF. Do not mix it with the normalised D below or with Cook-Torrance 1982's 1/(m^2 cos^4).
//   cosXi <= 0 or NaN -> 0; tiny cos -> 0 (c^2 or exp underflow, never 0/0);
//   m clamped to [1e-3, 1e3]. Decreasing in xi iff m <= 1/sqrt(2), range [0, 1/(4 m^2)];
//   for larger m the peak is off the normal, at cos^2 = 1/(2 m^2): m^2 exp(1/m^2 - 2).
template <typename T> T beckmann(T cosXi, T m) { return detail::beckmannScaled(cosXi, m, T(4)); }

// Normalised Beckmann (pbrt, mitsuba, Walter 2007): exp(-tan^2 xi/m^2) / (pi m^2 cos^4 xi),
// integral of D cos xi over the hemisphere = 1. Same guards as beckmann.
template <typename T> T beckmannNormalized(T cosXi, T m) {
  return detail::beckmannScaled(cosXi, m, kPi<T>);
}

// Blinn 1977's Gaussian distribution: D = exp(-(xi/m)^2), xi = acos(cosXi) in radians.
// Peak 1 at xi = 0. cosXi <= 0 or NaN -> 0; m clamped to [1e-3, 1e3]. Range [0, 1].
template <typename T> T gaussian(T cosXi, T m) {
  if (!detail::prepDistribution(cosXi, m)) return T(0);
  T r = std::acos(cosXi) / m;                        // acos of a value in (0, 1]: finite
  return std::exp(-r * r);
}

// Blinn 1977's ellipsoid (Trowbridge-Reitz) distribution:
//   D = (m^2 / (cos^2 xi (m^2 - 1) + 1))^2, written with the denominator as c^2 m^2 + sin^2 xi
//   (a sum of non-negative terms, > 0). Peak 1 at xi = 0. cosXi <= 0 or NaN -> 0;
//   m clamped to [1e-3, 1e3]. Range [0, max(1, m^4)].
template <typename T> T trowbridgeReitz(T cosXi, T m) {
  T c = cosXi;
  if (!detail::prepDistribution(c, m)) return T(0);
  T m2 = m * m;
  T q = m2 / (c * c * m2 + (T(1) - c) * (T(1) + c));
  return q * q;
}

// ---- Geometric attenuation G --------------------------------------------------------------------
// Torrance-Sparrow V-grooves (as Cook-Torrance 1982): shadowing and masking,
//   G = min(1, 2(N.H)(N.V)/(V.H), 2(N.H)(N.L)/(V.H)).
// Computed as x = 2 (N.H) min(N.V, N.L); G = x >= V.H ? 1 : x / V.H (no division overflow).
// Arguments are cosines, clamped to [-1, 1]. 0 where N.V <= 0, N.L <= 0, V.H <= 0 or N.H <= 0
// (or NaN). Range [0, 1].
template <typename T> T geometry(T NdotH, T NdotV, T NdotL, T VdotH) {
  if (!(NdotH > T(0)) || !(NdotV > T(0)) || !(NdotL > T(0)) || !(VdotH > T(0))) return T(0);
  NdotH = std::min(NdotH, T(1));
  VdotH = std::min(VdotH, T(1));
  T x = T(2) * NdotH * std::min(std::min(NdotV, NdotL), T(1));
  return x >= VdotH ? T(1) : x / VdotH;
}

// ---- Phong and Blinn power terms ----------------------------------------------------------------
// The chapter (13.1): I = W(alpha) I_i cos^n(gamma) = W(alpha) I_i (R.V)^n. Corrected: the
// base is clamped first, max(R.V, 0) (raw pow of a negative base lights the far side for even
// n and is NaN for fractional n); the caller masks by N.L > 0 and multiplies by W and I_i.
// Conventions: base clamped to [0, 1]; pow(0, 0) = 1 (so n = 0 gives 1 everywhere: mask!);
// n < 0 is treated as 0; n = +Inf gives 0 below 1; huge n underflows to 0. NaN -> 0.
// Range [0, 1].
template <typename T> T phong(T RdotV, T n) {
  if (detail::isNaN(RdotV) || detail::isNaN(n)) return T(0);
  return std::pow(detail::clampT(RdotV, T(0), T(1)), std::max(n, T(0)));  // C99 pow(0,0) = 1
}

// Blinn-Phong: max(N.H, 0)^n, the same conventions as phong. (N.H)^(4n) ~ (R.V)^n in the plane.
template <typename T> T blinnPhong(T NdotH, T n) { return phong(NdotH, n); }

// ---- Vectors ------------------------------------------------------------------------------------
// The chapter (13.2): H = (L + V) / ||L + V||, the bisector of unit L and V.
// Returns false and H = (0,0,0) when L + V is 0 (L = -V: one of them is below the surface, so
// the specular term is 0) or not finite. L + V is scaled by its largest component before the
// length is taken, so huge or denormal inputs still normalise.
template <typename T>
bool halfVector(const glm::vec<3, T>& L, const glm::vec<3, T>& V, glm::vec<3, T>& H) {
  glm::vec<3, T> s = L + V;
  T big = std::max(std::max(std::abs(s.x), std::abs(s.y)), std::abs(s.z));
  H = glm::vec<3, T>(T(0));
  if (!(big > T(0)) || !std::isfinite(big) || !detail::finite3(s)) return false;
  s /= big;                                          // largest component is +-1
  T len = std::sqrt(glm::dot(s, s));                 // in [1, sqrt(3)]
  H = s / len;
  return true;
}

// Mirror direction of L about N: R = 2 (N.L) N - L (L toward the light; note glm::reflect
// takes the incident direction, glm::reflect(-L, N) = R). N unit. A non-finite result (NaN or
// huge inputs) gives (0,0,0).
template <typename T>
glm::vec<3, T> reflect(const glm::vec<3, T>& L, const glm::vec<3, T>& N) {
  glm::vec<3, T> R = T(2) * glm::dot(N, L) * N - L;
  return detail::finite3(R) ? R : glm::vec<3, T>(T(0));
}

// ---- Cook-Torrance ------------------------------------------------------------------------------
// The chapter (13.3): rho_s = (F_lambda / pi) D G / ((N.L)(N.V)), with D = beckmann (13.5,
// the 1/(4 m^2) form, which the F/pi makes equal to F D_pi G / (4 (N.L)(N.V))) and
// F = fresnelConductor(V.H, n, k) if k > 0, else fresnelDielectric(V.H, n).
// N, L, V unit. Returns rho_s itself (a BRDF value, may exceed 1; the light reflected is
// rho_s E with E = I (N.L)). Exactly 0 when N.L <= 0 or N.V <= 0 (or NaN).
// G / ((N.L)(N.V)) is evaluated as min(1/(N.L N.V), 2 N.H/(V.H N.L), 2 N.H/(V.H N.V)), so the
// grazing view (N.V -> 0) stays finite: G's N.V cancels. Where the model itself diverges
// (L and V both grazing, mirror images of each other) the value is capped at the largest
// finite T.
template <typename T>
T cookTorrance(const glm::vec<3, T>& N, const glm::vec<3, T>& L, const glm::vec<3, T>& V,
               T m, T n, T k) {
  if (detail::isNaN(m) || detail::isNaN(n) || detail::isNaN(k)) return T(0);
  T NdotL = glm::dot(N, L), NdotV = glm::dot(N, V);
  if (!(NdotL > T(0)) || !(NdotV > T(0))) return T(0);
  glm::vec<3, T> H;
  if (!halfVector(L, V, H)) return T(0);
  NdotL = std::min(NdotL, T(1));
  NdotV = std::min(NdotV, T(1));
  T NdotH = std::min(glm::dot(N, H), T(1)), VdotH = std::min(glm::dot(V, H), T(1));
  if (!(NdotH > T(0)) || !(VdotH > T(0))) return T(0);
  T F = k > T(0) ? fresnelConductor(VdotH, n, k) : fresnelDielectric(VdotH, n);
  T D = beckmann(NdotH, m);
  if (!(F > T(0)) || !(D > T(0))) return T(0);
  // G / (N.L N.V) with G = min(1, 2 N.H N.V / V.H, 2 N.H N.L / V.H), term by term.
  T twoHV = T(2) * NdotH / VdotH;                    // VdotH > 0; may be large, not NaN
  T GoverLV = std::min(std::min((T(1) / NdotL) / NdotV, twoHV / NdotL), twoHV / NdotV);
  T rho = (F / kPi<T>) * D * GoverLV;
  const T maxT = std::numeric_limits<T>::max();
  return rho < maxT ? rho : maxT;                    // +Inf only in the divergent case
}

// The same from angles in DEGREES: N = z, L = (sin tL, 0, cos tL),
// V = (sin tV cos phi, sin tV sin phi, cos tV); phi is the azimuth between L and V (phi = 180,
// or a negative tV, puts V on the other side of N). cos 90 deg is exactly 0, so tL = 90 gives 0.
template <typename T> T cookTorranceAngles(T thetaL, T thetaV, T phi, T m, T n, T k) {
  T sL, cL, sV, cV, sP, cP;
  detail::sinCosDeg(thetaL, sL, cL);
  detail::sinCosDeg(thetaV, sV, cV);
  detail::sinCosDeg(phi, sP, cP);
  glm::vec<3, T> N(T(0), T(0), T(1)), L(sL, T(0), cL), V(sV * cP, sV * sP, cV);
  return cookTorrance(N, L, V, m, n, k);
}

}  // namespace p3d::brdf
