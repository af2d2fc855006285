// color_create.cpp - the color class, red() ... brightness(), lerpColor() (Processing's
// "Color: Creating & Reading"), as PGraphics computes them in the current colorMode().
#include "../core/context.h"
#include "api_util.h"
#include "processing.h"

using p3d::ctx;

namespace {
const p3d::ColorMode& mode() { return ctx().state.colorMode; }
// PGraphics.colorModeDefault: RGB with every maximum 255.
bool defaultMode() {
  const auto& m = mode();
  return m.mode == RGB && m.x == 255 && m.y == 255 && m.z == 255 && m.a == 255;
}
}  // namespace

color::color(int v) : value(p3d::api::colorOf("color", GrayOrColor(v)).argb) {}
color::color(long v) : value(p3d::api::colorOf("color", GrayOrColor(v)).argb) {}
color::color(float gray) : value(p3d::api::colorOf("color", GrayOrColor(gray)).argb) {}
color::color(double gray) : value(p3d::api::colorOf("color", GrayOrColor(gray)).argb) {}
color::color(GrayOrColor v, float alpha) : value(p3d::api::colorOf("color", v, alpha).argb) {}
color::color(float v1, float v2, float v3) : value(p3d::api::colorOf("color", v1, v2, v3).argb) {}
color::color(float v1, float v2, float v3, float a) : value(p3d::api::colorOf("color", v1, v2, v3, a).argb) {}

float red(color c) {
  float v = float((c.value >> 16) & 0xFF);
  return defaultMode() ? v : (v / 255.0f) * mode().x;
}
float green(color c) {
  float v = float((c.value >> 8) & 0xFF);
  return defaultMode() ? v : (v / 255.0f) * mode().y;
}
float blue(color c) {
  float v = float(c.value & 0xFF);
  return defaultMode() ? v : (v / 255.0f) * mode().z;
}
float alpha(color c) {
  float v = float(c.value >> 24);
  return mode().a == 255 ? v : (v / 255.0f) * mode().a;
}

namespace {
float hsb(color c, int which) {
  float h[3];
  p3d::rgbToHsb(int((c.value >> 16) & 0xFF), int((c.value >> 8) & 0xFF), int(c.value & 0xFF), h);
  return h[which];
}
}  // namespace

float hue(color c) { return hsb(c, 0) * mode().x; }
float saturation(color c) { return hsb(c, 1) * mode().y; }
float brightness(color c) { return hsb(c, 2) * mode().z; }

color lerpColor(color c1, color c2, float amt) { return color(p3d::lerpColor(c1.value, c2.value, amt, mode().mode)); }
