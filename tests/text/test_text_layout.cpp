// test_text_layout.cpp - text() layout and API, without GL.
//
// Expected values come from FreeType read directly here (the same font file, the same load
// flags: the font's hinting, 72 dpi so 1 point = 1 pixel) or are derived by hand from
// Processing's PGraphics.text() rules; nothing is taken from text_layout.cpp's own output.
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <string>

#include "processing.h"
#include "../unit/recording_renderer.h"
#include "core/text_layout.h"

namespace {

// FreeType, straight: one glyph's hinted advance and bitmap offsets at `size` pixels.
struct FtGlyph {
  float advance;
  int left, top, w, h;
};

class Ft {
 public:
  Ft() {
    path_ = p3d::findDefaultFontPath();
    if (path_.empty() || FT_Init_FreeType(&lib_) || FT_New_Face(lib_, path_.c_str(), 0, &face_)) face_ = nullptr;
  }
  ~Ft() {
    if (face_) FT_Done_Face(face_);
    if (lib_) FT_Done_FreeType(lib_);
  }
  bool ok() const { return face_ != nullptr; }
  FtGlyph glyph(char32_t c, float size) {
    FT_Set_Char_Size(face_, 0, FT_F26Dot6(std::lround(size * 64)), 72, 72);
    EXPECT_EQ(FT_Load_Char(face_, c, FT_LOAD_DEFAULT | FT_LOAD_RENDER), 0);
    const FT_GlyphSlot s = face_->glyph;
    return {float(s->advance.x) / 64.0f, s->bitmap_left, s->bitmap_top, int(s->bitmap.width), int(s->bitmap.rows)};
  }
  float sumAdvances(const std::u32string& s, float size) {
    float w = 0;
    for (char32_t c : s) w += glyph(c, size).advance;
    return w;
  }
  float ascent(float size) const { return float(face_->ascender) * size / float(face_->units_per_EM); }
  float descent(float size) const { return -float(face_->descender) * size / float(face_->units_per_EM); }

 private:
  std::string path_;
  FT_Library lib_ = nullptr;
  FT_Face face_ = nullptr;
};

Ft& ft() {
  static Ft f;
  return f;
}

// The glyph quads of one text() call on a fresh recording sketch: x0, y0 of the first
// vertex of glyph i (vertices: x, y, z, u, v; 6 per glyph).
float vx(const p3d::GlyphBatch& b, size_t glyph, int corner = 0) { return b.vertices[glyph * 30 + size_t(corner) * 5]; }
float vy(const p3d::GlyphBatch& b, size_t glyph, int corner = 0) { return b.vertices[glyph * 30 + size_t(corner) * 5 + 1]; }

class Text : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ft().ok()) << "no font: install fonts-dejavu-core";
    rec = p3d::fake::freshSketch();
  }
  p3d::fake::RecordingRenderer* rec = nullptr;
};

TEST_F(Text, WidthIsTheSumOfFreeTypeAdvances) {
  EXPECT_FLOAT_EQ(textWidth("Hello, World"), ft().sumAdvances(U"Hello, World", 12));  // default size 12
  textSize(31.5f);
  EXPECT_FLOAT_EQ(textWidth("Wavy iii"), ft().sumAdvances(U"Wavy iii", 31.5f));
  EXPECT_FLOAT_EQ(textWidth('W'), ft().glyph('W', 31.5f).advance);
  // Above 128 px the 128-px glyphs are scaled: advances scale with them.
  textSize(256);
  EXPECT_FLOAT_EQ(textWidth("AV"), ft().sumAdvances(U"AV", 128) * 2);
  // UTF-8: é is one character.
  textSize(20);
  EXPECT_FLOAT_EQ(textWidth("caf\xC3\xA9"), ft().sumAdvances(U"caf\u00E9", 20));
}

TEST_F(Text, WidthOfSeveralLinesIsTheWidest) {
  textSize(16);
  EXPECT_FLOAT_EQ(textWidth("ab\nWWWW\nc"), ft().sumAdvances(U"WWWW", 16));
  EXPECT_FLOAT_EQ(textWidth(""), 0);
  EXPECT_FLOAT_EQ(textWidth("\n"), 0);
}

