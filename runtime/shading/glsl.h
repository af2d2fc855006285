// glsl.h - the small part of GLSL that runtime/shading/lighting.h is written in, spelled in
// C++, so that one text compiles as both (pbrt-v4 keeps one text for CPU and GPU this way).
//
// The subset: float, int, bool, vec3 / vec4 with + - * / and [i], vec3(vec4) to drop w,
// dot, length, min, max, clamp, sqrt, pow, exp, acos, abs, isnan, isinf, structs, if, for,
// the ternary operator. Literals carry their f (0.5f: a float in both languages; a bare 0.5
// is a double in C++). No swizzles (.xyz), no overloads that GLSL lacks, no references:
// parameters are declared with the macros below, which GLSL spells its own way
// (lighting.h defines them for GLSL).
//   IN(T)     an input: GLSL `T` (copied in), C++ `const T&`
//   OUT(T)    an output: GLSL `out T`, C++ `T&`
//   INOUT(T)  both: GLSL `inout T`, C++ `T&`
// Only lighting.h includes this file (and #undefs the macros at its end).
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#define INLINE inline  // a function of the shared text (GLSL has no inline)
#define IN(T) const T&
#define OUT(T) T&
#define INOUT(T) T&

namespace p3d::shading {

using glm::vec2;
using glm::vec3;
using glm::vec4;

using glm::clamp;  // (float, float, float) and per component
using glm::dot;
using glm::length;
using glm::max;
using glm::min;

// GLSL's scalar functions, in float (std's, never their double overloads).
inline float sqrt(float x) { return std::sqrt(x); }
inline float pow(float x, float y) { return std::pow(x, y); }
inline float exp(float x) { return std::exp(x); }
inline float acos(float x) { return std::acos(x); }
inline float abs(float x) { return std::fabs(x); }
inline bool isnan(float x) { return std::isnan(x); }
inline bool isinf(float x) { return std::isinf(x); }

}  // namespace p3d::shading
