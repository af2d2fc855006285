// color.cpp - colorMode, background, fill, stroke (Processing's "Color: Setting").
//
// Every value goes through PGraphics.colorCalc in the current colorMode() (api_util.h). What
// P3D keeps of the result: fill and stroke as 8-bit channels (its int fillColor), the
// background as the float calcR..calcB with alpha 1 (the primary surface is opaque).
// fill() also sets the ambient reflectance until ambient() is first called
// (PGraphicsOpenGL.fillFromCalc and its setAmbient flag).
#include <cmath>

#include "../core/context.h"
#include "../core/message.h"
#include "api_util.h"
#include "processing.h"

using p3d::CalcColor;
using p3d::ctx;
using p3d::api::colorOf;

namespace {

void setFill(const CalcColor& c) {
  auto& m = ctx().state.material;
  m.fill = {c.r8(), c.g8(), c.b8(), c.a8()};
  m.hasFill = true;
  if (!m.setAmbient) m.ambient = glm::vec3(m.fill);
}

void setStroke(const CalcColor& c) {
  auto& m = ctx().state.material;
  m.stroke = {c.r8(), c.g8(), c.b8(), c.a8()};
  m.hasStroke = true;
}

void setBackground(const CalcColor& c) {
  glm::vec4 colour(c.r, c.g, c.b, 1);  // PGraphics.backgroundFromCalc: opaque on the main surface
  ctx().state.backgroundColor = colour;
  ctx().gfx().clear(colour);
}

}  // namespace

void colorMode(int mode) {
  const auto& m = ctx().state.colorMode;
  colorMode(mode, m.x, m.y, m.z, m.a);
}
void colorMode(int mode, float max) { colorMode(mode, max, max, max, max); }
void colorMode(int mode, float max1, float max2, float max3) {
  colorMode(mode, max1, max2, max3, ctx().state.colorMode.a);
}
void colorMode(int mode, float max1, float max2, float max3, float maxA) {
  using p3d::api::args;
  if (mode != RGB && mode != HSB) {
    p3d::warnOnce("colorMode:mode", "colorMode(" + std::to_string(mode) + ", " + args({max1, max2, max3, maxA}) +
                                        "): the mode must be RGB or HSB; ignored");
    return;
  }
  // A maximum of 0, a negative or a non-finite one divides every colour by nothing: Processing
  // would then make NaN or black colours.
  for (float m : {max1, max2, max3, maxA})
    if (!(m > 0) || !std::isfinite(m)) {
      p3d::warnOnce("colorMode:max", std::string("colorMode(") + (mode == RGB ? "RGB" : "HSB") + ", " +
                                         args({max1, max2, max3, maxA}) +
                                         "): every maximum must be a positive number; ignored");
      return;
    }
  ctx().state.colorMode.set(mode, max1, max2, max3, maxA);
}

void background(GrayOrColor v) { setBackground(colorOf("background", v)); }
void background(GrayOrColor v, float alpha) { setBackground(colorOf("background", v, alpha)); }
void background(float v1, float v2, float v3) { setBackground(colorOf("background", v1, v2, v3)); }
void background(float v1, float v2, float v3, float a) { setBackground(colorOf("background", v1, v2, v3, a)); }

void fill(GrayOrColor v) { setFill(colorOf("fill", v)); }
void fill(GrayOrColor v, float alpha) { setFill(colorOf("fill", v, alpha)); }
void fill(float v1, float v2, float v3) { setFill(colorOf("fill", v1, v2, v3)); }
void fill(float v1, float v2, float v3, float a) { setFill(colorOf("fill", v1, v2, v3, a)); }
void noFill() { ctx().state.material.hasFill = false; }

void stroke(GrayOrColor v) { setStroke(colorOf("stroke", v)); }
void stroke(GrayOrColor v, float alpha) { setStroke(colorOf("stroke", v, alpha)); }
void stroke(float v1, float v2, float v3) { setStroke(colorOf("stroke", v1, v2, v3)); }
void stroke(float v1, float v2, float v3, float a) { setStroke(colorOf("stroke", v1, v2, v3, a)); }
void noStroke() { ctx().state.material.hasStroke = false; }
