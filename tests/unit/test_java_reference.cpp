// test_java_reference.cpp - random(), noise(), colours, strings, PVector and curves against the
// values Processing 4's own classes printed (java_reference_values.h says how they were made).
// Exact float equality throughout: the port promises Processing's bits, not approximations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/color.h"
#include "core/shapes2d.h"
#include "java_reference_values.h"
#include "processing.h"
#include "recording_renderer.h"

using namespace jref;

namespace {

// A hex float for failure messages.
std::string hx(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%a", double(v));
  return b;
}

}  // namespace

TEST(JavaRandom, SeedAndSequenceAsProcessing) {
  p3d::fake::freshSketch();
  randomSeed(42);
  EXPECT_EQ(random(1), 0.7275637f);  // the issue's own example
  randomSeed(42);
  for (float want : kSeed42Random1) EXPECT_EQ(random(1), want) << hx(want);
  for (float want : kSeed42ThenRange10to20) EXPECT_EQ(random(10, 20), want) << hx(want);
  for (float want : kSeed42ThenGaussian) EXPECT_EQ(randomGaussian(), want) << hx(want);
  randomSeed(0);
  for (float want : kSeed0Random100) EXPECT_EQ(random(100), want) << hx(want);
  randomSeed(-7);
  for (float want : kSeedMinus7RandomM5to5) EXPECT_EQ(random(-5, 5), want) << hx(want);
}

TEST(JavaRandom, EdgeCasesAsPApplet) {
  p3d::fake::freshSketch();
  EXPECT_EQ(random(0), 0.0f);     // no endless loop
  EXPECT_EQ(random(NAN), 0.0f);
  EXPECT_EQ(random(5, 5), 5.0f);  // an empty range gives low
  EXPECT_EQ(random(7, 2), 7.0f);
  for (int i = 0; i < 1000; i++) {
    float r = random(-3, 3);
    ASSERT_GE(r, -3.0f);
    ASSERT_LT(r, 3.0f);
  }
  EXPECT_EQ(random(-INFINITY, 0), -INFINITY);  // with one message, no hang
  EXPECT_EQ(p3d::warnCount("random:range"), 1);
}

TEST(PerlinNoise, ValuesAsProcessingAfterNoiseSeed) {
  p3d::fake::freshSketch();
  noiseSeed(42);
  noiseDetail(4, 0.5f);
  for (int i = 0; i < 7; i++)
    EXPECT_EQ(noise(kNoisePoints[i][0], kNoisePoints[i][1], kNoisePoints[i][2]), kNoiseSeed42[i]) << i;
  noiseDetail(8, 0.65f);
  for (int i = 0; i < 7; i++)
    EXPECT_EQ(noise(kNoisePoints[i][0], kNoisePoints[i][1], kNoisePoints[i][2]), kNoiseSeed42Detail8[i]) << i;
  noiseDetail(4, 0.5f);
  noiseSeed(0);
  for (int i = 0; i < 6; i++) EXPECT_EQ(noise(float(i) * 0.37f), kNoiseSeed0OneD[i]) << i;
  // noiseDetail(0) and falloff <= 0 keep the old values, as in Processing
  noiseDetail(0, -1);
  EXPECT_EQ(noise(0.37f), kNoiseSeed0OneD[1]);
  // bad input: one message, 0, the sketch goes on
  EXPECT_EQ(noise(NAN, 1, 2), 0.0f);
  EXPECT_EQ(noise(1, INFINITY), 0.0f);
  EXPECT_EQ(p3d::warnCount("noise:nan"), 2);
  noiseDetail(1 << 30);  // would stall every call
  EXPECT_EQ(p3d::warnCount("noiseDetail:octaves"), 1);
  EXPECT_TRUE(std::isfinite(noise(3.5f, 2.25f)));
}

