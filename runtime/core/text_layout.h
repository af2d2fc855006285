// text_layout.h - text(): the font, its glyph atlas and Processing's text layout (no GL).
//
// Glyphs are rasterised by FreeType into one 8-bit coverage atlas (GlyphAtlas, uploaded by
// the renderer as one texture). Layout follows PGraphics.text(): lines split at '\n' and
// textLeading apart, horizontal alignment per line by its width, vertical alignment of the
// whole block by textAscent/textDescent, pen advances summed without kerning (Processing does
// not kern). Coordinates are Processing's: y grows downwards, the baseline of the first line
// at y (BASELINE alignment).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "renderer.h"

namespace p3d {

// TextStyle and the alignment values are in state.h (text settings are P3D state).

// One glyph's rectangle in text space (y down) and its part of the atlas (u right, v down:
// atlas row 0 is v = 0).
struct GlyphQuad {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
};

class Font {
 public:
  // Glyphs are rasterised at the text size up to this many pixels; larger text scales the
  // bitmaps (as Processing scales a PFont's textures), which keeps every glyph in the atlas.
  static constexpr float kMaxRasterSize = 128;
  static constexpr int kAtlasSize = 1024;

  Font();
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  bool open(const std::string& path, std::string& error);
  bool isOpen() const { return face_ != nullptr; }

  // The font's ascender and descender (both positive) at `size`, from its unscaled metrics.
  float ascent(float size) const;
  float descent(float size) const;
  // Processing's default leading: (ascent + descent) * 1.275.
  float defaultLeading(float size) const { return (ascent(size) + descent(size)) * 1.275f; }
  // The pen advance of one character at `size` (FreeType's hinted advance at the raster
  // size, scaled when size > kMaxRasterSize).
  float advance(uint32_t codepoint, float size);
  // Processing's textWidth(): the widest line's sum of advances.
  float textWidth(const std::string& utf8, float size);
  // The glyph rectangles of `utf8` drawn at (x, y) with `style` (appended to `out`).
  void layout(const std::string& utf8, float x, float y, const TextStyle& style, std::vector<GlyphQuad>& out);

  const GlyphAtlas& atlas() const { return atlas_; }

 private:
  struct Glyph {
    float advance = 0;           // pixels at the raster size
    int left = 0, top = 0;       // bitmap offset from the pen: right, up
    int w = 0, h = 0, ax = 0, ay = 0;  // bitmap size and its place in the atlas
    bool placed = false;         // false: no room in the atlas (not drawn)
  };
  // The glyph at a raster size given in 1/64 pixel, rasterised into the atlas on first use.
  const Glyph& glyph(uint32_t codepoint, int size64);
  bool place(int w, int h, int& ax, int& ay);
  void clearAtlas();
  static int rasterSize64(float size);

  void* library_ = nullptr;  // FT_Library
  void* face_ = nullptr;     // FT_Face
  int faceSize64_ = 0;       // the size FT_Set_Char_Size was last given
  std::map<uint64_t, Glyph> glyphs_;
  GlyphAtlas atlas_;
  int shelfX_ = 0, shelfY_ = 0, shelfH_ = 0;
  long atlasResets_ = 0;
};

// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<uint32_t> decodeUtf8(const std::string& s);

// The default font's file: the one setFontFile() named (P3D_FONT, read by runtime/main), else
// DejaVu Sans at Debian's path, else what fontconfig's fc-match names for "DejaVu Sans" /
// "sans-serif". Empty when none is found (or the named file does not exist).
std::string findDefaultFontPath();
// The same; when none is found, `why` says what was wrong with the one P3D_FONT names.
std::string findDefaultFontPath(std::string& why);
// Names the font file to use instead of searching (before the first text()).
void setFontFile(const std::string& path);

// The default font, opened on first use; nullptr (and one message) when no font is found.
Font* defaultFont();

}  // namespace p3d
