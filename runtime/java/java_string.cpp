// java_string.cpp - java.lang.String's methods, UTF-8/UTF-16, and Processing's text parsing.
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/java_number.h"
#include "core/utf8.h"
#include "pde/java.h"

namespace pde {

String floatToString(float v) { return String(p3d::javaFloatText(v)); }
String doubleToString(double v) { return String(p3d::javaDoubleText(v)); }

// ---- UTF-8 <-> UTF-16 -----------------------------------------------------------------------
// Decoded as Java's UTF-8 decoder does: a byte that starts no valid sequence is U+FFFD.
std::u16string utf16(const std::string& s) {
  std::u16string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    std::uint32_t cp = 0xFFFD;
    int n = p3d::utf8Sequence(s, i, cp);
    if (n == 0) cp = 0xFFFD, n = 1;
    i += std::size_t(n);
    if (cp >= 0x10000) {
      cp -= 0x10000;
      out += char16_t(0xD800 + (cp >> 10));
      out += char16_t(0xDC00 + (cp & 0x3FF));
    } else {
      out += char16_t(cp);
    }
  }
  return out;
}

std::string utf8(const std::u16string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); i++) {
    std::uint32_t cp = s[i];
    if (cp >= 0xD800 && cp < 0xDC00 && i + 1 < s.size() && s[i + 1] >= 0xDC00 && s[i + 1] < 0xE000) {
      cp = 0x10000 + ((cp - 0xD800) << 10) + (s[i + 1] - 0xDC00);
      i++;
    } else if (cp >= 0xD800 && cp < 0xE000) {
      cp = '?';  // a lone surrogate: Java's encoder writes '?'
    }
    out += p3d::encodeUtf8(cp);
  }
  return out;
}

// ---- String -----------------------------------------------------------------------------------
// A null pointer is Java's null (cond ? "a" : null is a const char* in C++), not the text "null".
String::String(const char* s) {
  if (s) s_ = std::make_shared<const std::u16string>(utf16(s));
}
String::String(const std::string& s) : s_(std::make_shared<const std::u16string>(utf16(s))) {}
String::String(std::u16string u) : s_(std::make_shared<const std::u16string>(std::move(u))) {}

const std::u16string& String::units() const {
  if (!s_) nullPointer();
  return *s_;
}
std::string String::utf8() const { return pde::utf8(units()); }

char16_t String::charAt(int i) const {
  const std::u16string& u = units();
  if (i < 0 || std::size_t(i) >= u.size())
    throwJava("StringIndexOutOfBoundsException", "String index out of range: " + std::to_string(i));
  return u[std::size_t(i)];
}

String String::substring(int begin) const { return substring(begin, length()); }
String String::substring(int begin, int end) const {
  const std::u16string& u = units();
  if (begin < 0 || end > int(u.size()) || begin > end)
    throwJava("StringIndexOutOfBoundsException", "begin " + std::to_string(begin) + ", end " +
                                                     std::to_string(end) + ", length " + std::to_string(u.size()));
  return String(u.substr(std::size_t(begin), std::size_t(end - begin)));
}

int String::indexOf(const String& s, int from) const {
  const std::u16string& u = units();
  std::size_t at = u.find(s.units(), std::size_t(std::max(from, 0)));
  return at == std::u16string::npos ? -1 : int(at);
}
int String::indexOf(char16_t c, int from) const {
  const std::u16string& u = units();
  if (from >= int(u.size())) return -1;
  std::size_t at = u.find(c, std::size_t(std::max(from, 0)));
  return at == std::u16string::npos ? -1 : int(at);
}
int String::lastIndexOf(const String& s) const {
  std::size_t at = units().rfind(s.units());
  return at == std::u16string::npos ? -1 : int(at);
}
int String::lastIndexOf(char16_t c) const {
  std::size_t at = units().rfind(c);
  return at == std::u16string::npos ? -1 : int(at);
}
bool String::startsWith(const String& s) const { return units().compare(0, s.units().size(), s.units()) == 0; }
bool String::endsWith(const String& s) const {
  const std::u16string &u = units(), &t = s.units();
  return u.size() >= t.size() && u.compare(u.size() - t.size(), t.size(), t) == 0;
}
bool String::equals(const String& o) const { return !o.isNull() && units() == o.units(); }