TEST(ProcessingColor, ColorFunctionInEveryModeAsPGraphics) {
  p3d::fake::freshSketch();
  for (const ColorCase& k : kColorCases) {
    const auto& m = k.mode;
    colorMode(m.mode, m.x, m.y, m.z, m.a);
    SCOPED_TRACE("colorMode(" + std::to_string(m.mode) + ", " + std::to_string(m.x) + ", " + std::to_string(m.y) +
                 ", " + std::to_string(m.z) + ", " + std::to_string(m.a) + ")");
    for (int i = 0; i < 10; i++) {
      EXPECT_EQ(uint32_t(color(int(kColorInts[i]))), k.ofInt[i]) << "color(" << kColorInts[i] << ")";
      EXPECT_EQ(uint32_t(color(GrayOrColor(kColorInts[i]), m.a * 0.25f)), k.ofIntQuarterAlpha[i]) << i;
    }
    for (int i = 0; i < 9; i++) EXPECT_EQ(uint32_t(color(kColorFloats[i])), k.ofFloat[i]) << kColorFloats[i];
    for (int i = 0; i < 11; i++) {
      const float* t = kColorTriples[i];
      EXPECT_EQ(uint32_t(color(t[0], t[1], t[2])), k.ofTriple[i]) << i;
      EXPECT_EQ(uint32_t(color(t[0], t[1], t[2], m.a * 0.5f)), k.ofTripleHalfAlpha[i]) << i;
    }
    for (int i = 0; i < 6; i++) {
      const color c = kColorProbes[i];
      const HsbProbe& p = k.probe[i];
      EXPECT_EQ(red(c), p.red) << i;
      EXPECT_EQ(green(c), p.green) << i;
      EXPECT_EQ(blue(c), p.blue) << i;
      EXPECT_EQ(alpha(c), p.alpha) << i;
      EXPECT_EQ(hue(c), p.hue) << i;
      EXPECT_EQ(saturation(c), p.saturation) << i;
      EXPECT_EQ(brightness(c), p.brightness) << i;
    }
    for (int i = 0; i < 7; i++) {
      EXPECT_EQ(uint32_t(lerpColor(0xFF336699u, 0x80FF0000u, kLerpAmounts[i])), k.lerp[i]) << i;
      EXPECT_EQ(uint32_t(lerpColor(0xFF00FF00u, 0xFF0000FFu, kLerpAmounts[i])), k.lerp[7 + i]) << i;
    }
  }
}

TEST(ProcessingColor, HexLiteralsAndGreyLevelsByColorCalcsRule) {
  p3d::fake::freshSketch();
  // A hex literal is unsigned in C++ and a negative int in Java: the same 32 bits either way.
  EXPECT_EQ(uint32_t(color(0xFF00FF00)), 0xFF00FF00u);
  color c = 0xFF336699;  // copy-initialised: the bits as they are, like Java's int
  EXPECT_EQ(c.value, 0xFF336699u);
  color raw = 100u;        // as `color raw = 100;` in Java: the int 100, a transparent blue
  EXPECT_EQ(raw.value, 100u);
  EXPECT_EQ(uint32_t(color(100)), 0xFF646464u);  // color(100): the grey level
  // GrayOrColor: floats are grey levels, whole numbers follow the rule
  colorMode(RGB, 1);
  EXPECT_EQ(uint32_t(color(1)), 0xFFFFFFFFu);    // 1 <= max: grey 1 (white)
  EXPECT_EQ(uint32_t(color(2)), 0x00000002u);    // above max, no alpha: a packed colour
  EXPECT_EQ(uint32_t(color(0.5)), 0xFF7F7F7Fu);  // a double is a grey level too
}

TEST(JavaStrings, StrAsJavasToString) {
  // JDK 17 prints a few values with more digits than needed (JDK-4511638, fixed in JDK 19);
  // str() prints what JDK 19 and later print (checked with Temurin 25's Float/Double.toString).
  for (const StrFloat& s : kStrFloat) {
    if (s.v == 0x1.0p-126f) {  // Float.MIN_NORMAL: JDK 17 "1.17549435E-38"
      EXPECT_EQ(str(s.v), "1.1754944E-38");
      continue;
    }
    EXPECT_EQ(str(s.v), s.text) << hx(s.v);
  }
  for (const StrDouble& s : kStrDouble) {
    if (s.v == 2e23) {  // JDK 17 "1.9999999999999998E23"
      EXPECT_EQ(str(s.v), "2.0E23");
      continue;
    }
    EXPECT_EQ(str(s.v), s.text) << s.text;
  }
  EXPECT_EQ(str(true), "true");
  EXPECT_EQ(str(-12), "-12");
  EXPECT_EQ(str(color(0xFF000000)), "-16777216");  // a color prints as Java's int
  EXPECT_EQ(str(NAN), "NaN");
  EXPECT_EQ(str(-INFINITY), "-Infinity");
}

