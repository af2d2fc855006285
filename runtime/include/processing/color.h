// processing/color.h - Processing's `color` type and the argument every colour call takes.
//
// Included by processing.h; a sketch never includes it itself.
//
// In Java a `color` is an `int` holding 0xAARRGGBB, and `color(...)` is a function. C++ cannot
// give a type and a function one name, so here `color` is a small class whose constructors
// are Processing's color() functions:
//
//   color c = color(255, 0, 0);   // red in the current colorMode()
//   color d = 0xFF336699;         // a hex literal (Processing's #336699) is the colour as is
//   fill(c);  fill(d);  fill(0xFF336699);
//   float r = red(c);  int raw = c;  c >> 16 & 0xFF;   // a color is also its 32-bit number
#pragma once
#include <cstdint>
#include <type_traits>

class color;

// What fill(x), stroke(x), background(x), color(x), ambient(x), ... accept as one argument: a
// grey level or a packed colour, told apart as Processing does (PGraphics.colorCalc(int)):
//   - a float or double is always a grey level: fill(127.5), fill(0.5) under colorMode(RGB, 1);
//   - a whole number (int, a hex literal, a color) is a grey level when its top byte (the alpha)
//     is 0 and it is at most the colorMode() maximum: fill(200) is grey 200;
//   - any other whole number is a packed 0xAARRGGBB colour: fill(0xFF00FF00) is opaque green.
//     So fill(300) is the colour 0x0000012C, whose alpha is 0 (nothing shows), as in Processing.
class GrayOrColor {
 public:
  template <class T, std::enable_if_t<std::is_integral<T>::value, int> = 0>
  GrayOrColor(T whole) : isWhole(true), isColor(false), bits(static_cast<int32_t>(static_cast<uint32_t>(whole))), level(0) {}
  template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
  GrayOrColor(T gray) : isWhole(false), isColor(false), bits(0), level(static_cast<float>(gray)) {}
  GrayOrColor(const color& c);

  bool isWhole;  // a whole number: apply the rule above
  bool isColor;  // ... given as a color
  int32_t bits;  // ... its bits, as Java's int
  float level;   // a float grey level
};

class color {
 public:
  // color c;  (0: transparent black, as a Java int field starts)
  constexpr color() : value(0) {}
  // color c = 0xFF336699;  color c = pixels[i];  the 32 bits as they are (Java's int assignment)
  constexpr color(uint32_t argb) : value(argb) {}
  // color(gray), color(0xFF336699): a grey level or a packed colour, by the rule above
  explicit color(int grayOrArgb);
  explicit color(long grayOrArgb);
  explicit color(float gray);
  explicit color(double gray);
  // color(gray, alpha), color(v1, v2, v3), color(v1, v2, v3, alpha): in the current colorMode()
  color(GrayOrColor grayOrArgb, float alpha);
  color(float v1, float v2, float v3);
  color(float v1, float v2, float v3, float alpha);

  // A color is its 32-bit 0xAARRGGBB number: `int i = c;`, `c >> 16 & 0xFF`, `c == d`.
  constexpr operator uint32_t() const { return value; }

  uint32_t value;
};

inline GrayOrColor::GrayOrColor(const color& c)
    : isWhole(true), isColor(true), bits(static_cast<int32_t>(c.value)), level(0) {}
