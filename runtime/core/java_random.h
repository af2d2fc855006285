// java_random.h - java.util.Random and Processing's Perlin noise, bit for bit.
//
// random() and noise() must give Processing's numbers after randomSeed()/noiseSeed(), so both
// are re-derived from their specifications: java.util.Random's linear congruential generator
// (its algorithm is part of the Java API specification: seed 48 bits, multiplier 0x5DEECE66D,
// addend 0xB) and PApplet.noise() (the farbrausch Perlin noise with PGraphics's cosine
// table), in float arithmetic in Java's order. GL-free; tests/unit checks them against
// values printed by a real Java run.
#pragma once
#include <cstdint>
#include <vector>

namespace p3d {

class JavaRandom {
 public:
  explicit JavaRandom(int64_t seed = 0) { setSeed(seed); }
  void setSeed(int64_t seed);
  int next(int bits);
  float nextFloat();    // next(24) / 2^24
  double nextDouble();  // ((next(26) << 27) + next(27)) / 2^53
  double nextGaussian();  // the polar method, a pair at a time (Knuth 3.4.1 C)

 private:
  uint64_t seed_ = 0;
  bool haveNextNextGaussian_ = false;
  double nextNextGaussian_ = 0;
};

// PApplet's noise() state: the table of 4096 + 1 random floats (made from the seed on first
// use), the octaves and the falloff.
class PerlinNoise {
 public:
  float noise(float x, float y, float z);
  void detail(int octaves) { if (octaves > 0) octaves_ = octaves; }
  void falloff(float f) { if (f > 0) falloff_ = f; }
  void seed(int64_t s);  // and forget the table (made again from the new seed)
  int octaves() const { return octaves_; }

 private:
  JavaRandom random_{0};
  std::vector<float> perlin_;
  int octaves_ = 4;
  float falloff_ = 0.5f;
};

}  // namespace p3d