namespace {
char16_t upper(char16_t c) {
  if ((c >= 'a' && c <= 'z') || (c >= 0xE0 && c <= 0xFE && c != 0xF7)) return char16_t(c - 32);
  return c;
}
char16_t lower(char16_t c) {
  if ((c >= 'A' && c <= 'Z') || (c >= 0xC0 && c <= 0xDE && c != 0xD7)) return char16_t(c + 32);
  return c;
}
}  // namespace

bool String::equalsIgnoreCase(const String& o) const {
  if (o.isNull()) return false;
  const std::u16string &a = units(), &b = o.units();
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); i++)
    if (upper(a[i]) != upper(b[i]) && lower(a[i]) != lower(b[i])) return false;
  return true;
}
int String::compareTo(const String& o) const {
  const std::u16string &a = units(), &b = o.units();
  std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; i++)
    if (a[i] != b[i]) return int(a[i]) - int(b[i]);
  return int(a.size()) - int(b.size());
}
int String::compareToIgnoreCase(const String& o) const {
  const std::u16string &a = units(), &b = o.units();
  std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; i++) {
    char16_t x = lower(upper(a[i])), y = lower(upper(b[i]));
    if (x != y) return int(x) - int(y);
  }
  return int(a.size()) - int(b.size());
}
String String::toUpperCase() const {
  std::u16string u = units();
  for (auto& c : u) c = upper(c);
  return String(std::move(u));
}
String String::toLowerCase() const {
  std::u16string u = units();
  for (auto& c : u) c = lower(c);
  return String(std::move(u));
}
String String::trim() const {  // Java's trim(): every char <= ' ' at both ends
  const std::u16string& u = units();
  std::size_t b = 0, e = u.size();
  while (b < e && u[b] <= u' ') b++;
  while (e > b && u[e - 1] <= u' ') e--;
  return String(u.substr(b, e - b));
}
String String::replace(char16_t from, char16_t to) const {
  std::u16string u = units();
  for (auto& c : u)
    if (c == from) c = to;
  return String(std::move(u));
}
String String::replace(const String& from, const String& to) const {
  const std::u16string &u = units(), &f = from.units(), &t = to.units();
  std::u16string out;
  if (f.empty()) {  // Java: the replacement before every char and at the end
    for (char16_t c : u) out += t, out += c;
    return String(out + t);
  }
  std::size_t at = 0;
  for (std::size_t hit; (hit = u.find(f, at)) != std::u16string::npos; at = hit + f.size()) out += u.substr(at, hit - at) + t;
  return String(out + u.substr(at));
}
String String::concat(const String& s) const { return String(units() + s.units()); }
String String::repeat(int count) const {
  if (count < 0) throwJava("IllegalArgumentException", "count is negative: " + std::to_string(count));
  std::u16string out;
  for (int i = 0; i < count; i++) out += units();
  return String(std::move(out));
}
int String::hashCode() const {
  std::uint32_t h = 0;
  for (char16_t c : units()) h = 31 * h + c;
  return int(h);
}
Array<char16_t> String::toCharArray() const {
  const std::u16string& u = units();
  Array<char16_t> a = newArray<char16_t>(int(u.size()));
  std::copy(u.begin(), u.end(), a.begin());
  return a;
}
// Java's split(regex) for a literal separator: trailing empty strings are dropped, and a
// leading empty one too when the separator matched at 0 with width > 0 ... (Java 8+: only a
// zero-width match at 0 is dropped; a literal separator keeps the leading "").
Array<String> String::split(const String& separator) const {
  const std::u16string &u = units(), &sep = separator.units();
  std::vector<String> parts;
  if (sep.empty()) {
    for (char16_t c : u) parts.push_back(String(std::u16string(1, c)));
  } else {
    std::size_t at = 0;
    for (std::size_t hit; (hit = u.find(sep, at)) != std::u16string::npos; at = hit + sep.size())
      parts.push_back(String(u.substr(at, hit - at)));
    parts.push_back(String(u.substr(at)));
    if (!u.empty())
      while (parts.size() > 1 && parts.back().units().empty()) parts.pop_back();
  }
  Array<String> a = newArray<String>(int(parts.size()));
  std::copy(parts.begin(), parts.end(), a.begin());
  return a;
}

