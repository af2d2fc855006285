// pde/java_string.h - Java's String: immutable UTF-16 text that can be null, with Java's
// methods, Java's `+` (numbers formatted as Float.toString / Double.toString of Java 17 format
// them), and conversions to and from std::string (UTF-8) for the Processing API.
//
// Part of pde/java.h.
#pragma once

#include <memory>
#include <string>

#include "java_core.h"

namespace pde {

template <class T>
class Array;

class String {
 public:
  String() = default;  // null, as a Java String field starts
  String(std::nullptr_t) {}
  String(const char* utf8);
  String(const std::string& utf8);
  explicit String(std::u16string units);

  // UTF-8 for the Processing API: text(s, x, y), println(s), ... (NullPointerException if null)
  operator std::string() const { return utf8(); }
  std::string utf8() const;
  const std::u16string& units() const;  // NullPointerException if null
  bool isNull() const { return !s_; }

  // java.lang.String
  int length() const { return int(units().size()); }
  bool isEmpty() const { return units().empty(); }
  char16_t charAt(int index) const;
  String substring(int begin) const;
  String substring(int begin, int end) const;
  int indexOf(const String& s) const { return indexOf(s, 0); }
  int indexOf(const String& s, int from) const;
  int indexOf(char16_t c) const { return indexOf(c, 0); }
  int indexOf(char16_t c, int from) const;
  int lastIndexOf(const String& s) const;
  int lastIndexOf(char16_t c) const;
  bool contains(const String& s) const { return indexOf(s) >= 0; }
  bool startsWith(const String& s) const;
  bool endsWith(const String& s) const;
  bool equals(const String& o) const;  // false for null, as Java's equals(null)
  bool equalsIgnoreCase(const String& o) const;
  int compareTo(const String& o) const;
  int compareToIgnoreCase(const String& o) const;
  String toUpperCase() const;  // ASCII and Latin-1 letters (Java maps every Unicode letter)
  String toLowerCase() const;
  String trim() const;
  String replace(char16_t from, char16_t to) const;
  String replace(const String& from, const String& to) const;
  String concat(const String& s) const;
  String repeat(int count) const;
  int hashCode() const;  // Java's: s[0]*31^(n-1) + ... + s[n-1], wrapping
  Array<char16_t> toCharArray() const;
  // split(regex): pde2cpp accepts a pattern without regular-expression characters only.
  Array<String> split(const String& separator) const;

 private:
  std::shared_ptr<const std::u16string> s_;
};

template <>
struct JavaValue<String> : std::true_type {};
template <class U>
struct JavaValue<Ref<U>> : std::true_type {};

// s == null
inline bool operator==(const String& s, std::nullptr_t) { return s.isNull(); }
inline bool operator!=(const String& s, std::nullptr_t) { return !s.isNull(); }
inline bool operator==(std::nullptr_t, const String& s) { return s.isNull(); }
inline bool operator!=(std::nullptr_t, const String& s) { return !s.isNull(); }

// ---------------------------------------------------------------------------------------------
// Text of a value, as Java's String.valueOf / string concatenation writes it. Processing's str()
// is the same function.
// ---------------------------------------------------------------------------------------------
String floatToString(float v);    // Float.toString, Java 17's digits (see java_format.cpp)
String doubleToString(double v);  // Double.toString, Java 17's digits

inline String str(const String& s) { return s.isNull() ? String("null") : s; }
inline String str(const char* s) { return String(s); }
inline String str(const std::string& s) { return String(s); }
String str(int v);
String str(long v);
inline String str(short v) { return str(int(v)); }
inline String str(signed char v) { return str(int(v)); }  // byte
String str(char16_t c);
inline String str(char c) { return str(char16_t(static_cast<unsigned char>(c))); }
inline String str(bool b) { return String(b ? "true" : "false"); }
inline String str(float v) { return floatToString(v); }
inline String str(double v) { return doubleToString(v); }
inline String str(std::nullptr_t) { return String("null"); }
template <class T>
String str(const Ref<T>& r) {
  if (r.get() == nullptr) return String("null");
  if constexpr (boxed<T>) return String(r->toString());  // PVector: "[ 1.0, 2.0, 0.0 ]"
  else return r.object()->toString();
}

// Java's `+` when one side is a String: the other side's text appended.
String operator+(const String& a, const String& b);
String operator+(const String& a, const char* b);
String operator+(const char* a, const String& b);
template <class T, class = decltype(str(std::declval<const T&>()))>
String operator+(const String& a, const T& b) { return a + str(b); }
template <class T, class = decltype(str(std::declval<const T&>())),
          class = std::enable_if_t<!std::is_same_v<T, String>>>
String operator+(const T& a, const String& b) { return str(a) + b; }
// s += x (s = s + x)
template <class T>
String& operator+=(String& s, const T& x) { return s = s + x; }

// ---------------------------------------------------------------------------------------------
// Processing's conversions from text: int("12"), float("1.5"): a number, or 0 (int) and NaN
// (float) for text that is not one, as PApplet.parseInt / parseFloat.
// ---------------------------------------------------------------------------------------------
int parseInt(const String& s);
int parseInt(const String& s, int otherwise);
float parseFloat(const String& s);
float parseFloat(const String& s, float otherwise);
bool parseBoolean(const String& s);
// Java's Integer.parseInt / Float.parseFloat: NumberFormatException for text that is not one.
int integerParseInt(const String& s);
float floatParseFloat(const String& s);
double doubleParseDouble(const String& s);

// UTF-8 <-> UTF-16 (invalid UTF-8 bytes become U+FFFD, as Java's decoder does).
std::u16string utf16(const std::string& utf8);
std::string utf8(const std::u16string& utf16);

}  // namespace pde
