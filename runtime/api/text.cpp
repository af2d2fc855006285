// text.cpp - text(), textSize(), textLeading(), textAlign(), textWidth(), textAscent(),
// textDescent().
//
// Layout (glyph metrics, lines, alignment) is core/text_layout.cpp; here each text() call
// becomes one GlyphBatch in the current modelview and projection, coloured by the fill.
#include <cmath>
#include <cstdio>
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "../core/text_layout.h"
#include "processing.h"

using p3d::ctx;

namespace {

// Text bigger than this is not text any more; it also keeps every coordinate far from
// float overflow (a glyph is at most a few times the size).
constexpr float kMaxTextSize = 10000;

std::string num(float v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", double(v));
  return buf;
}

void drawText(const std::string& str, float x, float y, float z) {
  auto& c = ctx();
  const auto& m = c.state.material;
  if (!m.hasFill || str.empty()) return;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    p3d::warnOnce("text:position", "text(\"" + str.substr(0, 20) + "\", " + num(x) + ", " + num(y) + ", " + num(z) +
                                       "): the position must be finite numbers; not drawn");
    return;
  }
  p3d::Font* font = p3d::defaultFont();
  if (!font) return;
  std::vector<p3d::GlyphQuad> quads;
  font->layout(str, x, y, c.state.text, quads);
  if (quads.empty()) return;
  p3d::GlyphBatch b;
  b.atlas = &font->atlas();
  b.modelview = c.state.modelview;
  b.projection = c.state.projection;
  b.color = m.fill;
  b.vertices.reserve(quads.size() * 30);
  for (const auto& q : quads) {
    // Two triangles: (x0,y0) (x1,y0) (x1,y1) and (x0,y0) (x1,y1) (x0,y1).
    const float v[6][4] = {{q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y0, q.u1, q.v0}, {q.x1, q.y1, q.u1, q.v1},
                           {q.x0, q.y0, q.u0, q.v0}, {q.x1, q.y1, q.u1, q.v1}, {q.x0, q.y1, q.u0, q.v1}};
    for (const auto& p : v) b.vertices.insert(b.vertices.end(), {p[0], p[1], z, p[2], p[3]});
  }
  c.gfx().drawGlyphs(b);
}

// PApplet.nfs(num, 0, 3): three decimals, a space in front of numbers that are not negative.
std::string nfs3(float v) {
  if (std::isnan(v)) return " NaN";
  if (std::isinf(v)) return v > 0 ? " \xE2\x88\x9E" : "-\xE2\x88\x9E";  // Java's DecimalFormat: ∞
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", double(v));
  return v < 0 ? std::string(buf) : " " + std::string(buf);
}

}  // namespace

void text(const std::string& str, float x, float y) { drawText(str, x, y, 0); }
void text(const std::string& str, float x, float y, float z) { drawText(str, x, y, z); }
void text(const char* str, float x, float y) { drawText(str ? str : "", x, y, 0); }
void text(const char* str, float x, float y, float z) { drawText(str ? str : "", x, y, z); }
void text(char c, float x, float y) { drawText(std::string(1, c), x, y, 0); }
void text(char c, float x, float y, float z) { drawText(std::string(1, c), x, y, z); }
void text(int n, float x, float y) { drawText(std::to_string(n), x, y, 0); }
void text(int n, float x, float y, float z) { drawText(std::to_string(n), x, y, z); }
void text(float n, float x, float y) { drawText(nfs3(n), x, y, 0); }
void text(float n, float x, float y, float z) { drawText(nfs3(n), x, y, z); }

void textSize(float size) {
  auto& t = ctx().state.text;
  if (!(size > 0)) {  // Processing ignores it too (PGraphics.textSize)
    p3d::warnOnce("textSize:nonpositive", "textSize(" + num(size) + "): the text size must be larger than zero; keeping " +
                                              num(t.size));
    return;
  }
  if (size > kMaxTextSize) {
    p3d::warnOnce("textSize:huge", "textSize(" + num(size) + "): larger than " + num(kMaxTextSize) + "; using " +
                                       num(kMaxTextSize));
    size = kMaxTextSize;
  }
  t.size = size;
  t.leadingSet = false;  // Processing: textLeading = (textAscent() + textDescent()) * 1.275
}

void textLeading(float leading) {
  if (!std::isfinite(leading) || std::fabs(leading) > kMaxTextSize * 10) {
    p3d::warnOnce("textLeading:value", "textLeading(" + num(leading) + "): must be a finite number of reasonable size; ignored");
    return;
  }
  ctx().state.text.leading = leading;  // negative: lines go upwards, as in Processing
  ctx().state.text.leadingSet = true;
}

void textAlign(int alignX) { textAlign(alignX, BASELINE); }  // as PGraphics.textAlign(int)
void textAlign(int alignX, int alignY) {
  auto& t = ctx().state.text;
  if (alignX != LEFT && alignX != CENTER && alignX != RIGHT) {
    p3d::warnOnce("textAlign:x", "textAlign(" + std::to_string(alignX) + "): use LEFT, CENTER or RIGHT; ignored");
    return;
  }
  if (alignY != TOP && alignY != BOTTOM && alignY != CENTER && alignY != BASELINE) {
    p3d::warnOnce("textAlign:y", "textAlign(..., " + std::to_string(alignY) +
                                     "): use TOP, BOTTOM, CENTER or BASELINE; ignored");
    return;
  }
  t.alignX = alignX;
  t.alignY = alignY;
}

float textWidth(const std::string& str) {
  p3d::Font* font = p3d::defaultFont();
  return font ? font->textWidth(str, ctx().state.text.size) : 0;
}
float textWidth(const char* str) { return textWidth(std::string(str ? str : "")); }
float textWidth(char c) { return textWidth(std::string(1, c)); }

float textAscent() {
  p3d::Font* font = p3d::defaultFont();
  return font ? font->ascent(ctx().state.text.size) : 0;
}
float textDescent() {
  p3d::Font* font = p3d::defaultFont();
  return font ? font->descent(ctx().state.text.size) : 0;
}
