// java_number.cpp - Float.toString and Double.toString with the digits Java 17 prints.
//
// Java 17's digits are not always the shortest that read back to the same number (Java 19
// changed that): println(4.7481155E8f) prints 4.74811552E8 there. Sketches print floats all
// the time, so this reproduces Java 17's algorithm (OpenJDK's FloatingDecimal, restated here):
//
//  1. A value that is a whole number below 2^63 (binary exponent 0..62, no bits below the
//     point) is written with all its integer digits, less the trailing zeros; when it has more
//     bits than the type's precision (a float above 2^24), the last k digits are dropped with
//     rounding, k = floor(log10(2^(e - p - 1))) for exponent e and p significant bits.
//  2. Otherwise Steele & White's free-format digit generation: v = B/S * 10^k with M half an
//     ulp (scaled like B; a quarter below a power of two), digits taken while the remainder is
//     neither below M ("low") nor within M of the next digit ("high"), the last digit rounded
//     from which test stopped it (ties: up from an odd digit). In E-form (value < 10^-3 or
//     >= 10^7) at least two digits are taken. When B and 10S fit in 64 bits the "high" test is
//     B + M > 10S, with big integers it is B + M >= 10S: Java's two code paths differ there,
//     and so do their digits; both are kept.
//  3. Layout: 0.001 <= |v| < 10^7 as "ddd.ddd" (at least one digit after the point), else
//     "d.dddE[-]x".
//
// Checked against a real Java 17 run over 700,000 values of each type (tests/pde, pde_number).
#include "java_number.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace p3d {
namespace {

// A non-negative big integer (base 2^32, least significant word first), just the operations the
// digit loop needs.
struct Big {
  std::vector<std::uint32_t> w;

