// simd.h - the CPU renderer's one SIMD wrapper: four lanes of float or of int32.
//
// The rasteriser (raster.cpp) works on four pixels of a row at a time: their edge functions,
// depths, colours. `sse::` maps each operation to one SSE2 instruction (every x86-64 CPU has
// SSE2, so no run-time dispatch); `scalar::` is the same four lanes in plain C++, for other CPUs
// and as the reference the tests hold `sse::` to (tests/unit/test_cpu_renderer.cpp draws the
// same tiles both ways and compares them bit for bit). Only operations that IEEE 754 defines
// exactly are used (no approximate reciprocal, no fused multiply-add), so both give the same
// bits. A lane mask is an I4 whose lanes are all ones (true) or zero (false).
//
// The rasteriser is a template on the lane set: `Sse` or `Scalar` below.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace p3d::cpu {

namespace scalar {

struct F4 {
  float v[4];
};
struct I4 {
  int32_t v[4];
};

inline F4 splat(float a) { return {{a, a, a, a}}; }
inline F4 lanes(float a, float b, float c, float d) { return {{a, b, c, d}}; }
inline F4 load(const float* p) { F4 r; std::memcpy(r.v, p, 16); return r; }
inline void store(float* p, F4 a) { std::memcpy(p, a.v, 16); }
#define P3D_LANEWISE(T, op, expr) \
  inline T op(T a, T b) {         \
    T r;                          \
    for (int i = 0; i < 4; i++) r.v[i] = expr; \
    return r;                     \
  }
P3D_LANEWISE(F4, operator+, a.v[i] + b.v[i])
P3D_LANEWISE(F4, operator-, a.v[i] - b.v[i])
P3D_LANEWISE(F4, operator*, a.v[i] * b.v[i])
P3D_LANEWISE(F4, operator/, a.v[i] / b.v[i])
// minps / maxps: the second operand where either is NaN (so min(x, hi) of a NaN is hi).
P3D_LANEWISE(F4, min, a.v[i] < b.v[i] ? a.v[i] : b.v[i])
P3D_LANEWISE(F4, max, a.v[i] > b.v[i] ? a.v[i] : b.v[i])
P3D_LANEWISE(I4, operator+, int32_t(uint32_t(a.v[i]) + uint32_t(b.v[i])))
P3D_LANEWISE(I4, operator|, a.v[i] | b.v[i])
P3D_LANEWISE(I4, operator&, a.v[i] & b.v[i])
P3D_LANEWISE(I4, andNot, ~a.v[i] & b.v[i])  // (~a) & b, as pandn
#undef P3D_LANEWISE
inline I4 operator<=(F4 a, F4 b) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = a.v[i] <= b.v[i] ? -1 : 0;
  return r;
}
inline I4 operator<(F4 a, F4 b) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = a.v[i] < b.v[i] ? -1 : 0;
  return r;
}
inline I4 operator==(I4 a, I4 b) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = a.v[i] == b.v[i] ? -1 : 0;
  return r;
}
inline I4 splatI(int32_t a) { return {{a, a, a, a}}; }
inline I4 lanesI(int32_t a, int32_t b, int32_t c, int32_t d) { return {{a, b, c, d}}; }
inline I4 loadI(const uint32_t* p) { I4 r; std::memcpy(r.v, p, 16); return r; }
inline void storeI(uint32_t* p, I4 a) { std::memcpy(p, a.v, 16); }
// All ones where the lane is negative (an arithmetic shift by 31).
inline I4 negative(I4 a) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = a.v[i] < 0 ? -1 : 0;
  return r;
}
inline I4 shiftRight(I4 a, int n) {  // logical
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = int32_t(uint32_t(a.v[i]) >> n);
  return r;
}
inline I4 shiftLeft(I4 a, int n) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = int32_t(uint32_t(a.v[i]) << n);
  return r;
}
// To the nearest whole number, halves to even (cvtps2dq in the default rounding mode); only
// used on values in [0, 256), as GL's llvmpipe converts a colour to 8 bits.
inline I4 roundToInt(F4 a) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = int32_t(std::nearbyint(a.v[i]));
  return r;
}
// Truncation toward zero (cvttps2dq); only used on values in [0, 256).
inline I4 truncate(F4 a) {
  I4 r;
  for (int i = 0; i < 4; i++) r.v[i] = int32_t(a.v[i]);
  return r;
}
inline F4 toFloat(I4 a) {
  F4 r;
  for (int i = 0; i < 4; i++) r.v[i] = float(a.v[i]);
  return r;
}
inline F4 select(I4 m, F4 a, F4 b) {
  F4 r;
  for (int i = 0; i < 4; i++) r.v[i] = m.v[i] ? a.v[i] : b.v[i];
  return r;
}
inline I4 select(I4 m, I4 a, I4 b) { return (m & a) | andNot(m, b); }
inline int bits(I4 m) { return (m.v[0] < 0) | (m.v[1] < 0) << 1 | (m.v[2] < 0) << 2 | (m.v[3] < 0) << 3; }
inline float lane(F4 a, int i) { return a.v[i]; }
inline int32_t lane(I4 a, int i) { return a.v[i]; }
inline int32_t first(I4 a) { return a.v[0]; }
inline float maxLane(F4 a) {
  float m = a.v[0];
  for (int i = 1; i < 4; i++) m = a.v[i] > m ? a.v[i] : m;
  return m;
}

}  // namespace scalar

