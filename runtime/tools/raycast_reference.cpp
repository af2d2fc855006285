// raycast_reference.cpp - see raycast_reference.h. The camera and the lighting are Processing 4's
// P3D (PGraphicsOpenGL and its LightVert.glsl, processing/processing4).
#include "raycast_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "shading/brdf.h"

namespace p3d::raycast {

namespace {

Vec3 add(Vec3 a, Vec3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(Vec3 a, Vec3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 mul(Vec3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 mul(Vec3 a, Vec3 b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
double dot(Vec3 a, Vec3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(Vec3 a) { return std::sqrt(dot(a, a)); }
// A zero vector stays zero (a light at the shaded point adds nothing, as safeNormalize).
Vec3 safeNormalize(Vec3 a) {
  const double l = length(a);
  return l > 0 ? mul(a, 1 / l) : Vec3{0, 0, 0};
}
bool anyPositive(Vec3 c) { return c[0] > 0 || c[1] > 0 || c[2] > 0; }
glm::dvec3 g(Vec3 a) { return {a[0], a[1], a[2]}; }
Vec3 bytes(Vec3 c) { return {colorByte(c[0]) / 255.0, colorByte(c[1]) / 255.0, colorByte(c[2]) / 255.0}; }
// Light colours are floats x / 255 clamped to [0, 1], not quantised (section 2).
Vec3 lightColor(Vec3 c) {
  Vec3 out;
  for (int k = 0; k < 3; k++) out[k] = std::min(std::max(c[k], 0.0), 255.0) / 255;
  return out;
}

// The default camera is a pure translation by (-w/2, -h/2, -eyeZ): eye space has x right,
// y down and z toward the viewer; directions are unchanged by it.
Vec3 toEye(const SceneSpec& s, Vec3 world) {
  return {world[0] - s.width / 2.0, world[1] - s.height / 2.0, world[2] - eyeZ(s.height)};
}

// The specular term of one light before its colour, falloff, spot factor and k_s (per
// channel), with the conventions of processing.h: PROCESSING_SPECULAR has no N.L mask, the
// chapter's models are 0 where N.L <= 0, V = -P/|P|.
Vec3 specularTerm(const SphereSpec& m, Vec3 L, Vec3 P, Vec3 N) {
  namespace brdf = p3d::brdf;
  const Vec3 V = mul(safeNormalize(P), -1);
  auto gray = [](double x) { return Vec3{x, x, x}; };
  if (m.model == kProcessing) {
    const Vec3 H = safeNormalize(add(L, V));  // L = -V: no half vector, no highlight
    const double nh = std::max(0.0, dot(N, H));
    return gray(nh > 0 ? std::pow(nh, m.shininess) : (m.shininess == 0 ? 1.0 : 0.0));
  }
  const glm::dvec3 gN = g(N), gL = g(L), gV = g(V);
  const double NdotL = dot(N, L);
  if (!(NdotL > 0)) return gray(0);
  if (m.model == kPhong) return gray(brdf::phong(glm::dot(brdf::reflect(gL, gN), gV), m.shininess));
  glm::dvec3 H;
  if (!brdf::halfVector(gL, gV, H)) return gray(0);
  const double NdotH = glm::dot(gN, H);
  if (m.model == kBlinn) return gray(brdf::blinnPhong(NdotH, m.shininess));
  if (m.model == kBlinnGaussian) return gray(brdf::gaussian(NdotH, m.roughness));
  if (m.model == kBlinnTrowbridgeReitz) return gray(brdf::trowbridgeReitz(NdotH, m.roughness));
  // COOK_TORRANCE: pi (N.L) rho_s, rho_s = brdf::cookTorrance = (F/pi) D G / ((N.L)(N.V)):
  // in the units of Processing's diffuse k_d I (N.L) (docs/shading/cook-torrance.md).
  Vec3 out{0, 0, 0};
  for (int c = 0; c < 3; c++)
    out[c] = brdf::kPi<double> * NdotL * brdf::cookTorrance(gN, gL, gV, m.roughness, m.iorN[c], m.iorK[c]);
  return out;
}

}  // namespace

int colorByte(double v) {
  float f = float(v);
  if (!(f >= 0)) f = 0;  // NaN too
  if (f > 255) f = 255;
  const float x = f / 255.0f;
  return int(x * 255.0f);  // truncation toward zero (colorCalc, then (int)(255 * x))
}

double eyeZ(int height) { return (height / 2.0) / std::tan(M_PI / 6); }

Vec3 rayDirection(int width, int height, double sx, double sy) {
  // Projection: ndcX = (2 eyeZ / w) x / -z, ndcY = -(2 eyeZ / h) y / -z (the y flip), and the
  // viewport sx = (ndcX + 1) w / 2, sy = (1 - ndcY) h / 2 (rows read back top-down).
  const double ez = eyeZ(height);
  const double ndcX = 2 * sx / width - 1, ndcY = 1 - 2 * sy / height;
  return {ndcX * width / (2 * ez), -ndcY * height / (2 * ez), -1};
}

Vec3 shade(const SceneSpec& scene, const SphereSpec& m, const Vec3& P, const Vec3& N) {
  Vec3 amb{0, 0, 0}, diff{0, 0, 0}, spec{0, 0, 0};
  for (const LightSpec& li : scene.lights) {
    const Vec3 color = lightColor(li.color);
    Vec3 L{0, 0, 0};
    double falloff = 1, spot = 1;
    if (li.kind == LightSpec::Directional) {
      L = mul(safeNormalize(li.xyz), -1);  // toward the light: -d (w = 0, no falloff)
    } else {
      const Vec3 toLight = sub(toEye(scene, li.xyz), P);
      const double r = length(toLight);
      L = safeNormalize(toLight);
      const double denom = li.falloff[0] + li.falloff[1] * r + li.falloff[2] * r * r;
      falloff = denom > 0 ? 1 / denom : 0;  // lightFalloff refuses (0, 0, 0) upstream
      if (li.kind == LightSpec::Spot && li.spotConcentration > 0) {
        // Hard cone: 0 outside cos(angle) (clamped to >= 0), cos^concentration inside.
        const double minCos = std::max(0.0, std::cos(li.spotAngle));
        const double c = dot(mul(safeNormalize(li.spotDirection), -1), L);
        spot = c <= minCos ? 0 : std::pow(c, li.spotConcentration);
      }
    }
    // Ambient lights give only ambient light; the others diffuse and specular (section 2).
    if (li.kind == LightSpec::Ambient) {
      amb = add(amb, mul(color, falloff));  // no normal, no spot factor
      continue;
    }
    diff = add(diff, mul(color, falloff * spot * std::max(0.0, dot(N, L))));
    const Vec3 ls = lightColor(li.specular);
    if (anyPositive(ls)) spec = add(spec, mul(mul(ls, specularTerm(m, L, P, N)), falloff * spot));
  }
  // Amb k_a + D k_d + S k_s + k_e, the material colours as Processing's bytes / 255.
  Vec3 c = mul(amb, bytes(m.ambient));
  c = add(c, mul(diff, bytes(m.fill)));
  c = add(c, mul(spec, bytes(m.specular)));
  return add(c, bytes(m.emissive));
}

double projectedRadius(const SceneSpec& scene, const SphereSpec& sphere) {
  const double D = length(toEye(scene, sphere.centre)), r = std::abs(sphere.radius);
  if (!(D > r)) return std::numeric_limits<double>::infinity();  // the eye is inside
  return eyeZ(scene.height) * r / std::sqrt(D * D - r * r);
}

Image render(const SceneSpec& scene) {
  Image img;
  img.width = scene.width;
  img.height = scene.height;
  const double bg = std::min(std::max(scene.background, 0.0), 255.0);
  img.rgb.assign(size_t(scene.width) * scene.height, Vec3{bg, bg, bg});
  img.sphere.assign(size_t(scene.width) * scene.height, -1);
  std::vector<Vec3> centres;
  for (const SphereSpec& s : scene.spheres) centres.push_back(toEye(scene, s.centre));

  for (int y = 0; y < scene.height; y++) {
    for (int x = 0; x < scene.width; x++) {
      const Vec3 D = rayDirection(scene.width, scene.height, x + 0.5, y + 0.5);
      const double dd = dot(D, D);
      double best = std::numeric_limits<double>::infinity();
      int hit = -1;
      for (size_t i = 0; i < scene.spheres.size(); i++) {
        // |t D - C|^2 = r^2: t = (b - sqrt(b^2 - dd (C.C - r^2))) / dd, b = D.C (the near root).
        const Vec3& C = centres[i];
        const double r = scene.spheres[i].radius, b = dot(D, C);
        const double disc = b * b - dd * (dot(C, C) - r * r);
        if (!(disc >= 0) || r == 0) continue;
        const double t = (b - std::sqrt(disc)) / dd;
        if (t > 0 && t < best) best = t, hit = int(i);
      }
      if (hit < 0) continue;
      const SphereSpec& s = scene.spheres[size_t(hit)];
      const Vec3 P = mul(D, best);
      const Vec3 N = mul(sub(P, centres[size_t(hit)]), 1 / std::abs(s.radius));
      const Vec3 c = shade(scene, s, P, N);
      Vec3& out = img.rgb[size_t(y) * scene.width + x];
      for (int k = 0; k < 3; k++) out[k] = std::min(std::max(c[k], 0.0), 1.0) * 255;
      img.sphere[size_t(y) * scene.width + x] = hit;
    }
  }
  return img;
}

}  // namespace p3d::raycast
