// utf8.h - strict UTF-8 for the runtime's text inputs (events files): what is valid, one
// character's code point, and back. (Text drawn by text() is decoded leniently instead, bad
// bytes shown as U+FFFD: text_layout.cpp.)
#pragma once
#include <cstdint>
#include <string>

namespace p3d {

// The length of the valid UTF-8 sequence at s[i] (1..4), or 0 if the bytes there are not
// one: a stray continuation byte, a truncated or overlong sequence, a surrogate (U+D800..
// U+DFFF) or a value past U+10FFFF. `cp` gets the code point.
inline int utf8Sequence(const std::string& s, size_t i, uint32_t& cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  int n;
  uint32_t min;
  if (c < 0x80) return cp = c, 1;
  if (c >= 0xC2 && c <= 0xDF) n = 1, cp = c & 0x1Fu, min = 0x80;
  else if (c >= 0xE0 && c <= 0xEF) n = 2, cp = c & 0x0Fu, min = 0x800;
  else if (c >= 0xF0 && c <= 0xF4) n = 3, cp = c & 0x07u, min = 0x10000;
  else return 0;
  if (i + size_t(n) >= s.size()) return 0;  // truncated
  for (int k = 1; k <= n; k++) {
    if ((b(i + size_t(k)) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + size_t(k)) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n + 1;
}

// The byte offset of the first invalid UTF-8 in s, or std::string::npos when it is all valid.
inline size_t firstInvalidUtf8(const std::string& s) {
  uint32_t cp;
  for (size_t i = 0; i < s.size();) {
    int n = utf8Sequence(s, i, cp);
    if (n == 0) return i;
    i += size_t(n);
  }
  return std::string::npos;
}

inline std::string encodeUtf8(uint32_t cp) {
  std::string s;
  if (cp < 0x80) {
    s += char(cp);
  } else if (cp < 0x800) {
    s += char(0xC0 | (cp >> 6));
    s += char(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += char(0xE0 | (cp >> 12));
    s += char(0x80 | ((cp >> 6) & 0x3F));
    s += char(0x80 | (cp & 0x3F));
  } else {
    s += char(0xF0 | (cp >> 18));
    s += char(0x80 | ((cp >> 12) & 0x3F));
    s += char(0x80 | ((cp >> 6) & 0x3F));
    s += char(0x80 | (cp & 0x3F));
  }
  return s;
}

}  // namespace p3d