TEST_F(Text, AscentDescentAndLeadingFromTheFontMetrics) {
  textSize(40);
  EXPECT_FLOAT_EQ(textAscent(), ft().ascent(40));
  EXPECT_FLOAT_EQ(textDescent(), ft().descent(40));
  EXPECT_GT(textAscent(), 30);  // DejaVu: ascender 0.928 em, descender 0.236 em
  EXPECT_LT(textDescent(), 12);
}

TEST_F(Text, GlyphsSitOnTheBaselineAtThePen) {
  textSize(24);
  fill(255, 0, 0);
  text("Hi", 50, 80);
  ASSERT_EQ(rec->glyphs.size(), 1u);
  const auto& b = rec->glyphs[0];
  ASSERT_EQ(b.vertices.size(), 2u * 30);
  FtGlyph H = ft().glyph('H', 24), i = ft().glyph('i', 24);
  EXPECT_FLOAT_EQ(vx(b, 0), 50 + H.left);
  EXPECT_FLOAT_EQ(vy(b, 0), 80 - H.top);
  EXPECT_FLOAT_EQ(vx(b, 0, 2), 50 + H.left + H.w);  // corner 2: (x1, y1)
  EXPECT_FLOAT_EQ(vy(b, 0, 2), 80 - H.top + H.h);
  EXPECT_FLOAT_EQ(vx(b, 1), 50 + H.advance + i.left);
  EXPECT_EQ(b.color, glm::vec4(1, 0, 0, 1));
  for (size_t k = 2; k < b.vertices.size(); k += 5) EXPECT_EQ(b.vertices[k], 0.0f);  // z
}

TEST_F(Text, HorizontalAlignmentShiftsEachLineByItsWidth) {
  textSize(20);
  const float wAb = ft().sumAdvances(U"Ab", 20), wW = ft().sumAdvances(U"WWW", 20);
  const int leftA = ft().glyph('A', 20).left, leftW = ft().glyph('W', 20).left;
  textAlign(LEFT);
  text("Ab\nWWW", 100, 50);
  textAlign(CENTER);
  text("Ab\nWWW", 100, 50);
  textAlign(RIGHT);
  text("Ab\nWWW", 100, 50);
  ASSERT_EQ(rec->glyphs.size(), 3u);
  for (int k = 0; k < 3; k++) ASSERT_EQ(rec->glyphs[k].vertices.size(), 5u * 30);
  EXPECT_FLOAT_EQ(vx(rec->glyphs[0], 0), 100 + leftA);
  EXPECT_FLOAT_EQ(vx(rec->glyphs[1], 0), 100 - wAb / 2 + leftA);
  EXPECT_FLOAT_EQ(vx(rec->glyphs[2], 0), 100 - wAb + leftA);
  EXPECT_FLOAT_EQ(vx(rec->glyphs[0], 2), 100 + leftW);  // glyph 2: the second line's first W
  EXPECT_FLOAT_EQ(vx(rec->glyphs[1], 2), 100 - wW / 2 + leftW);
  EXPECT_FLOAT_EQ(vx(rec->glyphs[2], 2), 100 - wW + leftW);
}

TEST_F(Text, LinesAreTextLeadingApart) {
  textSize(30);
  const float leading = (ft().ascent(30) + ft().descent(30)) * 1.275f;  // PGraphics.textSize
  const int top = ft().glyph('X', 30).top;
  text("X\nX\n\nX", 10, 100);
  textLeading(50);
  text("X\nX", 10, 100);
  textSize(30);  // resets the leading, as in Processing
  text("X\nX", 10, 100);
  ASSERT_EQ(rec->glyphs.size(), 3u);
  const auto& a = rec->glyphs[0];
  ASSERT_EQ(a.vertices.size(), 3u * 30);  // empty lines draw nothing but take their space
  EXPECT_FLOAT_EQ(vy(a, 0), 100 - top);
  EXPECT_NEAR(vy(a, 1), 100 + leading - top, 1e-4);
  EXPECT_NEAR(vy(a, 2), 100 + 3 * leading - top, 1e-4);
  EXPECT_FLOAT_EQ(vy(rec->glyphs[1], 1), 150 - top);
  EXPECT_NEAR(vy(rec->glyphs[2], 1), 100 + leading - top, 1e-4);
}

