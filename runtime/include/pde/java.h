// pde/java.h - the Java that a Processing sketch is written in, for the C++ that pde2cpp writes
// from a .pde sketch (and for a hand port that wants Java's meaning).
//
//   Java                              C++ (what pde2cpp writes)
//   Ball b = new Ball(1, 2);          Ref<Ball> b = new Ball(1, 2);       a counted reference
//   b.x, b.move()                     b->x, b->move()                     null: NullPointerException
//   float[] a = new float[n];         Array<float> a = newArray<float>(n);
//   a[i], a.length                    a[i], a.length()                    out of bounds: ArrayIndexOutOfBounds...
//   String s = "x = " + x;            String s = String("x = ") + x;      Java's text for numbers
//   ArrayList<Ball> list              Ref<ArrayList<Ball>> list
//   (int) f, int(f)                   pde::toInt(f)                       NaN -> 0, saturating
//   a / b, a % b (int, b not known)   pde::div(a, b), pde::mod(a, b)      / by zero: ArithmeticException
//   x << n, x >>> n                   pde::shl(x, n), pde::ushr(x, n)
//   char, byte, long                  char16_t, signed char, long
//
// int arithmetic wraps as Java's does because sketches from .pde files are built with -fwrapv.
// Everything is in namespace pde; the names a sketch spells as Java does (String, Array,
// ArrayList, ...) are also brought into the global namespace here, so the port reads like the
// sketch. str() stays pde::str(): processing.h has its own str() for C++'s types (for float and
// double the shortest digits, where Java 17 sometimes prints more; pde::str prints Java 17's). This header is not included by processing.h: a .cpp sketch that does not want it
// never sees it.
#pragma once

#include <cstdio>

#include "java_core.h"
#include "java_string.h"
#include "java_array.h"
#include "java_list.h"
#include "java_map.h"
#include "java_math.h"

namespace pde {

// Processing's printArray(): one "[i] value" line per element (Strings and chars quoted).
template <class T>
String arrayLine(int i, const T& v) {
  if constexpr (std::is_same_v<T, String>) return String("[") + i + "] \"" + v + "\"";
  else if constexpr (std::is_same_v<T, char16_t>) return String("[") + i + "] '" + v + "'";
  else return String("[") + i + "] " + v;
}
void printLine(const String& s);  // println(s) through the runtime (stdout, flushed)
// println(s) / print(s) of a String (found by its type: processing.h's println() templates
// would turn it into str(s) and back).
void println(const String& s);
void print(const String& s);
template <class T>
void printArray(const Array<T>& a) {
  if (a.isNull()) return printLine(String("null"));
  for (int i = 0; i < a.length(); i++) printLine(arrayLine(i, a[i]));
}
// println(a) for an array of objects or Strings: Java calls println(Object...), which prints
// the elements separated by spaces.
template <class T>
String spaced(const Array<T>& a) {
  if (a.isNull()) return String("null");
  String s("");
  for (int i = 0; i < a.length(); i++) s = (i ? s + " " : s) + a[i];
  return s;
}

// Processing's string functions (PApplet) on Java Strings.
String join(const Array<String>& list, const String& separator);
Array<String> split(const String& value, char16_t delim);
Array<String> split(const String& value, const String& delim);
Array<String> splitTokens(const String& value);
Array<String> splitTokens(const String& value, const String& delims);
String trim(const String& s);
String hex(int value);
String hex(int value, int digits);
String binary(int value);
String binary(int value, int digits);
int unhex(const String& s);
int unbinary(const String& s);

// Processing's array functions (PApplet): append, shorten, expand, concat, subset, reverse, sort.
template <class T>
Array<T> append(const Array<T>& a, const Elem<T>& v) {
  Array<T> r = newArray<T>(a.length() + 1);
  std::copy(a.begin(), a.end(), r.begin());
  r[a.length()] = v;
  return r;
}
template <class T>
Array<T> shorten(const Array<T>& a) {
  Array<T> r = newArray<T>(a.length() - 1);
  std::copy(a.begin(), a.end() - 1, r.begin());
  return r;
}
template <class T>
Array<T> expand(const Array<T>& a, int newSize) {
  Array<T> r = newArray<T>(newSize);
  std::copy(a.begin(), a.begin() + std::min(newSize, a.length()), r.begin());
  return r;
}
template <class T>
Array<T> expand(const Array<T>& a) { return expand(a, a.length() > 0 ? a.length() << 1 : 1); }
template <class T>
Array<T> concat(const Array<T>& a, const Array<T>& b) {
  Array<T> r = newArray<T>(a.length() + b.length());
  std::copy(b.begin(), b.end(), std::copy(a.begin(), a.end(), r.begin()));
  return r;
}
template <class T>
Array<T> subset(const Array<T>& a, int start, int count) {
  if (start < 0 || count < 0 || start + count > a.length())
    indexOutOfBounds("ArrayIndexOutOfBoundsException", start + count, a.length());
  Array<T> r = newArray<T>(count);
  std::copy(a.begin() + start, a.begin() + start + count, r.begin());
  return r;
}
template <class T>
Array<T> subset(const Array<T>& a, int start) { return subset(a, start, a.length() - start); }
template <class T>
Array<T> reverse(const Array<T>& a) {
  Array<T> r = a.clone();
  std::reverse(r.begin(), r.end());
  return r;
}
Array<int> sort(const Array<int>& a);
Array<float> sort(const Array<float>& a);  // Java's order: -0.0 before 0.0, NaN last
Array<String> sort(const Array<String>& a);
template <class T>
void arrayCopy(const Array<T>& src, int srcPos, const Array<T>& dst, int dstPos, int length) {
  if (srcPos < 0 || dstPos < 0 || length < 0 || srcPos + length > src.length() || dstPos + length > dst.length())
    indexOutOfBounds("ArrayIndexOutOfBoundsException", std::max(srcPos, dstPos) + length, std::min(src.length(), dst.length()));
  std::vector<Elem<T>> tmp(src.begin() + srcPos, src.begin() + srcPos + length);
  std::copy(tmp.begin(), tmp.end(), dst.begin() + dstPos);
}
template <class T>
void arrayCopy(const Array<T>& src, const Array<T>& dst, int length) { arrayCopy(src, 0, dst, 0, length); }
template <class T>
void arrayCopy(const Array<T>& src, const Array<T>& dst) { arrayCopy(src, 0, dst, 0, src.length()); }

}  // namespace pde

// The Java names, spelled as the sketch spells them.
using pde::Array;
using pde::ArrayList;
using pde::FloatList;
using pde::HashMap;
using pde::IntList;
using pde::MapEntry;
using pde::newArray;
using pde::Object;
using pde::printArray;
using pde::Ref;
using pde::String;
using pde::StringList;