  static Big of(std::uint64_t v) {
    Big b;
    while (v) {
      b.w.push_back(std::uint32_t(v));
      v >>= 32;
    }
    return b;
  }
  void trim() {
    while (!w.empty() && w.back() == 0) w.pop_back();
  }
  void mulSmall(std::uint32_t m) {
    std::uint64_t carry = 0;
    for (auto& x : w) {
      std::uint64_t t = std::uint64_t(x) * m + carry;
      x = std::uint32_t(t);
      carry = t >> 32;
    }
    if (carry) w.push_back(std::uint32_t(carry));
  }
  void mulPow5(int n) {
    for (; n >= 13; n -= 13) mulSmall(1220703125u);  // 5^13
    std::uint32_t p = 1;
    while (n-- > 0) p *= 5;
    mulSmall(p);
  }
  void shiftLeft(int n) {
    if (w.empty() || n == 0) return;
    int words = n / 32, bits = n % 32;
    std::vector<std::uint32_t> r(std::size_t(words), 0);
    std::uint32_t carry = 0;
    for (auto x : w) {
      r.push_back(bits ? (x << bits) | carry : x);
      carry = bits ? x >> (32 - bits) : 0;
    }
    if (carry) r.push_back(carry);
    w.swap(r);
  }
  static int cmp(const Big& a, const Big& b) {
    if (a.w.size() != b.w.size()) return a.w.size() < b.w.size() ? -1 : 1;
    for (std::size_t i = a.w.size(); i-- > 0;)
      if (a.w[i] != b.w[i]) return a.w[i] < b.w[i] ? -1 : 1;
    return 0;
  }
  void sub(const Big& b) {  // *this -= b, *this >= b
    std::int64_t borrow = 0;
    for (std::size_t i = 0; i < w.size(); i++) {
      std::int64_t t = std::int64_t(w[i]) - (i < b.w.size() ? b.w[i] : 0) - borrow;
      borrow = t < 0;
      w[i] = std::uint32_t(t + (borrow << 32));
    }
    trim();
  }
  static Big add(const Big& a, const Big& b) {
    Big r;
    std::uint64_t carry = 0;
    for (std::size_t i = 0; i < std::max(a.w.size(), b.w.size()); i++) {
      std::uint64_t t = carry + (i < a.w.size() ? a.w[i] : 0) + (i < b.w.size() ? b.w[i] : 0);
      r.w.push_back(std::uint32_t(t));
      carry = t >> 32;
    }
    if (carry) r.w.push_back(std::uint32_t(carry));
    return r;
  }
};

Big pow52(int p5, int p2) {
  Big b = Big::of(1);
  b.mulPow5(p5);
  b.shiftLeft(p2);
  return b;
}

// Bits needed for 5^i, i < 27 (Java's estimate table; beyond it 3 per factor).
int bitsOfPow5(int i) {
  if (i >= 27) return i * 3;
  std::uint64_t p = 1;
  for (int k = 0; k < i; k++) p *= 5;
  int bits = 0;
  while (p >> bits) bits++;
  return i == 0 ? 0 : bits;
}

std::uint64_t pow5(int i) {
  std::uint64_t p = 1;
  while (i-- > 0) p *= 5;
  return p;
}

struct Digits {
  char d[32];
  int n = 0;
  int decExponent = 0;  // value = 0.d1d2... * 10^decExponent
};

// Step 1: a whole number, all its digits (see the header).
void integerDigits(std::uint64_t value, int insignificant, Digits& out) {
  int decExp = 0;
  if (insignificant != 0) {
    std::uint64_t p10 = 1;
    for (int i = 0; i < insignificant; i++) p10 *= 10;
    std::uint64_t residue = value % p10;
    value /= p10;
    decExp += insignificant;
    if (residue >= (p10 >> 1)) value++;
  }
  char buf[24] = {};
  int n = 0;
  while (value) {
    buf[n++] = char('0' + value % 10);
    value /= 10;
  }
  int lead = n;  // digits before the point
  int first = 0;
  while (first < n && buf[first] == '0') first++;  // trailing zeros (buf is reversed)
  out.n = 0;
  for (int i = n - 1; i >= first; i--) out.d[out.n++] = buf[i];
  out.decExponent = decExp + lead;
}

void roundUp(Digits& g) {
  int i = g.n - 1;
  while (i >= 0 && g.d[i] == '9') g.d[i--] = '0';
  if (i < 0) {  // 9...9 -> 10...0
    g.d[0] = '1';
    g.decExponent++;
    return;
  }
  g.d[i]++;
}

// fractBits: the significand with its leading bit at bit 52; binExp: unbiased exponent;
// significantBits: 53 (double), 24 (float), fewer for subnormals.
Digits toDigits(int binExp, std::uint64_t fractBits, int significantBits) {
  Digits g;
  const int tailZeros = __builtin_ctzll(fractBits);
  const int nFractBits = 53 - tailZeros;
  const int nTinyBits = std::max(0, nFractBits - binExp - 1);
  if (binExp <= 62 && binExp >= -21 && nTinyBits == 0) {
    int insignificant = 0;
    if (binExp > significantBits) {
      int p2 = binExp - significantBits - 1;
      if (p2 > 1 && p2 < 64) {
        std::uint64_t v = std::uint64_t(1) << p2;
        while (v >= 10) {
          v /= 10;
          insignificant++;
        }
      }
    }
    std::uint64_t value = binExp >= 52 ? fractBits << (binExp - 52) : fractBits >> (52 - binExp);
    integerDigits(value, insignificant, g);
    return g;
  }

  // Estimate k = floor(log10(v)), as Java does (the same double operations in the same order).
  std::uint64_t bits = (std::uint64_t(1023) << 52) | (fractBits & ((std::uint64_t(1) << 52) - 1));
  double d2;
  std::memcpy(&d2, &bits, 8);
  double est = (d2 - 1.5) * 0.289529654 + 0.176091259 + double(binExp) * 0.301029995663981;
  int decExp = int(std::floor(est));

  int B5 = std::max(0, -decExp), B2 = B5 + nTinyBits + binExp;
  int S5 = std::max(0, decExp), S2 = S5 + nTinyBits;
  int M5 = B5, M2 = B2 - significantBits;
  fractBits >>= tailZeros;
  B2 -= nFractBits - 1;
  int common2 = std::min(B2, S2);
  B2 -= common2;
  S2 -= common2;
  M2 -= common2;
  if (nFractBits == 1) M2 -= 1;  // a power of two: the next value below is half as far
  if (M2 < 0) {
    B2 -= M2;
    S2 -= M2;
    M2 = 0;
  }

  bool low, high;
  int q;
  int Bbits = nFractBits + B2 + bitsOfPow5(B5);
  int tenSbits = S2 + 1 + bitsOfPow5(S5 + 1);
  long lowDigitDifference = 0;
  if (Bbits < 64 && tenSbits < 64) {
    // Java's int and long paths (wrapping arithmetic kept: a wrapped m means low and high).
    std::int64_t b = std::int64_t(fractBits * pow5(B5)) << B2;
    std::int64_t s = std::int64_t(pow5(S5)) << S2;
    std::int64_t m = std::int64_t(pow5(M5)) << M2;
    std::int64_t tens = s * 10;
    // Java computes these in int when everything fits in 32 bits, else in long; its sums and
    // products wrap there, and that is kept (a wrapped m stops the loop: "m might overflow").
    const bool ints = Bbits < 32 && tenSbits < 32;
    auto wrap = [ints](std::uint64_t x) -> std::int64_t {
      return ints ? std::int64_t(std::int32_t(std::uint32_t(x))) : std::int64_t(x);
    };
    auto plus = [&](std::int64_t x, std::int64_t y) { return wrap(std::uint64_t(x) + std::uint64_t(y)); };
    auto times10 = [&](std::int64_t x) { return wrap(std::uint64_t(x) * 10u); };
    q = int(b / s);
    b = 10 * (b % s);
    m = times10(m);
    low = b < m;
    high = plus(b, m) > tens;
    if (q == 0 && !high) decExp--;
    else g.d[g.n++] = char('0' + q);
    if (decExp < -3 || decExp >= 8) high = low = false;
    while (!low && !high) {
      q = int(b / s);
      b = 10 * (b % s);
      m = times10(m);
      if (m > 0) {
        low = b < m;
        high = plus(b, m) > tens;
      } else {
        low = high = true;
      }
      g.d[g.n++] = char('0' + q);
    }
    lowDigitDifference = long(plus(plus(b, b), -tens));
  } else {
    Big S = pow52(S5, S2);
    Big B = Big::of(fractBits);
    B.mulPow5(B5);
    B.shiftLeft(B2);
    Big M = pow52(M5 + 1, M2 + 1);  // 10 * M
    Big tenS = pow52(S5 + 1, S2 + 1);
    auto quoRem = [&]() {  // q = B / S (< 10), B = (B % S) * 10
      int digit = 0;
      while (Big::cmp(B, S) >= 0) {
        B.sub(S);
        digit++;
      }
      B.mulSmall(10);
      B.trim();
      return digit;
    };
    q = quoRem();
    low = Big::cmp(B, M) < 0;
    high = Big::cmp(tenS, Big::add(B, M)) <= 0;
    if (q == 0 && !high) decExp--;
    else g.d[g.n++] = char('0' + q);
    if (decExp < -3 || decExp >= 8) high = low = false;
    while (!low && !high) {
      q = quoRem();
      M.mulSmall(10);
      low = Big::cmp(B, M) < 0;
      high = Big::cmp(tenS, Big::add(B, M)) <= 0;
      g.d[g.n++] = char('0' + q);
    }
    if (high && low) {
      B.shiftLeft(1);
      lowDigitDifference = Big::cmp(B, tenS);
    }
  }
  g.decExponent = decExp + 1;
  if (high) {
    if (low) {
      if (lowDigitDifference == 0) {
        if ((g.d[g.n - 1] - '0') & 1) roundUp(g);
      } else if (lowDigitDifference > 0) {
        roundUp(g);
      }
    } else {
      roundUp(g);
    }
  }
  return g;
}

std::string layout(bool negative, const Digits& g) {
  std::string r = negative ? "-" : "";
  const std::string digits(g.d, std::size_t(g.n));
  const int e = g.decExponent;
  if (e > 0 && e < 8) {
    int whole = std::min(g.n, e);
    r += digits.substr(0, std::size_t(whole));
    if (whole < e) {
      r += std::string(std::size_t(e - whole), '0') + ".0";
    } else {
      r += '.';
      r += whole < g.n ? digits.substr(std::size_t(whole)) : "0";
    }
  } else if (e <= 0 && e > -3) {
    r += "0." + std::string(std::size_t(-e), '0') + digits;
  } else {
    r += digits.substr(0, 1) + "." + (g.n > 1 ? digits.substr(1) : "0") + "E" + std::to_string(e - 1);
  }
  return r;
}

}  // namespace