TEST_F(Text, VerticalAlignmentOfTheBlock) {
  textSize(30);
  const float asc = ft().ascent(30), desc = ft().descent(30), lead = (asc + desc) * 1.275f;
  const int top = ft().glyph('X', 30).top;
  // PGraphics.text(char[], ...): high = (lines - 1) * leading; TOP: y += ascent;
  // CENTER: y += (ascent - high) / 2; BOTTOM: y -= descent + high; BASELINE: y.
  const float expected[] = {100 + asc, 100 + (asc - lead) / 2, 100 - (desc + lead), 100};
  const int modes[] = {TOP, CENTER, BOTTOM, BASELINE};
  for (int k = 0; k < 4; k++) {
    textAlign(LEFT, modes[k]);
    text("X\nX", 0, 100);
  }
  ASSERT_EQ(rec->glyphs.size(), 4u);
  for (int k = 0; k < 4; k++) {
    EXPECT_NEAR(vy(rec->glyphs[k], 0), expected[k] - top, 1e-4) << "mode " << modes[k];
    EXPECT_NEAR(vy(rec->glyphs[k], 1), expected[k] + lead - top, 1e-4) << "mode " << modes[k];
  }
}

TEST_F(Text, NumbersAreFormattedAsProcessingDoes) {
  auto same = [&](const p3d::GlyphBatch& a, const p3d::GlyphBatch& b) { return a.vertices == b.vertices; };
  text(42, 10, 20);
  text("42", 10, 20);
  text(3.14159f, 10, 20);  // PGraphics.text(float): nfs(num, 0, 3)
  text(" 3.142", 10, 20);
  text(-0.5f, 10, 20);
  text("-0.500", 10, 20);
  text('q', 10, 20);  // a char is a character, not the number 113
  text("q", 10, 20);
  ASSERT_EQ(rec->glyphs.size(), 8u);
  for (int k = 0; k < 8; k += 2) EXPECT_TRUE(same(rec->glyphs[k], rec->glyphs[k + 1])) << k;
  EXPECT_FALSE(same(rec->glyphs[2], rec->glyphs[4]));  // the comparison can tell them apart
}

TEST_F(Text, FollowsTheTransformAndTheFill) {
  translate(30, 40, 5);
  fill(10, 20, 30, 128);
  text("A", 0, 0, 7);
  ASSERT_EQ(rec->glyphs.size(), 1u);
  const auto& b = rec->glyphs[0];
  EXPECT_EQ(b.modelview, p3d::ctx().state.modelview);
  EXPECT_EQ(b.projection, p3d::ctx().state.projection);
  EXPECT_FLOAT_EQ(b.color.a, 128 / 255.0f);
  EXPECT_FLOAT_EQ(b.vertices[2], 7);  // text(str, x, y, z): z in the vertices
  noFill();
  text("A", 0, 0);
  EXPECT_EQ(rec->glyphs.size(), 1u);  // noFill(): nothing drawn
  fill(255);
  text("", 0, 0);
  text(" ", 0, 0);  // a space has no bitmap
  text(std::string(), 0, 0);
  text(static_cast<const char*>(nullptr), 0, 0);
  EXPECT_EQ(rec->glyphs.size(), 1u);
  EXPECT_TRUE(rec->draws.empty());
}

TEST_F(Text, BadSizesAreReportedOnceAndReplaced) {
  textSize(20);
  const float w20 = textWidth("abc");
  textSize(0);
  textSize(-3);
  textSize(NAN);
  textSize(0);
  EXPECT_EQ(p3d::warnCount("textSize:nonpositive"), 4);  // printed once (warnOnce), counted 4 times
  EXPECT_FLOAT_EQ(textWidth("abc"), w20);  // kept
  textSize(1e30f);
  EXPECT_EQ(p3d::warnCount("textSize:huge"), 1);
  EXPECT_FLOAT_EQ(textWidth("AV"), ft().sumAdvances(U"AV", 128) * (10000.0f / 128));
  text("AV\nW", 0, 0);
  textSize(1e-6f);  // tiny but valid
  text("tiny", 1, 1);
  ASSERT_GE(rec->glyphs.size(), 1u);
  for (const auto& b : rec->glyphs)
    for (float v : b.vertices) EXPECT_TRUE(std::isfinite(v));
  const size_t drawn = rec->glyphs.size();
  text("A", NAN, 0);
  text("A", 0, INFINITY, 0);
  EXPECT_EQ(p3d::warnCount("text:position"), 2);
  EXPECT_EQ(rec->glyphs.size(), drawn);
}

