// math.cpp - PApplet's calculation helpers.
#include <cmath>
#include <random>
#include <string>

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

namespace {
std::mt19937& rng() {
  static std::mt19937 g(0x5eed);  // fixed seed: headless runs are reproducible
  return g;
}
}  // namespace

float random(float high) { return random(0, high); }
float random(float low, float high) {
  if (low >= high) return low;  // PApplet.random returns low for an empty range
  std::uniform_real_distribution<float> u(low, high);
  float v = u(rng());
  return v < high ? v : low;
}
void randomSeed(long seed) { rng().seed(uint32_t(seed)); }
