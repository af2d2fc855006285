// pde/java_math.h - java.lang.Math and Character where C++'s functions mean something else,
// and Processing's min()/max() of an array. Part of pde/java.h.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "java_array.h"

namespace pde {

// Math.abs(int): abs(MIN_VALUE) is MIN_VALUE (C++'s std::abs would be undefined).
constexpr int absInt(int a) { return a < 0 ? int(0u - unsigned(a)) : a; }
constexpr long absInt(long a) { return a < 0 ? long(0ul - static_cast<unsigned long>(a)) : a; }

// Math.max / Math.min: NaN if either is NaN, and -0.0 is less than 0.0.
template <class T>
constexpr T javaMax(T a, T b) {
  if constexpr (std::is_floating_point_v<T>) {
    if (a != a || b != b) return std::numeric_limits<T>::quiet_NaN();
    if (a == 0 && b == 0) return std::signbit(a) ? b : a;
  }
  return a >= b ? a : b;
}
template <class T>
constexpr T javaMin(T a, T b) {
  if constexpr (std::is_floating_point_v<T>) {
    if (a != a || b != b) return std::numeric_limits<T>::quiet_NaN();
    if (a == 0 && b == 0) return std::signbit(a) ? a : b;
  }
  return a <= b ? a : b;
}

// Math.round (and Processing's round()): the nearest integer, halves up, saturating, NaN 0.
inline int mathRound(float a) { return toInt(std::floor(double(a) + 0.5)); }  // exact in double
inline long mathRound(double a) {
  if (a != a) return 0;
  double r = std::floor(a);
  if (a - r >= 0.5) r += 1;  // a - r is exact: no rounding of a + 0.5 (0.49999999999999994)
  return toLong(r);
}

// Math.floorDiv / floorMod, Math.signum.
inline int floorDiv(int a, int b) {
  int q = div(a, b);
  if ((a % b != 0) && ((a < 0) != (b < 0))) q--;
  return q;
}
inline int floorMod(int a, int b) { return a - floorDiv(a, b) * b; }
template <class T>
T signum(T a) { return a > 0 ? T(1) : a < 0 ? T(-1) : a; }

// Math.random(): Java's is unseeded (different on every run); this one is fixed so that headless
// runs repeat, like random() before randomSeed() in this runtime.
double mathRandom();

// Character's tests, for ASCII and Latin-1 (Java's cover all of Unicode).
constexpr bool isDigit(char16_t c) { return c >= '0' && c <= '9'; }
constexpr bool isUpperCase(char16_t c) { return (c >= 'A' && c <= 'Z') || (c >= 0xC0 && c <= 0xDE && c != 0xD7); }
constexpr bool isLowerCase(char16_t c) { return (c >= 'a' && c <= 'z') || (c >= 0xDF && c <= 0xFF && c != 0xF7); }
constexpr bool isLetter(char16_t c) { return isUpperCase(c) || isLowerCase(c) || c > 0xFF; }
constexpr bool isLetterOrDigit(char16_t c) { return isLetter(c) || isDigit(c); }
constexpr bool isWhitespace(char16_t c) { return c == ' ' || (c >= 9 && c <= 13) || (c >= 0x1C && c <= 0x1F); }
constexpr char16_t toUpperCase(char16_t c) { return isLowerCase(c) && c != 0xDF && c != 0xFF ? char16_t(c - 32) : c; }
constexpr char16_t toLowerCase(char16_t c) { return isUpperCase(c) ? char16_t(c + 32) : c; }

// Processing's min(array) / max(array): ArrayIndexOutOfBoundsException for an empty one.
template <class T>
T min(const Array<T>& a) {
  if (a.length() == 0) indexOutOfBounds("ArrayIndexOutOfBoundsException", 0, 0);
  T m = a[0];
  for (T x : a) m = x < m ? x : m;
  return m;
}
template <class T>
T max(const Array<T>& a) {
  if (a.length() == 0) indexOutOfBounds("ArrayIndexOutOfBoundsException", 0, 0);
  T m = a[0];
  for (T x : a) m = x > m ? x : m;
  return m;
}

}  // namespace pde