std::string javaDoubleText(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  bool negative = bits >> 63;
  std::uint64_t fract = bits & ((std::uint64_t(1) << 52) - 1);
  int binExp = int((bits >> 52) & 0x7ff);
  if (binExp == 0x7ff) return fract ? "NaN" : negative ? "-Infinity" : "Infinity";
  int significantBits;
  if (binExp == 0) {
    if (fract == 0) return negative ? "-0.0" : "0.0";
    int leadingZeros = __builtin_clzll(fract);
    int shift = leadingZeros - 11;
    fract <<= shift;
    binExp = 1 - shift;
    significantBits = 64 - leadingZeros;
  } else {
    fract |= std::uint64_t(1) << 52;
    significantBits = 53;
  }
  return layout(negative, toDigits(binExp - 1023, fract, significantBits));
}

std::string javaFloatText(float v) {
  std::uint32_t bits;
  std::memcpy(&bits, &v, 4);
  bool negative = bits >> 31;
  std::uint32_t fract = bits & 0x7fffff;
  int binExp = int((bits >> 23) & 0xff);
  if (binExp == 0xff) return fract ? "NaN" : negative ? "-Infinity" : "Infinity";
  int significantBits;
  if (binExp == 0) {
    if (fract == 0) return negative ? "-0.0" : "0.0";
    int leadingZeros = __builtin_clz(fract);
    int shift = leadingZeros - 8;
    fract <<= shift;
    binExp = 1 - shift;
    significantBits = 32 - leadingZeros;
  } else {
    fract |= 1u << 23;
    significantBits = 24;
  }
  return layout(negative, toDigits(binExp - 127, std::uint64_t(fract) << 29, significantBits));
}

}  // namespace p3d
