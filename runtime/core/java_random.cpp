// java_random.cpp - see java_random.h.
#include "java_random.h"

#include <cmath>

#include "color.h"  // javaInt
#include "mesh.h"

namespace p3d {

namespace {
constexpr uint64_t kMultiplier = 0x5DEECE66DULL, kAddend = 0xBULL, kMask = (1ULL << 48) - 1;
}

void JavaRandom::setSeed(int64_t seed) {
  seed_ = (uint64_t(seed) ^ kMultiplier) & kMask;  // Random.initialScramble
  haveNextNextGaussian_ = false;
}

int JavaRandom::next(int bits) {
  seed_ = (seed_ * kMultiplier + kAddend) & kMask;
  return int(int64_t(seed_ >> (48 - bits)));  // (int)(seed >>> (48 - bits)): the low 32 bits
}

float JavaRandom::nextFloat() { return float(next(24)) * 0x1.0p-24f; }

double JavaRandom::nextDouble() {
  return double((int64_t(next(26)) << 27) + int64_t(next(27))) * 0x1.0p-53;
}

double JavaRandom::nextGaussian() {
  if (haveNextNextGaussian_) {
    haveNextNextGaussian_ = false;
    return nextNextGaussian_;
  }
  double v1, v2, s;
  do {
    v1 = 2 * nextDouble() - 1;  // between -1 and 1
    v2 = 2 * nextDouble() - 1;
    s = v1 * v1 + v2 * v2;
  } while (s >= 1 || s == 0);
  // StrictMath.log and sqrt: sqrt is exact everywhere; glibc's log is correctly rounded in
  // practice, as fdlibm's is to within 1 ulp (the values are then rounded to float anyway).
  double multiplier = std::sqrt(-2 * std::log(s) / s);
  nextNextGaussian_ = v2 * multiplier;
  haveNextNextGaussian_ = true;
  return v1 * multiplier;
}

void PerlinNoise::seed(int64_t s) {
  random_.setSeed(s);
  perlin_.clear();  // PApplet.noiseSeed: perlin = null
}

float PerlinNoise::noise(float x, float y, float z) {
  constexpr int kYWrapB = 4, kYWrap = 1 << kYWrapB, kZWrapB = 8, kZWrap = 1 << kZWrapB, kSize = 4095;
  if (perlin_.empty()) {
    perlin_.resize(kSize + 1);
    for (float& v : perlin_) v = random_.nextFloat();
  }
  // noise_fsc: 0.5 * (1 - cos(i * PI)) from PGraphics's cosine table (core/mesh.h), i in 0..1;
  // perlin_TWOPI = SINCOS_LENGTH, perlin_PI = half of it.
  const int twoPi = kSinCosLength, pi = kSinCosLength / 2;
  auto fsc = [&](float i) { return 0.5f * (1.0f - cosLUT(int(i * float(pi)) % twoPi)); };

  if (x < 0) x = -x;
  if (y < 0) y = -y;
  if (z < 0) z = -z;
  // Java's (int) saturates; its int arithmetic wraps, as uint32_t does (the table index is
  // masked to 0..4095, the same bits either way).
  const int x0 = javaInt(x), y0 = javaInt(y), z0 = javaInt(z);
  uint32_t xi = uint32_t(x0), yi = uint32_t(y0), zi = uint32_t(z0);
  float xf = x - float(x0), yf = y - float(y0), zf = z - float(z0);
  float r = 0, ampl = 0.5f;
  auto at = [&](uint32_t k) { return perlin_[k & kSize]; };
  for (int i = 0; i < octaves_; i++) {
    uint32_t of = xi + (yi << kYWrapB) + (zi << kZWrapB);
    float rxf = fsc(xf), ryf = fsc(yf);
    float n1 = at(of);
    n1 += rxf * (at(of + 1) - n1);
    float n2 = at(of + kYWrap);
    n2 += rxf * (at(of + kYWrap + 1) - n2);
    n1 += ryf * (n2 - n1);
    of += kZWrap;
    n2 = at(of);
    n2 += rxf * (at(of + 1) - n2);
    float n3 = at(of + kYWrap);
    n3 += rxf * (at(of + kYWrap + 1) - n3);
    n2 += ryf * (n3 - n2);
    n1 += fsc(zf) * (n2 - n1);
    r += n1 * ampl;
    ampl *= falloff_;
    xi <<= 1, xf *= 2;
    yi <<= 1, yf *= 2;
    zi <<= 1, zf *= 2;
    if (xf >= 1.0f) xi++, xf--;
    if (yf >= 1.0f) yi++, yf--;
    if (zf >= 1.0f) zi++, zf--;
  }
  return r;
}

}  // namespace p3d
