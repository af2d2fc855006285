#include "text_layout.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "input_file.h"
#include "message.h"

namespace p3d {

namespace {

FT_Library lib(void* p) { return static_cast<FT_Library>(p); }
FT_Face face(void* p) { return static_cast<FT_Face>(p); }

constexpr int kPad = 1;  // empty texels around each glyph, so bilinear filtering never bleeds

}  // namespace

Font::Font() {
  atlas_.width = atlas_.height = kAtlasSize;
  atlas_.alpha.assign(size_t(kAtlasSize) * kAtlasSize, 0);
}

Font::~Font() {
  if (face_) FT_Done_Face(face(face_));
  if (library_) FT_Done_FreeType(lib(library_));
}

bool Font::open(const std::string& path, std::string& error) {
  FT_Library l = nullptr;
  if (FT_Init_FreeType(&l)) {
    error = "FreeType could not start";
    return false;
  }
  FT_Face f = nullptr;
  if (FT_New_Face(l, path.c_str(), 0, &f) || !f->units_per_EM || !FT_IS_SCALABLE(f)) {
    if (f) FT_Done_Face(f);
    FT_Done_FreeType(l);
    error = "cannot read the font " + path;
    return false;
  }
  library_ = l;
  face_ = f;
  return true;
}

float Font::ascent(float size) const {
  if (!face_) return 0;
  return float(face(face_)->ascender) * size / float(face(face_)->units_per_EM);
}

float Font::descent(float size) const {
  if (!face_) return 0;
  return -float(face(face_)->descender) * size / float(face(face_)->units_per_EM);
}

// The raster size in 1/64 pixel: the text size itself up to kMaxRasterSize (at least 1/64).
int Font::rasterSize64(float size) {
  float s = std::fmin(size, kMaxRasterSize);
  int s64 = int(std::lround(s * 64));
  return s64 < 1 ? 1 : s64;
}

void Font::clearAtlas() {
  glyphs_.clear();
  std::fill(atlas_.alpha.begin(), atlas_.alpha.end(), 0);
  shelfX_ = shelfY_ = shelfH_ = 0;
  atlas_.version++;
  atlasResets_++;
}

// Shelf packing: glyphs left to right on a shelf as tall as its tallest glyph.
bool Font::place(int w, int h, int& ax, int& ay) {
  const int W = w + 2 * kPad, H = h + 2 * kPad;
  if (W > kAtlasSize || H > kAtlasSize) return false;
  if (shelfX_ + W > kAtlasSize) {
    shelfY_ += shelfH_;
    shelfX_ = shelfH_ = 0;
  }
  if (shelfY_ + H > kAtlasSize) return false;
  ax = shelfX_ + kPad;
  ay = shelfY_ + kPad;
  shelfX_ += W;
  if (H > shelfH_) shelfH_ = H;
  return true;
}

const Font::Glyph& Font::glyph(uint32_t cp, int size64) {
  const uint64_t key = (uint64_t(size64) << 32) | cp;
  auto it = glyphs_.find(key);
  if (it != glyphs_.end()) return it->second;
  Glyph g;
  FT_Face f = face(face_);
  if (faceSize64_ != size64) {
    FT_Set_Char_Size(f, 0, size64, 72, 72);  // 72 dpi: 1 point = 1 pixel
    faceSize64_ = size64;
  }
  // The font's own hinting (DejaVu has TrueType instructions): crisp at small sizes, and
  // whole-pixel advances, so 1:1 text lands on the pixel grid.
  if (FT_Load_Char(f, cp, FT_LOAD_DEFAULT | FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot s = f->glyph;
    g.advance = float(s->advance.x) / 64.0f;
    g.left = s->bitmap_left;
    g.top = s->bitmap_top;
    g.w = int(s->bitmap.width);
    g.h = int(s->bitmap.rows);
    if (g.w > 0 && g.h > 0 && s->bitmap.pixel_mode == FT_PIXEL_MODE_GRAY) {
      if (!place(g.w, g.h, g.ax, g.ay)) {
        // Full: start again empty. Glyphs of the text being laid out are looked up again
        // by layout() after a reset, so none of them points at cleared texels.
        clearAtlas();
        place(g.w, g.h, g.ax, g.ay);
      }
      for (int row = 0; row < g.h; row++)
        std::memcpy(&atlas_.alpha[size_t(g.ay + row) * kAtlasSize + g.ax],
                    s->bitmap.buffer + ptrdiff_t(row) * s->bitmap.pitch, size_t(g.w));
      atlas_.version++;
      g.placed = true;
    }
  }
  return glyphs_.emplace(key, g).first->second;
}

float Font::advance(uint32_t cp, float size) {
  if (!face_ || !(size > 0)) return 0;
  const int s64 = rasterSize64(size);
  return glyph(cp, s64).advance * (size * 64.0f / float(s64));
}

float Font::textWidth(const std::string& utf8, float size) {
  float widest = 0, line = 0;
  for (uint32_t cp : decodeUtf8(utf8)) {
    if (cp == '\n') {
      widest = std::fmax(widest, line);
      line = 0;
    } else {
      line += advance(cp, size);
    }
  }
  return std::fmax(widest, line);
}

void Font::layout(const std::string& utf8, float x, float y, const TextStyle& st, std::vector<GlyphQuad>& out) {
  if (!face_ || !(st.size > 0)) return;
  const std::vector<uint32_t> cps = decodeUtf8(utf8);
  const int s64 = rasterSize64(st.size);
  const float scale = st.size * 64.0f / float(s64);
  const float leading = st.leadingSet ? st.leading : defaultLeading(st.size);
  // Make sure every glyph is in the atlas first: if the atlas fills up half way, it is
  // cleared and filled again with this text's glyphs only (a second overflow means the text
  // alone is too much; what does not fit is left out).
  const long resets = atlasResets_;
  for (uint32_t cp : cps) glyph(cp, s64);
  if (atlasResets_ != resets) {
    const long again = atlasResets_;
    for (uint32_t cp : cps) glyph(cp, s64);
    if (atlasResets_ != again)
      warnOnce("text:atlas", "text(): too many different characters at this size for the glyph atlas; some are not drawn");
  }

  // PGraphics.text(char[], ...): the extra height of the lines after the first.
  int newlines = 0;
  for (uint32_t cp : cps) newlines += cp == '\n';
  const float high = newlines * leading;
  if (st.alignY == kAlignCenter) y += (ascent(st.size) - high) / 2;
  else if (st.alignY == kAlignTop) y += ascent(st.size);
  else if (st.alignY == kAlignBottom) y -= descent(st.size) + high;

  size_t start = 0;
  while (start <= cps.size()) {
    size_t end = start;
    while (end < cps.size() && cps[end] != '\n') end++;
    float width = 0;
    for (size_t i = start; i < end; i++) width += glyph(cps[i], s64).advance * scale;
    float pen = x;
    if (st.alignX == kAlignCenter) pen -= width / 2;
    else if (st.alignX == kAlignRight) pen -= width;
    for (size_t i = start; i < end; i++) {
      const Glyph& g = glyph(cps[i], s64);
      if (g.placed) {
        GlyphQuad q;
        q.x0 = pen + float(g.left) * scale;
        q.y0 = y - float(g.top) * scale;
        q.x1 = q.x0 + float(g.w) * scale;
        q.y1 = q.y0 + float(g.h) * scale;
        const float inv = 1.0f / float(kAtlasSize);
        q.u0 = float(g.ax) * inv;
        q.v0 = float(g.ay) * inv;
        q.u1 = float(g.ax + g.w) * inv;
        q.v1 = float(g.ay + g.h) * inv;
        out.push_back(q);
      }
      pen += g.advance * scale;
    }
    if (end == cps.size()) break;
    start = end + 1;
    y += leading;
  }
}

std::vector<uint32_t> decodeUtf8(const std::string& s) {
  std::vector<uint32_t> out;
  out.reserve(s.size());
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    uint32_t cp = n == 0 ? c : n == 1 ? (c & 0x1F) : n == 2 ? (c & 0x0F) : (c & 0x07);
    bool ok = n >= 0;
    for (int k = 1; ok && k <= n; k++) {
      if (i + size_t(k) >= s.size()) { ok = false; break; }
      const unsigned char d = static_cast<unsigned char>(s[i + size_t(k)]);
      if ((d >> 6) != 2) ok = false;
      else cp = (cp << 6) | (d & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are malformed too.
    static const uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
    if (ok && n > 0 && (cp < kMin[n] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF)) ok = false;
    if (!ok) {
      out.push_back(0xFFFD);
      i++;
      continue;
    }
    out.push_back(cp);
    i += size_t(n) + 1;
  }
  return out;
}

namespace {
bool gFontNamed = false;  // setFontFile(): a test (or a student) can point at another font
std::string gFontFile;
}  // namespace

void setFontFile(const std::string& path) {
  gFontNamed = true;
  gFontFile = path;
}

std::string findDefaultFontPath() {
  std::string why;
  return findDefaultFontPath(why);
}

// Every candidate must be a readable regular file (input_file.h): a name too long, a link
// loop or a FIFO is "no font" with its reason, never an exception or a read that blocks.
std::string findDefaultFontPath(std::string& why) {
  if (gFontNamed) {  // P3D_FONT
    if (isReadableRegularFile(gFontFile, why)) return gFontFile;
    why = "P3D_FONT names " + gFontFile + ": " + why;
    return "";
  }
  const char* kDebian = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (isReadableRegularFile(kDebian, why)) return kDebian;
  why.clear();
  // fontconfig's command line, when it is there (no library dependency for one lookup).
  for (const char* pattern : {"DejaVu Sans", "sans-serif"}) {
    std::string cmd = std::string("fc-match -f '%{file}' '") + pattern + "' 2>/dev/null";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) continue;
    char buf[4096] = {0};
    size_t n = std::fread(buf, 1, sizeof buf - 1, p);
    pclose(p);
    std::string path(buf, n);
    std::string ignored;
    if (!path.empty() && isReadableRegularFile(path, ignored)) return path;
  }
  return "";
}

Font* defaultFont() {
  static std::unique_ptr<Font> font;
  static bool tried = false;
  if (!tried) {
    tried = true;
    std::string why, error;
    std::string path = findDefaultFontPath(why);
    auto f = std::make_unique<Font>();
    if (path.empty() && !why.empty()) {
      warnOnce("text:font", "text(): no font found: " + why + "; text is not drawn");
    } else if (path.empty()) {
      warnOnce("text:font", "text(): no font found (install fonts-dejavu-core, or set P3D_FONT to a .ttf file); text is not drawn");
    } else if (!f->open(path, error)) {
      warnOnce("text:font", "text(): " + error + "; text is not drawn");
    } else {
      font = std::move(f);
    }
  }
  return font.get();
}

}  // namespace p3d
