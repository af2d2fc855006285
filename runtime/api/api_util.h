// api_util.h - what the API files share: numbers in messages, and colour arguments read in
// the current colorMode() (core/color.h) with Processing's rules and one message per bad value.
#pragma once
#include <initializer_list>
#include <string>

#include "../core/color.h"
#include "processing.h"

namespace p3d::api {

// A float as messages print it: "%g" (1.5, 1e+09, nan).
std::string num(float v);
// "a, b, c" of the values, as num() prints them.
std::string args(std::initializer_list<float> v);
// False (and one message naming `call` and its arguments) when a value is NaN or infinite.
bool finiteArgs(const char* call, std::initializer_list<float> v);

// The colour of a call such as fill(v) or fill(v, alpha) (`alpha` absent: the colorMode()
// alpha maximum) and fill(v1, v2, v3[, alpha]), in the current colorMode(). A NaN value counts
// as 0 with one message; a whole number that Processing's rule reads as an invisible packed
// colour (fill(300)) or a transparent color read as a grey level gets one message too.
CalcColor colorOf(const char* call, GrayOrColor v);
CalcColor colorOf(const char* call, GrayOrColor v, float alpha);
CalcColor colorOf(const char* call, float v1, float v2, float v3);
CalcColor colorOf(const char* call, float v1, float v2, float v3, float alpha);

// A 2D sketch (size(w, h) or P2D) drawn by P3D: one message the first time it strokes with a
// weight of 2 or more, where Processing's 2D renderers join corners and cap line ends and
// P3D does not. (Nothing else differs for shapes on the z = 0 plane.)
void note2DStroke(float weight);

}  // namespace p3d::api
