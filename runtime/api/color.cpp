// color.cpp - background, fill, stroke (RGB 0..255).
//
// fill() also sets the ambient reflectance until ambient() is first called
// (PGraphicsOpenGL.fillFromCalc and its setAmbient flag).
#include "../core/context.h"
#include "processing.h"

using p3d::ctx;
using p3d::quantize8;

namespace {
glm::vec4 rgba8(float r, float g, float b, float a) {
  return {quantize8(r), quantize8(g), quantize8(b), quantize8(a)};
}
void setFill(glm::vec4 c) {
  auto& m = ctx().state.material;
  m.fill = c;
  m.hasFill = true;
  if (!m.setAmbient) m.ambient = glm::vec3(c);
}
void setStroke(glm::vec4 c) {
  auto& m = ctx().state.material;
  m.stroke = c;
  m.hasStroke = true;
}
void setBackground(glm::vec4 c) {
  ctx().state.backgroundColor = c;
  ctx().gfx().clear(c);
}
}  // namespace

void background(float gray) { setBackground(rgba8(gray, gray, gray, 255)); }
void background(float gray, float alpha) { setBackground(rgba8(gray, gray, gray, alpha)); }
void background(float r, float g, float b) { setBackground(rgba8(r, g, b, 255)); }
void background(float r, float g, float b, float a) { setBackground(rgba8(r, g, b, a)); }

void fill(float gray) { setFill(rgba8(gray, gray, gray, 255)); }
void fill(float gray, float alpha) { setFill(rgba8(gray, gray, gray, alpha)); }
void fill(float r, float g, float b) { setFill(rgba8(r, g, b, 255)); }
void fill(float r, float g, float b, float a) { setFill(rgba8(r, g, b, a)); }
void noFill() { ctx().state.material.hasFill = false; }

void stroke(float gray) { setStroke(rgba8(gray, gray, gray, 255)); }
void stroke(float gray, float alpha) { setStroke(rgba8(gray, gray, gray, alpha)); }
void stroke(float r, float g, float b) { setStroke(rgba8(r, g, b, 255)); }
void stroke(float r, float g, float b, float a) { setStroke(rgba8(r, g, b, a)); }
void noStroke() { ctx().state.material.hasStroke = false; }
