// fuzz_api.cpp - libFuzzer target: the bytes are a random sequence of Processing API calls
// (style, lights, materials, shapes, transforms, camera, projection, the chapter's shading
// extensions, frame boundaries) with adversarial arguments (0, -0, +-1e30, NaN, +-Inf,
// denormals, INT_MAX, negative ints), run against a renderer that checks every DrawCall:
//   material colours finite and in [0,1], shininess finite and >= 0, light colours finite and
//   in [0,1], light normals finite, 0 <= lights.count <= 8, a mesh with vertices; and after
//   every call the modelview and every declared light's position are finite (a call that
//   would make them NaN or infinite, even from finite arguments that overflow, is ignored
//   with a message), and a concave polygon's triangles cover exactly its area.
// abort() on a violation.
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <fuzzer/FuzzedDataProvider.h>

#include "core/context.h"
#include "core/input.h"
#include "core/message.h"
#include "core/tessellate.h"
#include "processing.h"
#include "fuzz_quiet.h"

// The runtime declares the sketch callbacks; this is not a sketch.
void draw() {}

namespace {

[[noreturn]] void violation(const char* what, const std::string& detail = "") {
  std::fprintf(stdout, "INVARIANT VIOLATED: %s %s\n", what, detail.c_str());
  std::fflush(stdout);
  std::abort();
}

bool unit(float v) { return std::isfinite(v) && v >= 0 && v <= 1; }

template <class V>
void checkUnit(const V& v, int n, const char* what) {
  for (int i = 0; i < n; i++)
    if (!unit(v[i])) violation(what, "component " + std::to_string(i) + " = " + std::to_string(v[i]));
}

// beginShape()/line()/point() geometry: colours in [0,1], weights finite and > 0, positions
// finite (a NaN vertex is dropped with a message, never drawn).
void checkImmediate(const p3d::ImmediateGeometry& g) {
  for (size_t i = 0; i < g.colors.size(); i++)
    if (!unit(g.colors[i])) violation("shape fill colour", std::to_string(g.colors[i]));
  for (size_t i = 0; i < g.ambients.size(); i++)
    if (!unit(g.ambients[i])) violation("shape ambient", std::to_string(g.ambients[i]));
  for (size_t i = 0; i < g.lineColors.size(); i++)
    if (!unit(g.lineColors[i])) violation("line colour", std::to_string(g.lineColors[i]));
  for (size_t i = 0; i < g.pointColors.size(); i++)
    if (!unit(g.pointColors[i])) violation("point colour", std::to_string(g.pointColors[i]));
  for (float w : g.lineWeights)
    if (!std::isfinite(w) || !(w > 0)) violation("line weight", std::to_string(w));
  for (float w : g.pointWeights)
    if (!std::isfinite(w) || !(w > 0)) violation("point weight", std::to_string(w));
  for (float v : g.linePositions)
    if (!std::isfinite(v)) violation("line position", std::to_string(v));
  for (float v : g.pointPositions)
    if (!std::isfinite(v)) violation("point position", std::to_string(v));
}

// Checks each DrawCall when it is drawn (the mesh references are valid only then).
class CheckingRenderer : public p3d::Renderer {
 public:
  void beginFrame(bool, glm::vec4) override {}
  void clear(glm::vec4) override {}
  void draw(const p3d::DrawCall& dc) override {
    if (dc.immediate) checkImmediate(*dc.immediate);
    else if (!dc.mesh) violation("DrawCall without a mesh");
    else if (dc.mesh->vertexCount() <= 0) violation("DrawCall mesh without vertices");
    const p3d::Material& m = dc.material;
    checkUnit(m.fill, 4, "material.fill");
    checkUnit(m.stroke, 4, "material.stroke");
    checkUnit(m.ambient, 3, "material.ambient");
    checkUnit(m.specular, 3, "material.specular");
    checkUnit(m.emissive, 3, "material.emissive");
    if (!std::isfinite(m.shininess) || m.shininess < 0)
      violation("material.shininess", std::to_string(m.shininess));
    const p3d::LightSet& ls = dc.lights;
    if (ls.count < 0 || ls.count > p3d::kMaxLights) violation("lights.count", std::to_string(ls.count));
    for (int i = 0; i < ls.count; i++) {
      const p3d::Light& l = ls.light[i];
      checkUnit(l.ambient, 3, "light.ambient");
      checkUnit(l.diffuse, 3, "light.diffuse");
      checkUnit(l.specular, 3, "light.specular");
      for (int k = 0; k < 3; k++)
        if (!std::isfinite(l.normal[k])) violation("light.normal", std::to_string(l.normal[k]));
    }
  }
  void drawGlyphs(const p3d::GlyphBatch& b) override {
    if (!b.atlas || b.vertices.empty() || b.vertices.size() % 30) violation("GlyphBatch without glyphs");
    for (float v : b.vertices)
      if (!std::isfinite(v)) violation("GlyphBatch vertex", std::to_string(v));
    checkUnit(b.color, 4, "text colour");
  }
  bool readPixels(p3d::Image& out) override {
    out.width = out.height = 1;
    out.rgba = {0, 0, 0, 255};
    return true;
  }
  void endFrame() override {}
  int samples() const override { return 1; }
  std::string description() const override { return "fuzz-checking"; }
};

const float kFloats[] = {
    0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 255.0f, 256.0f, -255.0f, 1e30f, -1e30f, FLT_MAX, -FLT_MAX,
    NAN, -NAN, INFINITY, -INFINITY, FLT_MIN, 1e-45f /* denormal */, -1e-45f, 1e-40f, 1e-7f,
    PI, -PI, HALF_PI, TWO_PI, 100.0f, 400.0f, 1e6f, -1e6f, 16777217.0f,
};
const int kInts[] = {0, 1, 2, 3, -1, -2, -100, 4, 5, 6, 7, 30, 100, 720, 721, 1000,
                     INT_MAX, INT_MIN, INT_MAX - 1, INT_MIN + 1};

struct Args {
  FuzzedDataProvider& fdp;
  float f() {
    switch (fdp.ConsumeIntegralInRange<int>(0, 3)) {
      case 0:
        return kFloats[fdp.ConsumeIntegralInRange<size_t>(0, sizeof kFloats / sizeof *kFloats - 1)];
      case 1: {  // any bit pattern
        uint32_t bits = fdp.ConsumeIntegral<uint32_t>();
        float v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 2:
        return fdp.ConsumeFloatingPointInRange<float>(-1000.0f, 1000.0f);
      default:
        return float(fdp.ConsumeIntegralInRange<int>(-10, 300));
    }
  }
  int i() {
    if (fdp.ConsumeBool()) return kInts[fdp.ConsumeIntegralInRange<size_t>(0, sizeof kInts / sizeof *kInts - 1)];
    return fdp.ConsumeIntegral<int>();
  }
  // Sphere detail: -5..100 most of the time, an adversarial int now and then (clamped to 720
  // by the runtime: a 720x720 sphere is about 1M vertices, fine but slow).
  int detail() {
    if (fdp.ConsumeIntegralInRange<int>(0, 63) == 0) return kInts[fdp.ConsumeIntegralInRange<size_t>(0, sizeof kInts / sizeof *kInts - 1)];
    return fdp.ConsumeIntegralInRange<int>(-5, 100);
  }
};

// Resets the global sketch onto a fresh CheckingRenderer (as the unit tests' freshSketch()).
void freshSketch(int w, int h) {
  p3d::resetWarnings();
  p3d::resetInput();
  p3d::ctx().reset();
  p3d::ctx().openSurface = [](int, int, int) { return std::unique_ptr<p3d::Renderer>(new CheckingRenderer); };
  size(w, h, P3D);
  p3d::ctx().beginFrame();
}

// After every call: what a later call would be poisoned by stays finite.
void checkState() {
  const p3d::State& s = p3d::ctx().state;
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++)
      if (!std::isfinite(s.modelview[c][r])) violation("modelview", std::to_string(s.modelview[c][r]));
  for (int i = 0; i < s.lights.count; i++)
    for (int k = 0; k < 4; k++)
      if (!std::isfinite(s.lights.light[i].position[k])) violation("light position", std::to_string(i));
}

// A star of `points` points (radii r and r * inner), drawn as one concave POLYGON; its
// triangulation must cover the star's area, points * R * r sin(pi / points) (2 * points
// triangles from the centre), as the fan past 4,096 vertices did not.
void starPolygon(int points, float radius, float inner) {
  std::vector<glm::vec3> p;
  beginShape();
  for (int i = 0; i < 2 * points; i++) {
    float a = i * PI / points, r = i % 2 ? radius * inner : radius;
    p.push_back({r * std::cos(a), r * std::sin(a), 0});
    vertex(p.back().x, p.back().y);
  }
  endShape(CLOSE);
  if (!(radius >= 1 && radius <= 1e6f && inner >= 0.05f && inner <= 0.95f)) return;
  double sum = 0;
  std::vector<uint32_t> t = p3d::triangulatePolygon(p);
  for (size_t i = 0; i + 2 < t.size(); i += 3) {
    const glm::dvec3 a(p[t[i]]), b(p[t[i + 1]]), c(p[t[i + 2]]);
    sum += std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) / 2;
  }
  const double R = radius, expected = points * R * (R * double(inner)) * std::sin(M_PI / points);
  if (std::fabs(sum - expected) > 1e-3 * expected)
    violation("star triangulation area", std::to_string(sum) + " for " + std::to_string(expected));
}

