// math.cpp - PApplet's calculation helpers.
#include <cmath>
#include <string>

#include "../core/color.h"
#include "../core/java_random.h"
#include "../core/message.h"
#include "processing.h"

float map(float value, float start1, float stop1, float start2, float stop2) {
  float out = start2 + (stop2 - start2) * ((value - start1) / (stop1 - start1));
  if (std::isnan(out) || std::isinf(out))  // PApplet.map warns only, and returns the value
    p3d::warnOnce("map:nan", "map(" + std::to_string(value) + ", " + std::to_string(start1) + ", " +
                                 std::to_string(stop1) + ", " + std::to_string(start2) + ", " +
                                 std::to_string(stop2) + ") called, which returns " + std::to_string(out));
  return out;
}

float radians(float deg) { return deg * DEG_TO_RAD; }
float degrees(float rad) { return rad * RAD_TO_DEG; }
float sq(float n) { return n * n; }
float lerp(float start, float stop, float amt) { return start + (stop - start) * amt; }
float norm(float value, float start, float stop) { return (value - start) / (stop - start); }
float mag(float a, float b) { return std::sqrt(a * a + b * b); }
float mag(float a, float b, float c) { return std::sqrt(a * a + b * b + c * c); }
float dist(float x1, float y1, float x2, float y2) { return mag(x2 - x1, y2 - y1); }
float dist(float x1, float y1, float z1, float x2, float y2, float z2) {
  return mag(x2 - x1, y2 - y1, z2 - z1);
}

int round(float n) { return p3d::javaRound(n); }

// --- random() and noise(): PApplet's, over java.util.Random (core/java_random.h) ---
// Processing seeds both generators from the clock; here they start from fixed seeds so that a
// headless run repeats (the same as randomSeed(0) and noiseSeed(0)).
namespace {
p3d::JavaRandom& rng() {
  static p3d::JavaRandom g(0);
  return g;
}
p3d::PerlinNoise& perlin() {
  static p3d::PerlinNoise n;
  return n;
}
}  // namespace

float random(float high) {
  // PApplet.random: 0 for 0 or NaN (avoiding an endless loop), and never `high` itself.
  if (high == 0 || high != high) return 0;
  float value;
  do {
    value = rng().nextFloat() * high;
  } while (value == high);
  return value;
}

float random(float low, float high) {
  if (low >= high) return low;  // also the NaN cases fall through to here or below
  float diff = high - low;
  float value;
  if (!std::isfinite(diff)) {
    p3d::warnOnce("random:range", "random(" + std::to_string(low) + ", " + std::to_string(high) +
                                      "): the range must be finite; returning " + std::to_string(low));
    return low;
  }
  do {
    value = random(diff) + low;
  } while (value == high);
  return value;
}

float randomGaussian() { return float(rng().nextGaussian()); }

void randomSeed(long seed) { rng().setSeed(int64_t(seed)); }

float noise(float x) { return noise(x, 0, 0); }
float noise(float x, float y) { return noise(x, y, 0); }
float noise(float x, float y, float z) {
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    p3d::warnOnce("noise:nan", "noise(" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                                   "): the coordinates must be finite numbers; returning 0");
    return 0;
  }
  return perlin().noise(x, y, z);
}

// Processing keeps the old values for octaves <= 0 and falloff <= 0 (silently). Each octave
// is one more pass per noise() call; past 64 the step is below any float's resolution, and a
// huge count would stall the sketch, so it stops there.
void noiseDetail(int octaves) {
  constexpr int kMaxOctaves = 64;
  if (octaves > kMaxOctaves) {
    p3d::warnOnce("noiseDetail:octaves", "noiseDetail(" + std::to_string(octaves) + "): more than " +
                                             std::to_string(kMaxOctaves) + " octaves add nothing a float can hold; using " +
                                             std::to_string(kMaxOctaves));
    octaves = kMaxOctaves;
  }
  perlin().detail(octaves);
}
void noiseDetail(int octaves, float falloff) {
  noiseDetail(octaves);
  perlin().falloff(falloff);
}
void noiseSeed(long seed) { perlin().seed(int64_t(seed)); }
