// strings.cpp - str(), nf(), nfs(), nfp(), nfc(), print(), println() (Processing's "Data:
// String Functions" and "Output: Text Area").
//
// Numbers print as in Java: str(float) is Float.toString (the shortest decimal that reads
// back as the same float; "1.0", "0.1", "1.0E-5"), nf() is PApplet's NumberFormat (round half
// to even on the exact binary value, which is what printf's "%.*f" does). Float.toString is
// the JDK 19+ one, which Processing's JDK 17 matches except for a few values where it prints
// more digits than needed (JDK-4511638: Float.MIN_NORMAL is "1.17549435E-38" there).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "processing.h"

namespace {

// Java's Float/Double.toString layout for the shortest round-trip digits `d` (no point) and
// the decimal exponent `e` of the first digit: d[0].d[1..] x 10^e.
std::string javaLayout(bool negative, std::string d, int e) {
  while (d.size() > 1 && d.back() == '0') d.pop_back();
  std::string s = negative ? "-" : "";
  if (e >= -3 && e < 7) {  // 10^-3 <= |v| < 10^7: plain notation, at least one decimal
    if (e < 0) {
      s += "0." + std::string(size_t(-e - 1), '0') + d;
    } else {
      std::string whole = d.substr(0, std::min(d.size(), size_t(e + 1)));
      whole.append(size_t(e + 1) - whole.size(), '0');
      std::string frac = d.size() > size_t(e + 1) ? d.substr(size_t(e + 1)) : "0";
      s += whole + "." + frac;
    }
  } else {  // computerized scientific notation: 1.0E10, 1.234E-5
    s += d.substr(0, 1) + "." + (d.size() > 1 ? d.substr(1) : "0") + "E" + std::to_string(e);
  }
  return s;
}

// The shortest "%.Ne" digits that read back as `v` (as float when `isFloat`).
template <class T>
std::string javaToString(T v, bool isFloat) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v < 0 ? "-Infinity" : "Infinity";
  if (v == 0) return std::signbit(v) ? "-0.0" : "0.0";
  char buf[64];
  // At least two digits: where one would do, Java picks the two-digit decimal closest to v
  // (Double.MIN_VALUE is "4.9E-324", not "5.0E-324").
  const int maxDigits = isFloat ? 9 : 17;
  for (int p = 2; p <= maxDigits; p++) {
    std::snprintf(buf, sizeof buf, "%.*e", p - 1, double(v));
    const double back = std::strtod(buf, nullptr);
    if ((isFloat ? double(float(back)) == double(v) : back == double(v)) || p == maxDigits) break;
  }
  // buf: [-]d.ddde[+-]xx
  std::string t = buf;
  const bool negative = t[0] == '-';
  if (negative) t.erase(0, 1);
  const size_t ePos = t.find('e');
  const int e = std::atoi(t.c_str() + ePos + 1);
  std::string digits = t.substr(0, 1) + (ePos > 2 ? t.substr(2, ePos - 2) : "");
  return javaLayout(negative, digits, e);
}

// NumberFormat's grouping: commas every three digits of the integer part.
std::string group(const std::string& s) {
  size_t start = (s[0] == '-') ? 1 : 0;
  size_t end = s.find('.');
  if (end == std::string::npos) end = s.size();
  std::string out = s.substr(0, start);
  const std::string whole = s.substr(start, end - start);
  for (size_t i = 0; i < whole.size(); i++) {
    if (i > 0 && (whole.size() - i) % 3 == 0) out += ',';
    out += whole[i];
  }
  return out + s.substr(end);
}

// NumberFormat.format((double) num) with minimum integer digits `left` (0: Java's default 1)
// and exactly `right` decimals (0: Java's default of at most 3, trailing zeros dropped).
std::string formatFloat(float num, int left, int right, bool commas) {
  if (std::isnan(num)) return "NaN";                  // DecimalFormatSymbols' NaN
  if (std::isinf(num)) return num < 0 ? "-\u221E" : "\u221E";  // and infinity
  // DecimalFormat uses at most 309 integer and 340 fraction digits for a double.
  left = left < 0 ? 0 : (left > 309 ? 309 : left);
  right = right < 0 ? 0 : (right > 340 ? 340 : right);
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.*f", right == 0 ? 3 : right, double(num));
  std::string s = buf;
  if (right == 0) {  // at most 3 decimals, none shown when they are zeros
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  const bool negative = s[0] == '-';
  if (negative) s.erase(0, 1);
  size_t point = s.find('.');
  size_t whole = point == std::string::npos ? s.size() : point;
  const size_t minWhole = left == 0 ? 1 : size_t(left);
  if (whole < minWhole) s.insert(0, minWhole - whole, '0');
  // DecimalFormat keeps the minus sign of a value that rounds to zero ("-0.00"); "-0" too.
  if (negative) s.insert(0, "-");
  return commas ? group(s) : s;
}

std::string formatInt(long long num, int digits, bool commas) {
  if (digits > 309) digits = 309;  // DecimalFormat's limit, as for floats
  std::string s = std::to_string(num < 0 ? -num : num);
  if (digits > 0 && s.size() < size_t(digits)) s.insert(0, size_t(digits) - s.size(), '0');
  if (num < 0) s.insert(0, "-");
  return commas ? group(s) : s;
}

}  // namespace

std::string str(int v) { return std::to_string(v); }
std::string str(long v) { return std::to_string(v); }
std::string str(long long v) { return std::to_string(v); }
std::string str(unsigned v) { return std::to_string(v); }
std::string str(unsigned long v) { return std::to_string(v); }
std::string str(unsigned long long v) { return std::to_string(v); }
std::string str(float v) { return javaToString(v, true); }
std::string str(double v) { return javaToString(v, false); }
std::string str(bool v) { return v ? "true" : "false"; }
std::string str(char c) { return std::string(1, c); }
std::string str(const char* s) { return s ? s : "null"; }
std::string str(const std::string& s) { return s; }
std::string str(const PVector& v) { return v.toString(); }
std::string str(color c) { return std::to_string(int32_t(c.value)); }

std::string nf(float num) {
  // PApplet.nf(float): the int when num is whole, else str(num).
  if (std::isfinite(num) && std::fabs(num) < 2147483648.0f && num == float(int(num))) return str(int(num));
  return str(num);
}
std::string nf(int num, int digits) { return formatInt(num, digits, false); }
std::string nf(float num, int left, int right) { return formatFloat(num, left, right, false); }
std::string nfs(int num, int digits) { return num < 0 ? nf(num, digits) : " " + nf(num, digits); }
std::string nfs(float num, int left, int right) {
  return num < 0 ? nf(num, left, right) : " " + nf(num, left, right);
}
std::string nfp(int num, int digits) { return num < 0 ? nf(num, digits) : "+" + nf(num, digits); }
std::string nfp(float num, int left, int right) {
  return num < 0 ? nf(num, left, right) : "+" + nf(num, left, right);
}
std::string nfc(int num) { return formatInt(num, 0, true); }
std::string nfc(float num, int right) { return formatFloat(num, 0, right, true); }

void print(const std::string& s) {
  std::fputs(s.c_str(), stdout);
  std::fflush(stdout);
}
void println() { print(std::string("\n")); }
void println(const std::string& s) { print(s + "\n"); }