String operator+(const String& a, const String& b) { return String(str(a).units() + str(b).units()); }
String operator+(const String& a, const char* b) { return a + String(b); }
String operator+(const char* a, const String& b) { return String(a) + b; }

String str(int v) { return String(std::to_string(v)); }
String str(long v) { return String(std::to_string(v)); }
String str(char16_t c) { return String(std::u16string(1, c)); }

// ---- parsing ------------------------------------------------------------------------------------
namespace {
// Java's Integer.parseInt: an optional sign and decimal digits, in range, nothing else.
bool parseJavaInt(const std::u16string& u, int& out) {
  if (u.empty()) return false;
  std::size_t i = 0;
  bool negative = false;
  if (u[0] == '-' || u[0] == '+') negative = u[0] == '-', i = 1;
  if (i == u.size()) return false;
  long v = 0;
  for (; i < u.size(); i++) {
    if (u[i] < '0' || u[i] > '9') return false;
    v = v * 10 + (u[i] - '0');
    if (v > 2147483648L) return false;
  }
  if (negative) v = -v;
  if (v > 2147483647L || v < -2147483648L) return false;
  out = int(v);
  return true;
}
// Java's Double.parseDouble / Float.parseFloat: leading/trailing whitespace allowed, decimal or
// "NaN"/"Infinity", an optional f/F/d/D suffix. F is float or double: Float.parseFloat rounds
// the decimal once, to float (strtof), not through a double.
template <class F>
bool parseJavaNumber(const String& s, F& out) {
  std::string t = s.trim().utf8();
  if (t.empty()) return false;
  std::string body = t;
  if (body.size() > 1 && (body.back() == 'f' || body.back() == 'F' || body.back() == 'd' || body.back() == 'D'))
    body.pop_back();
  std::size_t i = (body[0] == '+' || body[0] == '-') ? 1 : 0;
  std::string rest = body.substr(i);
  if (rest == "NaN" || rest == "Infinity") {
    out = rest == "NaN" ? F(NAN) : F(body[0] == '-' ? -INFINITY : INFINITY);
    return true;
  }
  bool digits = false;
  for (char c : rest) {
    if (c >= '0' && c <= '9') digits = true;
    else if (c != '.' && c != 'e' && c != 'E' && c != '+' && c != '-') return false;
  }
  if (!digits) return false;
  char* end = nullptr;
  if constexpr (std::is_same_v<F, float>) out = std::strtof(body.c_str(), &end);
  else out = std::strtod(body.c_str(), &end);
  return end && *end == 0;
}
}  // namespace

int parseInt(const String& s) { return parseInt(s, 0); }
// PApplet.parseInt: the digits before a '.', as Integer.parseInt reads them (no spaces), else
// `otherwise`; null: NullPointerException, as there.
int parseInt(const String& s, int otherwise) {
  int at = s.indexOf(u'.');
  int v;
  if (parseJavaInt(at < 0 ? s.units() : s.units().substr(0, std::size_t(at)), v)) return v;
  return otherwise;
}
float parseFloat(const String& s) { return parseFloat(s, NAN); }
float parseFloat(const String& s, float otherwise) {
  float f;
  if (!s.isNull() && parseJavaNumber(s, f)) return f;
  return otherwise;
}
bool parseBoolean(const String& s) { return !s.isNull() && s.equalsIgnoreCase(String("true")); }

int integerParseInt(const String& s) {
  int v;
  if (s.isNull() || !parseJavaInt(s.units(), v))
    throwJava("NumberFormatException", s.isNull() ? "Cannot parse null string: null" : "For input string: \"" + s.utf8() + "\"");
  return v;
}
template <class F>
F parseOrThrow(const String& s) {
  F v;
  if (s.isNull()) nullPointer();
  if (!parseJavaNumber(s, v)) throwJava("NumberFormatException", "For input string: \"" + s.utf8() + "\"");
  return v;
}
double doubleParseDouble(const String& s) { return parseOrThrow<double>(s); }
float floatParseFloat(const String& s) { return parseOrThrow<float>(s); }

}  // namespace pde