TEST_F(Text, BadAlignmentIsIgnored) {
  textAlign(RIGHT, TOP);
  textAlign(7);
  textAlign(LEFT, 55);
  EXPECT_EQ(p3d::warnCount("textAlign:x"), 1);
  EXPECT_EQ(p3d::warnCount("textAlign:y"), 1);
  EXPECT_EQ(p3d::ctx().state.text.alignX, RIGHT);
  EXPECT_EQ(p3d::ctx().state.text.alignY, TOP);
  textAlign(CENTER);  // PGraphics.textAlign(int): the vertical alignment goes back to BASELINE
  EXPECT_EQ(p3d::ctx().state.text.alignX, CENTER);
  EXPECT_EQ(p3d::ctx().state.text.alignY, BASELINE);
  textLeading(NAN);
  EXPECT_EQ(p3d::warnCount("textLeading:value"), 1);
  EXPECT_FALSE(p3d::ctx().state.text.leadingSet);
}

TEST_F(Text, ManyCharactersRefillTheAtlas) {
  // 1,500 CJK-sized glyphs at 100 px cannot share one 1024x1024 atlas: it is cleared and
  // refilled, and what is drawn afterwards still has its glyphs.
  textSize(100);
  std::string all;
  for (char32_t c = 0x4E00; c < 0x4E00 + 1500; c += 1) {
    all += char(0xE0 | (c >> 12));
    all += char(0x80 | ((c >> 6) & 0x3F));
    all += char(0x80 | (c & 0x3F));
  }
  text(all, 0, 0);
  text("AB", 0, 0);
  ASSERT_GE(rec->glyphs.size(), 1u);
  const auto& last = rec->glyphs.back();
  EXPECT_EQ(last.vertices.size(), 2u * 30);
  EXPECT_EQ(p3d::warnCount("text:atlas"), 1);  // the long text alone did not fit
  // The texture rectangle of each glyph of "AB" holds ink in the current atlas.
  const p3d::GlyphAtlas& atlas = *last.atlas;
  for (size_t g = 0; g < 2; g++) {
    const float* q = &last.vertices[g * 30];
    const int u0 = int(q[3] * atlas.width), v0 = int(q[4] * atlas.height);
    const int u1 = int(q[10 + 3] * atlas.width), v1 = int(q[10 + 4] * atlas.height);  // corner 2
    long ink = 0;
    for (int v = v0; v < v1; v++)
      for (int u = u0; u < u1; u++) ink += atlas.alpha[size_t(v) * atlas.width + u];
    EXPECT_GT(ink, 255 * 50) << "glyph " << g;
  }
}

TEST(Utf8, DecodesAndReplacesMalformedBytes) {
  using p3d::decodeUtf8;
  EXPECT_EQ(decodeUtf8("a\xC3\xA9\xE2\x88\x9E\xF0\x9F\x98\x80"), (std::vector<uint32_t>{'a', 0xE9, 0x221E, 0x1F600}));
  EXPECT_EQ(decodeUtf8("\xFF" "a"), (std::vector<uint32_t>{0xFFFD, 'a'}));
  EXPECT_EQ(decodeUtf8("\xC3"), (std::vector<uint32_t>{0xFFFD}));          // cut short
  EXPECT_EQ(decodeUtf8("\xC0\xAF"), (std::vector<uint32_t>{0xFFFD, 0xFFFD}));  // overlong '/'
  EXPECT_EQ(decodeUtf8("\xED\xA0\x80").front(), 0xFFFDu);                    // a surrogate
  EXPECT_TRUE(decodeUtf8("").empty());
}

}  // namespace