#if defined(__SSE2__)
namespace sse {

struct F4 {
  __m128 v;
};
struct I4 {
  __m128i v;
};

inline F4 splat(float a) { return {_mm_set1_ps(a)}; }
inline F4 lanes(float a, float b, float c, float d) { return {_mm_setr_ps(a, b, c, d)}; }
inline F4 load(const float* p) { return {_mm_loadu_ps(p)}; }
inline void store(float* p, F4 a) { _mm_storeu_ps(p, a.v); }
inline F4 operator+(F4 a, F4 b) { return {_mm_add_ps(a.v, b.v)}; }
inline F4 operator-(F4 a, F4 b) { return {_mm_sub_ps(a.v, b.v)}; }
inline F4 operator*(F4 a, F4 b) { return {_mm_mul_ps(a.v, b.v)}; }
inline F4 operator/(F4 a, F4 b) { return {_mm_div_ps(a.v, b.v)}; }
inline F4 min(F4 a, F4 b) { return {_mm_min_ps(a.v, b.v)}; }
inline F4 max(F4 a, F4 b) { return {_mm_max_ps(a.v, b.v)}; }
inline I4 operator<=(F4 a, F4 b) { return {_mm_castps_si128(_mm_cmple_ps(a.v, b.v))}; }
inline I4 operator<(F4 a, F4 b) { return {_mm_castps_si128(_mm_cmplt_ps(a.v, b.v))}; }
inline I4 operator==(I4 a, I4 b) { return {_mm_cmpeq_epi32(a.v, b.v)}; }
inline I4 splatI(int32_t a) { return {_mm_set1_epi32(a)}; }
inline I4 lanesI(int32_t a, int32_t b, int32_t c, int32_t d) { return {_mm_setr_epi32(a, b, c, d)}; }
inline I4 loadI(const uint32_t* p) { return {_mm_loadu_si128(reinterpret_cast<const __m128i*>(p))}; }
inline void storeI(uint32_t* p, I4 a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a.v); }
inline I4 operator+(I4 a, I4 b) { return {_mm_add_epi32(a.v, b.v)}; }
inline I4 operator|(I4 a, I4 b) { return {_mm_or_si128(a.v, b.v)}; }
inline I4 operator&(I4 a, I4 b) { return {_mm_and_si128(a.v, b.v)}; }
inline I4 andNot(I4 a, I4 b) { return {_mm_andnot_si128(a.v, b.v)}; }
inline I4 negative(I4 a) { return {_mm_srai_epi32(a.v, 31)}; }
inline I4 shiftRight(I4 a, int n) { return {_mm_srli_epi32(a.v, n)}; }
inline I4 shiftLeft(I4 a, int n) { return {_mm_slli_epi32(a.v, n)}; }
inline I4 roundToInt(F4 a) { return {_mm_cvtps_epi32(a.v)}; }
inline I4 truncate(F4 a) { return {_mm_cvttps_epi32(a.v)}; }
inline F4 toFloat(I4 a) { return {_mm_cvtepi32_ps(a.v)}; }
inline F4 select(I4 m, F4 a, F4 b) {
  const __m128 mf = _mm_castsi128_ps(m.v);
  return {_mm_or_ps(_mm_and_ps(mf, a.v), _mm_andnot_ps(mf, b.v))};
}
inline I4 select(I4 m, I4 a, I4 b) { return (m & a) | andNot(m, b); }
inline int bits(I4 m) { return _mm_movemask_ps(_mm_castsi128_ps(m.v)); }
inline float lane(F4 a, int i) {
  alignas(16) float f[4];
  _mm_store_ps(f, a.v);
  return f[i];
}
inline int32_t lane(I4 a, int i) {
  alignas(16) int32_t f[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(f), a.v);
  return f[i];
}
inline int32_t first(I4 a) { return _mm_cvtsi128_si32(a.v); }
inline float maxLane(F4 a) {
  __m128 m = _mm_max_ps(a.v, _mm_shuffle_ps(a.v, a.v, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm_max_ps(m, _mm_shuffle_ps(m, m, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm_cvtss_f32(m);
}

}  // namespace sse
#endif

// The lane sets the rasteriser is instantiated with.
// (The functions that take no lane argument, which argument-dependent lookup cannot find.)
#define P3D_LANE_SET(ns)                                                          \
  using F4 = ns::F4;                                                              \
  using I4 = ns::I4;                                                              \
  static F4 splat(float a) { return ns::splat(a); }                               \
  static F4 lanes(float a, float b, float c, float d) { return ns::lanes(a, b, c, d); } \
  static F4 load(const float* p) { return ns::load(p); }                          \
  static I4 splatI(int32_t a) { return ns::splatI(a); }                           \
  static I4 lanesI(int32_t a, int32_t b, int32_t c, int32_t d) { return ns::lanesI(a, b, c, d); } \
  static I4 loadI(const uint32_t* p) { return ns::loadI(p); }
struct Scalar {
  P3D_LANE_SET(scalar)
  static constexpr const char* name = "scalar";
};
#if defined(__SSE2__)
struct Sse {
  P3D_LANE_SET(sse)
  static constexpr const char* name = "SSE2";
};
using Lanes = Sse;
#else
using Lanes = Scalar;
#endif
#undef P3D_LANE_SET

}  // namespace p3d::cpu