constexpr int kMaxCalls = 1000;
constexpr int kMaxBigPolygons = 2;  // star polygons of up to 12,000 vertices per input
constexpr int kMaxBigSpheres = 1;  // draws at a detail above 200 per input (slow, not wrong)

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  p3dFuzzQuietStderr(argc, argv);  // see fuzz_quiet.h
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t len) {
  FuzzedDataProvider fdp(data, len);
  Args a{fdp};
  int w = 400, h = 300;
  if (fdp.ConsumeBool()) {
    w = a.i();
    h = a.i();
  }
  freshSketch(w, h);
  int bigSpheres = 0, bigPolygons = 0;
  for (int n = 0; n < kMaxCalls && fdp.remaining_bytes() > 0; n++) {
    // 0..63 are the original operations (the seed corpus was written for them; one byte
    // each, so they keep their meaning); 64..79 were added with shapes, text and
    // sphereDetailAuto(), 80 with the star polygons past 4,096 vertices. 63 stays the
    // default case.
    switch (fdp.ConsumeIntegralInRange<int>(0, 80)) {
      case 0: size(a.i(), a.i(), P3D); break;
      case 1: background(a.f()); break;
      case 2: background(a.f(), a.f(), a.f(), a.f()); break;
      case 3: fill(a.f()); break;
      case 4: fill(a.f(), a.f()); break;
      case 5: fill(a.f(), a.f(), a.f()); break;
      case 6: fill(a.f(), a.f(), a.f(), a.f()); break;
      case 7: stroke(a.f()); break;
      case 8: stroke(a.f(), a.f(), a.f(), a.f()); break;
      case 9: noFill(); break;
      case 10: noStroke(); break;
      case 11: lights(); break;
      case 12: noLights(); break;
      case 13: ambientLight(a.f(), a.f(), a.f()); break;
      case 14: ambientLight(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 15: directionalLight(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 16: pointLight(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 17: spotLight(a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 18: lightFalloff(a.f(), a.f(), a.f()); break;
      case 19: lightSpecular(a.f()); break;
      case 20: lightSpecular(a.f(), a.f(), a.f()); break;
      case 21: ambient(a.f()); break;
      case 22: ambient(a.f(), a.f(), a.f()); break;
      case 23: specular(a.f()); break;
      case 24: specular(a.f(), a.f(), a.f()); break;
      case 25: emissive(a.f()); break;
      case 26: emissive(a.f(), a.f(), a.f()); break;
      case 27: shininess(a.f()); break;
      case 28:
      case 29: {
        auto& s = p3d::ctx().state;
        if (long(s.sphereU) * s.sphereV > 200 * 200 && ++bigSpheres > kMaxBigSpheres) break;
        sphere(a.f());
        break;
      }
      case 30: sphereDetail(a.detail()); break;
      case 31: sphereDetail(a.detail(), a.detail()); break;
      case 32: box(a.f()); break;
      case 33: box(a.f(), a.f(), a.f()); break;
      case 34: translate(a.f(), a.f(), a.f()); break;
      case 35: translate(a.f(), a.f()); break;
      case 36: rotateX(a.f()); break;
      case 37: rotateY(a.f()); break;
      case 38: rotateZ(a.f()); break;
      case 39: rotate(a.f()); break;
      case 40: rotate(a.f(), a.f(), a.f(), a.f()); break;
      case 41: scale(a.f()); break;
      case 42: scale(a.f(), a.f(), a.f()); break;
      case 43: pushMatrix(); break;
      case 44: popMatrix(); break;
      case 45: resetMatrix(); break;
      case 46: camera(); break;
      case 47: camera(a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 48: perspective(); break;
      case 49: perspective(a.f(), a.f(), a.f(), a.f()); break;
      case 50: ortho(); break;
      case 51: ortho(a.f(), a.f(), a.f(), a.f()); break;
      case 52: ortho(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 53: specularModel(a.i()); break;
      case 54: specularModel(fdp.ConsumeIntegralInRange<int>(-1, 6)); break;
      case 55: shadingMethod(fdp.ConsumeBool() ? a.i() : fdp.ConsumeIntegralInRange<int>(-1, 3)); break;
      case 56: roughness(a.f()); break;
      case 57: refractiveIndex(a.f()); break;
      case 58: refractiveIndex(a.f(), a.f()); break;
      case 59: refractiveIndex(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 60: metal(fdp.ConsumeBool() ? a.i() : fdp.ConsumeIntegralInRange<int>(-1, 5)); break;
      case 61:
      case 62:  // frame boundary: Processing's endDraw, then the next frame's beginDraw
        p3d::ctx().endFrame();
        p3d::ctx().beginFrame();
        break;
      case 64: beginShape(fdp.ConsumeBool() ? a.i() : fdp.ConsumeIntegralInRange<int>(-1, 21)); break;
      case 65: vertex(a.f(), a.f()); break;
      case 66: vertex(a.f(), a.f(), a.f()); break;
      case 67: normal(a.f(), a.f(), a.f()); break;
      case 68: endShape(); break;
      case 69: endShape(fdp.ConsumeBool() ? CLOSE : a.i()); break;
      case 70: line(a.f(), a.f(), a.f(), a.f()); break;
      case 71: line(a.f(), a.f(), a.f(), a.f(), a.f(), a.f()); break;
      case 72: if (fdp.ConsumeBool()) point(a.f(), a.f()); else point(a.f(), a.f(), a.f()); break;
      case 73: strokeWeight(a.f()); break;
      case 74: {
        float m[16];
        for (float& v : m) v = a.f();
        applyMatrix(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9], m[10], m[11], m[12], m[13], m[14], m[15]);
        break;
      }
      case 75: if (fdp.ConsumeBool()) pushStyle(); else popStyle(); break;
      case 76: strokeCap(fdp.ConsumeBool() ? a.i() : fdp.ConsumeIntegralInRange<int>(0, 5)); break;
      case 77: textSize(a.f()); break;
      case 78: text(fdp.ConsumeBool() ? std::string("Ag\n1") : std::string(), a.f(), a.f(), a.f()); break;
      case 79: if (fdp.ConsumeBool()) sphereDetailAuto(); else sphereDetailAuto(a.f()); break;
      case 80: {  // a star polygon, now and then past 4,096 vertices
        int points = fdp.ConsumeIntegralInRange<int>(2, 64);
        if (fdp.ConsumeBool() && ++bigPolygons <= kMaxBigPolygons) points = fdp.ConsumeIntegralInRange<int>(2000, 6000);
        float radius = fdp.ConsumeBool() ? a.f() : fdp.ConsumeFloatingPointInRange<float>(1, 200);
        starPolygon(points, radius, fdp.ConsumeFloatingPointInRange<float>(0.05f, 0.95f));
        break;
      }
      default: {  // a lit sphere and box with whatever state the sequence left
        sphere(50);
        box(20);
        break;
      }
    }
    checkState();
  }
  p3d::ctx().endFrame();
  return 0;
}
