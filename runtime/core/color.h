// color.h - Processing's colour arithmetic: colorMode(), colorCalc(), RGB <-> HSB.
//
// Pure functions in float arithmetic, each the same operations in the same order as its Java
// original (PGraphics.colorCalc*, java.awt.Color.RGBtoHSB / HSBtoRGB), so that a colour
// gives the same bits as in Processing. GL-free; the unit tests check them against values a
// Java run printed.
#pragma once
#include <cstdint>

namespace p3d {

constexpr int kRGB = 1, kHSB = 3;  // PConstants RGB, HSB

// colorMode(mode, x, y, z, a). `scale` is PGraphics.colorModeScale: false only when every
// maximum is 1 (the values are then used as they are).
struct ColorMode {
  int mode = kRGB;
  float x = 255, y = 255, z = 255, a = 255;
  bool scale = true;
  void set(int mode, float x, float y, float z, float a);
};

// The result of a colorCalc: PGraphics's calcR..calcA (floats 0..1) and calcColor (ARGB,
// each channel (int)(255 * value), truncated).
struct CalcColor {
  float r = 0, g = 0, b = 0, a = 1;
  uint32_t argb = 0xFF000000u;
  // The 8-bit channels as 0..1 floats: what P3D uses for fill, stroke and the material.
  float r8() const { return float((argb >> 16) & 0xFF) / 255.0f; }
  float g8() const { return float((argb >> 8) & 0xFF) / 255.0f; }
  float b8() const { return float(argb & 0xFF) / 255.0f; }
  float a8() const { return float(argb >> 24) / 255.0f; }
};

// colorCalc(gray, alpha) and colorCalc(x, y, z, a): clamped to 0..max, then scaled (and in
// HSB converted). NaN counts as 0 (Java's (int) NaN is 0).
CalcColor colorCalc(const ColorMode& m, float gray, float alpha);
CalcColor colorCalc(const ColorMode& m, float x, float y, float z, float alpha);
// colorCalcARGB(argb, alpha): the packed colour; its alpha scaled by alpha / maxA unless
// alpha == maxA.
CalcColor colorCalcARGB(const ColorMode& m, uint32_t argb, float alpha);
// colorCalc(int rgb, alpha): Processing's rule for one whole number: a grey level when the
// top byte is 0 and rgb <= the first maximum, else a packed colour.
CalcColor colorCalcWhole(const ColorMode& m, int32_t rgb, float alpha);
bool wholeIsGray(const ColorMode& m, int32_t rgb);

// java.awt.Color.RGBtoHSB (hue, saturation, brightness in 0..1) and HSBtoRGB (0xFFRRGGBB).
void rgbToHsb(int r, int g, int b, float hsb[3]);
uint32_t hsbToRgb(float hue, float saturation, float brightness);

// PGraphics.lerpColor(c1, c2, amt, mode): amt clamped to 0..1; RGB per channel, HSB through
// the hue, saturation and brightness (no shortest way round the hue circle, as in Processing).
uint32_t lerpColor(uint32_t c1, uint32_t c2, float amt, int mode);

// Java's Math.round(float): floor(x + 0.5) as an int (saturating; NaN gives 0).
int javaRound(float x);
// Java's (int) of a float: towards zero, NaN gives 0, out of range saturates (where C++'s
// conversion would be undefined).
int javaInt(float v);

}  // namespace p3d