TEST(JavaStrings, NfNfsNfpNfcAsPApplet) {
  for (const NfFloat& k : kNfFloat) {
    EXPECT_EQ(nf(k.v, k.left, k.right), k.nf) << hx(k.v) << " " << k.left << " " << k.right;
    EXPECT_EQ(nfs(k.v, k.left, k.right), k.nfs) << hx(k.v);
    EXPECT_EQ(nfp(k.v, k.left, k.right), k.nfp) << hx(k.v);
  }
  for (const NfcFloat& k : kNfcFloat) EXPECT_EQ(nfc(k.v, k.right), k.nfc) << hx(k.v) << " " << k.right;
  for (const NfInt& k : kNfInt) {
    EXPECT_EQ(nf(k.v, k.digits), k.nf) << k.v << " " << k.digits;
    EXPECT_EQ(nfs(k.v, k.digits), k.nfs) << k.v;
    EXPECT_EQ(nfp(k.v, k.digits), k.nfp) << k.v;
  }
  for (const NfcInt& k : kNfcInt) EXPECT_EQ(nfc(k.v), k.nfc) << k.v;
  for (const StrFloat& k : kNf1) EXPECT_EQ(nf(k.v), k.text) << hx(k.v);
  for (const RoundCase& k : kRound) EXPECT_EQ(round(k.v), k.rounded) << hx(k.v);
}

TEST(ProcessingPVector, MethodsAsPVectorJava) {
  p3d::fake::freshSketch();
  const PVector v1(3, 4, 12), v2(-1.5f, 2, 0.25f);
  EXPECT_EQ(v1.mag(), 0x1.ap3f);
  EXPECT_EQ(v1.magSq(), 0x1.52p7f);
  EXPECT_EQ(v1.dist(v2), 0x1.97afa8p3f);
  EXPECT_EQ(PVector::dist(v1, v2), 0x1.97afa8p3f);
  EXPECT_EQ(v1.dot(v2), 0x1.ap2f);
  auto same = [](const PVector& v, float x, float y, float z) { return v.x == x && v.y == y && v.z == z; };
  EXPECT_TRUE(same(v1.cross(v2), -0x1.7p4f, -0x1.2cp4f, 0x1.8p3f));
  EXPECT_TRUE(same(v1.copy().normalize(), 0x1.d89d8ap-3f, 0x1.3b13b2p-2f, 0x1.d89d8ap-1f));
  EXPECT_TRUE(same(v1.copy().limit(5), 0x1.276276p0f, 0x1.89d89ep0f, 0x1.276276p2f));
  EXPECT_TRUE(same(v2.copy().setMag(10), -0x1.7e1824p2f, 0x1.fd7586p2f, 0x1.fd7586p-1f));
  EXPECT_EQ(v2.heading(), 0x1.1b6e1ap1f);
  EXPECT_EQ(PVector::angleBetween(v1, v2), 0x1.5ed5e6p0f);
  EXPECT_EQ(PVector::angleBetween(v1, v1), 0.0f);
  EXPECT_EQ(PVector::angleBetween(v1, PVector::mult(v1, -1)), 0x1.921fb6p1f);
  EXPECT_EQ(PVector::angleBetween(PVector(), v1), 0.0f);  // a zero vector: 0, not NaN
  EXPECT_TRUE(same(v2.copy().rotate(1.25f), -0x1.2f7b62p1f, -0x1.95ee1ap-1f, 0x1.0p-2f));
  EXPECT_TRUE(same(PVector::lerp(v1, v2, 0.3f), 0x1.a66666p0f, 0x1.b33334p1f, 0x1.0f3334p3f));
  EXPECT_TRUE(same(PVector::fromAngle(2.0f), -0x1.aa2266p-2f, 0x1.d18f6ep-1f, 0));
  EXPECT_TRUE(same(v2.copy().setHeading(-0.75f), 0x1.d69dcep0f, -0x1.b66cb4p0f, 0x1.0p-2f));
  EXPECT_TRUE(same(PVector::div(v1, 3), 1, 0x1.555556p0f, 4));
  EXPECT_EQ(v2.toString(), "[ -1.5, 2.0, 0.25 ]");
  // random2D/3D draw from random(), as PVector.random2D(this) does
  randomSeed(42);
  EXPECT_TRUE(same(PVector::random2D(), -0x1.1fc13p-3f, -0x1.faebc2p-1f, 0));
  EXPECT_TRUE(same(PVector::random3D(), 0x1.c08f4ap-1f, 0x1.40da4ep-2f, 0x1.773dd8p-2f));
  // the in-place forms return the vector, so chains work as in Java
  PVector a(1, 2, 3);
  a.add(1, 1, 1).mult(2).sub(PVector(1, 1, 1));
  EXPECT_TRUE(same(a, 3, 5, 7));
  a.add(10, 20);  // the 2D forms leave z alone
  EXPECT_TRUE(same(a, 13, 25, 7));
  a.set(1, 2);  // ... but set(x, y) zeroes it
  EXPECT_TRUE(same(a, 1, 2, 0));
  PVector zero;
  EXPECT_TRUE(same(zero.normalize(), 0, 0, 0));  // no NaN
}

