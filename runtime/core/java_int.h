// java_int.h - Java's integer conversions where Processing's API returns them, without C++'s
// undefined behaviour: `(int)` of a long keeps the low 32 bits (two's complement).
#pragma once
#include <cstdint>

namespace p3d {

inline int javaIntOfLong(int64_t v) {
  const uint32_t low = uint32_t(uint64_t(v));
  return low < 0x80000000u ? int(low) : int(int64_t(low) - 0x100000000LL);
}

// millis(): PApplet's (int) of a 64-bit millisecond count, so it wraps to negative after
// 2^31 ms (24.8 days) and on, as Java's does. `ms` counts from the start (never negative);
// a count past 2^63 (never reached: 292 million years) stops there rather than overflow.
inline int javaMillis(double ms) {
  if (!(ms > 0)) return 0;
  if (ms >= 9.2e18) ms = 9.2e18;
  return javaIntOfLong(int64_t(ms));
}

}  // namespace p3d