TEST(ProcessingCurves, PointsTangentsAndExpansionAsPGraphics) {
  p3d::fake::freshSketch();
  const float ts[] = {0, 0.25f, 0.5f, 0.9f, 1};
  for (int i = 0; i < 5; i++) {
    EXPECT_EQ(bezierPoint(10, 80, 30, 95, ts[i]), kCurvePoints[i][0]) << i;
    EXPECT_EQ(bezierTangent(10, 80, 30, 95, ts[i]), kCurvePoints[i][1]) << i;
    EXPECT_EQ(curvePoint(5, 10, 80, 30, ts[i]), kCurvePoints[i][2]) << i;
    EXPECT_EQ(curveTangent(5, 10, 80, 30, ts[i]), kCurvePoints[i][3]) << i;
  }
  curveTightness(0.5f);
  EXPECT_EQ(curvePoint(5, 10, 80, 30, 0.25f), kCurveTight05[0]);
  EXPECT_EQ(curvePoint(5, 10, 80, 30, 0.75f), kCurveTight05[1]);

  // The polylines: bezierVertex with detail 20 (the start vertex, then 20 points, the last one
  // off by the forward differences' rounding, as in Processing), quadraticVertex with 7.
  auto check = [](const std::vector<p3d::CurvePoint>& got, const float (*want)[2], size_t n, const char* what) {
    ASSERT_EQ(got.size(), n) << what;
    for (size_t i = 0; i < n; i++) {
      EXPECT_EQ(got[i].position.x, want[i][0]) << what << " " << i;
      EXPECT_EQ(got[i].position.y, want[i][1]) << what << " " << i;
    }
  };
  check(p3d::expandCurves({{30, 20, 0}, {80, 0, 0}, {80, 75, 0}, {30, 75, 0}}, {0, p3d::kBezierVertex, 0, 0}, 20, 20, 0),
        kBezier20, 21, "bezier");
  check(p3d::expandCurves({{10, 10, 0}, {50, 0, 0}, {60, 40, 0}}, {0, p3d::kQuadraticVertex, 0}, 7, 20, 0), kQuadratic7, 8,
        "quadratic");
  // curveVertex: PGraphics (recorded) starts each segment with its exact start point; P3D's
  // tessellator starts the curve once at its second point and then adds curveDetail points per
  // segment. So P3D's polyline is the recording without the second segment's start (index 6).
  std::vector<glm::vec3> cv = {{84, 91, 0}, {68, 19, 0}, {21, 17, 0}, {32, 100, 0}, {40, 60, 0}};
  std::vector<int> codes(5, p3d::kCurveVertex);
  auto got = p3d::expandCurves(cv, codes, 20, 5, 0);
  float want[11][2];
  for (int i = 0, j = 0; i < 12; i++)
    if (i != 6) want[j][0] = kCurve5Recorded[i][0], want[j][1] = kCurve5Recorded[i][1], j++;
  check(got, want, 11, "curve");
}
