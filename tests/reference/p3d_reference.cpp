// p3d_reference.cpp - see p3d_reference.h.
#include "p3d_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/glm.hpp>

#include "shading/brdf.h"  // the C++ source of truth of the chapter's formulas (runtime/)

namespace p3dref {

namespace {

// ---- small double vector helpers -----------------------------------------------------------------
Vec3 add(Vec3 a, Vec3 b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 sub(Vec3 a, Vec3 b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 mul(Vec3 a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 mul(Vec3 a, Vec3 b) { return {a[0] * b[0], a[1] * b[1], a[2] * b[2]}; }
double dot(Vec3 a, Vec3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(Vec3 a) { return std::sqrt(dot(a, a)); }
Vec3 normalize(Vec3 a) { return mul(a, 1.0 / length(a)); }
Vec3 neg(Vec3 a) { return {-a[0], -a[1], -a[2]}; }
bool anyPositive(Vec3 c) { return c[0] > 0 || c[1] > 0 || c[2] > 0; }
Vec3 unit8(RGB8 c) { return {c.r / 255.0, c.g / 255.0, c.b / 255.0}; }

// ---- section 5: the 720-entry float32 sine/cosine tables -------------------------------------
// Entry i = float(sin(theta)), theta = the float32 product i * DEG_TO_RAD * 0.5f (evaluated left
// to right in float32, DEG_TO_RAD = float(pi) / 180 in float32), passed to sin() in double.
constexpr int kSinCosLength = 720;
struct Lut {
  float sinv[kSinCosLength], cosv[kSinCosLength];
  Lut() {
    const float pi = float(M_PI);
    const float degToRad = pi / 180.0f;
    for (int i = 0; i < kSinCosLength; i++) {
      float theta = float(i) * degToRad;
      theta = theta * 0.5f;
      sinv[i] = float(std::sin(double(theta)));
      cosv[i] = float(std::cos(double(theta)));
    }
  }
};
const Lut& lut() {
  static const Lut table;
  return table;
}

// ---- section 4: default camera and projection ----------------------------------------------------
// The camera is a pure translation by (-w/2, -h/2, -eyeZ): eye space has x right, y DOWN and z
// toward the viewer. The projection is glFrustum with its [1][1] entry negated (y flip).
struct Projection {
  double p00, p11, p22, p23;  // the only non-zero entries besides p32 = -1
};
Projection defaultProjection(int w, int h) {
  const double fov = M_PI / 3;                      // 60 degrees
  const double ez = eyeZ(h);
  const double n = ez / 10, f = ez * 10, aspect = double(w) / h;
  const double ymax = n * std::tan(fov / 2), xmax = ymax * aspect;  // perspective -> frustum
  Projection p;
  p.p00 = 2 * n / (2 * xmax);          // = 2 eyeZ / w
  p.p11 = -(2 * n / (2 * ymax));       // = -2 eyeZ / h, the negated entry
  p.p22 = -(f + n) / (f - n);
  p.p23 = -2 * f * n / (f - n);
  return p;
}
Vec3 cameraToEye(const Scene& s, Vec3 world) {
  return {world[0] - s.width / 2.0, world[1] - s.height / 2.0, world[2] - eyeZ(s.height)};
}

// ---- sections 1-2: lighting in eye space ---------------------------------------------------
glm::dvec3 toGlm(Vec3 a) { return {a[0], a[1], a[2]}; }

// Returns the UNCLAMPED colour of point P for normal N (front: N, back: -N; section 1
// two-sided). Gouraud calls it per vertex, flat shading per triangle, Phong shading per pixel.
Vec3 shade(Vec3 P, Vec3 N, const Material& m, const std::vector<Light>& lights, const Variant& v) {
  Vec3 amb{0, 0, 0}, diff{0, 0, 0}, spec{0, 0, 0};
  for (const Light& li : lights) {
    Vec3 L;
    double falloff = 1;
    if (li.type == Light::Directional) {
      L = neg(li.direction);  // w = 0: L = -d, falloff 1
    } else {
      Vec3 toLight = sub(li.position, P);
      double r = length(toLight);  // eye-space distance
      L = mul(toLight, 1.0 / r);
      falloff = 1.0 / (li.falloffConstant + li.falloffLinear * r + li.falloffQuadratic * r * r);
    }
    const double spot = 1;  // no spot lights in these scenes (e <= 0 gives s = 1 anyway)
    // Each term only when the light's colour has a channel > 0 (LV main).
    if (anyPositive(li.ambient)) amb = add(amb, mul(li.ambient, falloff));  // no normal, no spot
    if (anyPositive(li.diffuse)) {
      double lambert = std::max(0.0, dot(N, L));
      diff = add(diff, mul(li.diffuse, falloff * spot * lambert));
    }
    if (anyPositive(li.specular))
      spec = add(spec, mul(mul(li.specular, specularTerm(L, P, N, m, v)), falloff * spot));
  }
  // front.rgb = Amb*k_a + D*k_d + S*k_s + k_e (section 2); materials are bytes / 255.
  Vec3 c = mul(amb, unit8(m.ambient));
  c = add(c, mul(diff, unit8(m.fill)));
  c = add(c, mul(spec, unit8(m.specular)));
  return add(c, unit8(m.emissive));
}

struct ScreenVertex {
  double x, y;      // image coordinates, y down, pixel (i, j) has its centre at (i+.5, j+.5)
  double z;         // NDC depth, affine in screen space
  double invW;      // 1 / clip w, for perspective-correct interpolation
  Vec3 front, back; // unclamped lit colours (Gouraud)
  Vec3 P, N;        // eye-space position and (unnormalised) vertex normal (Phong shading)
};

}  // namespace

// ---- the specular term of one light --------------------------------------------------------
// PROCESSING_SPECULAR is Processing's own (LightVert.glsl); the chapter's models follow
// processing.h: masked where N.L <= 0, V = -P/|P|, H = brdf::halfVector(L, V) (no highlight
// when L = -V), every formula a p3d::brdf call in double.
Vec3 specularTerm(Vec3 L, Vec3 P, Vec3 N, const Material& m, const Variant& v) {
  namespace brdf = p3d::brdf;
  auto gray = [](double x) { return Vec3{x, x, x}; };
  if (m.model == SpecularModel::Processing) {
    // Blinn-Phong: H = normalize(L + V), V = -normalize(P). No N.L > 0 gate (issue #5362).
    Vec3 H = normalize(sub(L, normalize(P)));
    double nh = std::max(0.0, dot(N, H));
    double sigma = std::pow(nh, m.shininess);  // std::pow(0, 0) == 1, as spec'd
    if (v.specularNdotLGate && dot(N, L) <= 0) sigma = 0;  // deliberately wrong variant
    return gray(sigma);
  }
  const glm::dvec3 gN = toGlm(N), gL = toGlm(L), gV = -toGlm(normalize(P));
  const double NdotL = glm::dot(gN, gL);
  if (!(NdotL > 0) && !v.noNdotLMask) return gray(0);  // no highlight on the unlit side
  if (m.model == SpecularModel::Phong)
    return gray(brdf::phong(glm::dot(brdf::reflect(gL, gN), gV), m.shininess));
  glm::dvec3 H;
  if (!brdf::halfVector(gL, gV, H)) return gray(0);
  const double NdotH = glm::dot(gN, H);
  switch (m.model) {
    case SpecularModel::Blinn: return gray(brdf::blinnPhong(NdotH, m.shininess));
    case SpecularModel::BlinnGaussian: return gray(brdf::gaussian(NdotH, m.roughness));
    case SpecularModel::BlinnTrowbridgeReitz: return gray(brdf::trowbridgeReitz(NdotH, m.roughness));
    default: break;
  }
  // COOK_TORRANCE. brdf::cookTorrance is the BRDF rho_s = (F/pi) D G / ((N.L)(N.V)); the
  // reflected light is rho_s E with E = I (N.L), and Processing's diffuse k_d I (N.L) is pi
  // times a Lambert BRDF, so in the units of the other terms the highlight is
  // pi (N.L) rho_s = F D G / (N.V) (processing.h, p3d_shade.glsl). 0 where N.V <= 0.
  Vec3 out{0, 0, 0};
  const double NdotV = glm::dot(gN, gV);
  if (!(NdotV > 0)) return out;
  if (!v.fresnelTextbookTypo && !v.beckmannCT1982) {
    for (int c = 0; c < 3; c++)
      out[c] = brdf::kPi<double> * NdotL *
               brdf::cookTorrance(gN, gL, gV, m.roughness, m.iorN[c], m.iorK[c]);
    return out;
  }
  // A deliberately wrong variant, assembled from the parts: F D G / (N.V).
  const double VdotH = glm::dot(gV, H);
  const double D = brdf::beckmann(NdotH, m.roughness) * (v.beckmannCT1982 ? 4 : 1);
  const double G = brdf::geometry(NdotH, NdotV, NdotL, VdotH);
  for (int c = 0; c < 3; c++) {
    double F = m.iorK[c] > 0 ? brdf::fresnelConductor(VdotH, m.iorN[c], m.iorK[c])
                             : (v.fresnelTextbookTypo ? fresnelTextbook(VdotH, m.iorN[c], true)
                                                      : brdf::fresnelDielectric(VdotH, m.iorN[c]));
    out[c] = F * D * G / NdotV;
  }
  return out;
}

double fresnelTextbook(double cosTheta, double n, bool typo) {
  const double c = std::min(std::max(cosTheta, -1.0), 1.0);
  if (c <= 1e-9) return 1;
  const double t1 = std::acos(c), s2 = std::sin(t1) / n;
  if (s2 >= 1) return 1;  // total internal reflection
  const double t2 = std::asin(s2);
  if (t1 < 1e-6) {  // normal incidence: both ratios tend to ((n - 1)/(n + 1))^2
    const double f0 = (n - 1) * (n - 1) / ((n + 1) * (n + 1));
    return typo ? 0 : f0;
  }
  const double rs = std::pow(std::sin(t1 - t2) / std::sin(t1 + t2), 2);
  const double rp = std::pow(std::tan(t1 - t2) / std::tan(t1 + t2), 2);
  return 0.5 * (typo ? rs - rp : rs + rp);
}

// ---- sketch-side float32 helpers ------------------------------------------------------------------
float mapf(float v, float a, float b, float c, float d) { return c + (d - c) * ((v - a) / (b - a)); }

int colorByte(float v) {
  v = std::min(std::max(v, 0.0f), 255.0f);
  float x = v / 255.0f;
  return int(x * 255.0f);  // truncation toward zero
}

void clampDetail(int& ures, int& vres) {
  if (ures < 3) ures = 3;
  if (vres < 2) vres = 2;
}

double eyeZ(int height) { return (height / 2.0) / std::tan(M_PI / 6); }

// ---- light builders: lights frozen in eye space with modelview = default camera -------------
// Position: Q = M (x, y, z, 1). Direction: the inverse-transpose of a pure translation is the
// identity, so d = normalize(dx, dy, dz); a zero vector stays zero.
Light ambientLight(const Scene& s, double r, double g, double b, Vec3 worldPos) {
  Light l;
  l.type = Light::Ambient;
  l.ambient = {r / 255, g / 255, b / 255};
  l.position = cameraToEye(s, worldPos);
  return l;
}

Light directionalLight(const Scene& s, double r, double g, double b, Vec3 dir, Vec3 spec) {
  Light l;
  l.type = Light::Directional;
  l.diffuse = {r / 255, g / 255, b / 255};
  l.specular = mul(spec, 1.0 / 255);
  double d = length(dir);
  l.direction = d > 0 ? mul(dir, 1.0 / d) : Vec3{0, 0, 0};
  return l;
}

Light pointLight(const Scene& s, double r, double g, double b, Vec3 worldPos, Vec3 spec, Vec3 falloff) {
  Light l;
  l.type = Light::Point;
  l.diffuse = {r / 255, g / 255, b / 255};
  l.specular = mul(spec, 1.0 / 255);
  l.position = cameraToEye(s, worldPos);
  l.falloffConstant = falloff[0];
  l.falloffLinear = falloff[1];
  l.falloffQuadratic = falloff[2];
  return l;
}

// ---- section 5: Processing's sphere mesh ---------------------------------------------------------
SphereMesh buildSphere(double radius, int U, int V) {
  clampDetail(U, V);
  const Lut& t = lut();
  // Longitude column j: LUT index floor(float(j * float(720 / U))) mod 720 (one float product).
  const float delta = float(kSinCosLength) / float(U);
  std::vector<float> cx(U), cz(U);
  for (int j = 0; j < U; j++) {
    int k = int(float(j) * delta) % kSinCosLength;
    cx[j] = t.cosv[k];
    cz[j] = t.sinv[k];
  }
  // Latitude ring m = 1..V-1: LUT index floor(a_m), a float32 running sum of step = 360 / V
  // (LUT units of 0.5 degree). y = cos, ring radius = sin; ring 1 is near +y (screen-down).
  std::vector<std::array<float, 3>> unit;  // ring-major, U per ring
  const float step = (kSinCosLength * 0.5f) / float(V);
  float angle = step;
  for (int m = 1; m < V; m++) {
    int k = int(angle) % kSinCosLength;
    float ringRadius = t.sinv[k], y = t.cosv[k];
    for (int j = 0; j < U; j++) unit.push_back({cx[j] * ringRadius, y, cz[j] * ringRadius});
    angle += step;
  }

  SphereMesh mesh;
  const float r = float(radius);  // sphere(float r)
  auto addVertex = [&](std::array<float, 3> n) {
    mesh.normals.push_back({n[0], n[1], n[2]});
    mesh.positions.push_back({double(r * n[0]), double(r * n[1]), double(r * n[2])});
  };
  // 1. U copies of the +y pole. 2. each ring's U vertices plus a duplicate of column 0 (seam).
  // 3. U copies of the -y pole.
  for (int i = 0; i < U; i++) addVertex({0, 1, 0});
  for (int m = 1; m < V; m++) {
    for (int j = 0; j < U; j++) addVertex(unit[size_t(m - 1) * U + j]);
    addVertex(unit[size_t(m - 1) * U]);
  }
  for (int i = 0; i < U; i++) addVertex({0, -1, 0});

  auto ringStart = [&](int m) { return U + (m - 1) * (U + 1); };
  const int bottomPole = U + (V - 1) * (U + 1);
  // First cap: (ring1[i], pole[i], ring1[i+1]).
  for (int i = 0; i < U; i++) mesh.triangles.push_back({ringStart(1) + i, i, ringStart(1) + i + 1});
  // Each later ring against the previous one, then one zero-area triangle per ring.
  for (int m = 2; m < V; m++) {
    const int cur = ringStart(m), prev = ringStart(m - 1);
    for (int i = 0; i < U; i++) {
      mesh.triangles.push_back({cur + i, prev + i, prev + i + 1});
      mesh.triangles.push_back({cur + i, prev + i + 1, cur + i + 1});
    }
    mesh.triangles.push_back({cur + U, cur, cur + U - 1});
  }
  // Last cap: (pole'[i], last[i], last[i+1]).
  const int last = ringStart(V - 1);
  for (int i = 0; i < U; i++) mesh.triangles.push_back({bottomPole + i, last + i, last + i + 1});
  return mesh;
}

// ---- rasterizer ------------------------------------------------------------------------------------
Image render(const Scene& scene, const Variant& variant) {
  const int W = scene.width, H = scene.height;
  const Projection proj = defaultProjection(W, H);
  const double nearPlane = eyeZ(H) / 10;

  // Sample positions within a pixel, in these image coordinates (row 0 at the top, y down):
  // the centre, or the 2x pattern's (0.75, 0.75) and (0.25, 0.25) with window y up.
  const int S = scene.samples == 2 ? 2 : 1;
  const double sampleX[2] = {S == 2 ? 0.75 : 0.5, 0.25}, sampleY[2] = {S == 2 ? 1 - 0.75 : 0.5, 1 - 0.25};
  // Per sample (pixel index * S + s).
  std::vector<Vec3> color(size_t(W) * H * S, Vec3{scene.background / 255, scene.background / 255,
                                                     scene.background / 255});
  std::vector<double> depth(size_t(W) * H * S, 1.0);  // cleared to the far plane (NDC z = 1)
  std::vector<int> owner(size_t(W) * H * S, -1);
  std::vector<int> ownerTriangle(size_t(W) * H * S, -1);
  std::vector<double> edgeDist(size_t(W) * H * S, std::numeric_limits<double>::infinity());
  // Per pixel and sphere draw: the colour range over the pixel square (see Pixel::lo/hi) and
  // over the triangles within kEdgeAmbiguity of the centre (Pixel::nearLo/nearHi).
  struct Envelope {
    Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    int triangles = 0;
    Vec3 nearLo{1e9, 1e9, 1e9}, nearHi{-1e9, -1e9, -1e9};
    int near = 0;
  };
  std::vector<std::vector<Envelope>> envelope(scene.spheres.size(),
                                              std::vector<Envelope>(size_t(W) * H));

  for (size_t si = 0; si < scene.spheres.size(); si++) {
    const SphereDraw& d = scene.spheres[si];
    const SphereMesh mesh = buildSphere(d.radius, d.detailU, d.detailV);
    const ShadingMethod method = d.material.method;

    // Vertex stage: P = M p (M = camera * translate), N = normalize(normal) (the normal matrix
    // of a translation is the identity), clip = Projection P, then the viewport.
    std::vector<ScreenVertex> sv(mesh.positions.size());
    for (size_t i = 0; i < sv.size(); i++) {
      Vec3 P = cameraToEye(scene, add(mesh.positions[i], d.translate));
      Vec3 N = normalize(mesh.normals[i]);
      double cw = -P[2];
      if (cw <= nearPlane) throw std::runtime_error("reference: vertex in front of the near plane");
      double ndcX = proj.p00 * P[0] / cw, ndcY = proj.p11 * P[1] / cw;
      double ndcZ = (proj.p22 * P[2] + proj.p23) / cw;
      ScreenVertex& v = sv[i];
      v.x = (ndcX + 1) / 2 * W;
      v.y = (1 - ndcY) / 2 * H;  // GL's bottom-up rows read back top-down
      v.z = ndcZ;
      v.invW = 1 / cw;
      v.P = P;
      v.N = mesh.normals[i];
      if (method == ShadingMethod::Gouraud) {
        v.front = shade(P, N, d.material, d.lights, variant);
        v.back = shade(P, neg(N), d.material, d.lights, variant);
      }
    }

    for (size_t ti = 0; ti < mesh.triangles.size(); ti++) {
      const auto& tri = mesh.triangles[ti];
      const ScreenVertex& a = sv[tri[0]];
      const ScreenVertex& b = sv[tri[1]];
      const ScreenVertex& c = sv[tri[2]];
      // Signed area on the y-down screen: > 0 is clockwise as seen = front-facing (section 1).
      double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      if (area == 0) continue;  // the degenerate seam triangles
      const bool front = area > 0;
      // Flat shading: one colour per triangle, lit at its centroid with its right-hand face
      // normal (outward on the sphere); triangles without a normal (zero area) are dropped.
      Vec3 flatFront{0, 0, 0}, flatBack{0, 0, 0};
      if (method == ShadingMethod::Flat) {
        const Vec3 &pa = mesh.positions[tri[0]], &pb = mesh.positions[tri[1]], &pc = mesh.positions[tri[2]];
        const Vec3 u = sub(pb, pa), w = sub(pc, pa);
        const Vec3 n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        if (!(length(n) > 0)) continue;
        const Vec3 faceN = normalize(n);
        const Vec3 centre = cameraToEye(scene, add(mul(add(add(pa, pb), pc), 1.0 / 3), d.translate));
        flatFront = shade(centre, faceN, d.material, d.lights, variant);
        flatBack = shade(centre, neg(faceN), d.material, d.lights, variant);
      }
      // Barycentric weights at any point, extrapolated outside the triangle, and the colour
      // there (perspective-correct: attribute/w and 1/w are affine on screen).
      auto colorAt = [&](double wa, double wb, double wc) {
        if (method == ShadingMethod::Flat) return front ? flatFront : flatBack;
        const double pa = wa * a.invW, pb = wb * b.invW, pc = wc * c.invW, sum = pa + pb + pc;
        auto lerp = [&](const Vec3& va, const Vec3& vb, const Vec3& vc) {
          Vec3 out;
          for (int k = 0; k < 3; k++) out[k] = (pa * va[k] + pb * vb[k] + pc * vc[k]) / sum;
          return out;
        };
        if (method == ShadingMethod::Gouraud)
          return front ? lerp(a.front, b.front, c.front) : lerp(a.back, b.back, c.back);
        // Phong shading: the interpolated normal, renormalised (facing the eye if it vanishes),
        // negated on a back face.
        const Vec3 P = lerp(a.P, b.P, c.P), Nraw = lerp(a.N, b.N, c.N);
        const double len = length(Nraw);
        Vec3 N = len > 1e-6 ? mul(Nraw, 1 / len) : neg(normalize(P));
        if (!front) N = neg(N);
        return shade(P, N, d.material, d.lights, variant);
      };
      // The weights are affine in (x, y); these are their screen-space derivatives.
      const double dwa[2] = {(b.y - c.y) / area, (c.x - b.x) / area};
      const double dwb[2] = {(c.y - a.y) / area, (a.x - c.x) / area};
      const double dwc[2] = {-dwa[0] - dwb[0], -dwa[1] - dwb[1]};
      // Pixels per unit of weight across each edge (1 / |grad w|): w * this = signed distance.
      const double ga = 1 / std::hypot(dwa[0], dwa[1]), gb = 1 / std::hypot(dwb[0], dwb[1]),
                   gc = 1 / std::hypot(dwc[0], dwc[1]);
      const double minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
      const double minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
      // Front faces only: on a closed convex mesh they are exactly the visible surface. The
      // square [px, px+1] x [py, py+1] overlaps the triangle unless a bounding-box axis or one
      // edge separates them; each weight's maximum over the square is its centre value plus
      // half the sum of its absolute derivatives. The range of the colour over the square is
      // spanned by the corners (the colour is affine up to the tiny perspective term; under
      // Phong shading it is not affine, and the corners only approximate the range).
      auto envelopeUpdate = [&](int px, int py, double wa, double wb, double wc) {
        if (px > maxX || px + 1 < minX || py > maxY || py + 1 < minY) return;
        const double ra = (std::abs(dwa[0]) + std::abs(dwa[1])) / 2;
        const double rb = (std::abs(dwb[0]) + std::abs(dwb[1])) / 2;
        const double rc = (std::abs(dwc[0]) + std::abs(dwc[1])) / 2;
        if (wa + ra < 0 || wb + rb < 0 || wc + rc < 0) return;
        Envelope& e = envelope[si][size_t(py) * W + px];
        auto clamp255 = [](double x) { return std::min(std::max(x, 0.0), 1.0) * 255; };
        // Flat shading, within kEdgeAmbiguity of the centre: the triangle's colour (the colour
        // at the nearest point, with the weights clamped to the triangle, in general).
        if (method == ShadingMethod::Flat && std::min({wa * ga, wb * gb, wc * gc}) >= -kEdgeAmbiguity) {
          const double ca = std::max(wa, 0.0), cb = std::max(wb, 0.0), cc = std::max(wc, 0.0);
          const double sum = ca + cb + cc;
          const Vec3 col = colorAt(ca / sum, cb / sum, cc / sum);
          e.near++;
          for (int k = 0; k < 3; k++) {
            e.nearLo[k] = std::min(e.nearLo[k], clamp255(col[k]));
            e.nearHi[k] = std::max(e.nearHi[k], clamp255(col[k]));
          }
        }
        e.triangles++;
        for (double sx : {-0.5, 0.5}) {
          for (double sy : {-0.5, 0.5}) {
            const double ca = wa + sx * dwa[0] + sy * dwa[1], cb = wb + sx * dwb[0] + sy * dwb[1];
            const Vec3 col = colorAt(ca, cb, 1 - ca - cb);
            for (int k = 0; k < 3; k++) {
              const double v = clamp255(col[k]);
              e.lo[k] = std::min(e.lo[k], v);
              e.hi[k] = std::max(e.hi[k], v);
            }
          }
        }
      };
      const int x0 = std::max(0, int(std::floor(minX))), x1 = std::min(W - 1, int(std::ceil(maxX)));
      const int y0 = std::max(0, int(std::floor(minY))), y1 = std::min(H - 1, int(std::ceil(maxY)));
      // Barycentric weights at (x, y) from edge functions (same sign convention as `area`).
      auto weights = [&](double x, double y, double& wa, double& wb, double& wc) {
        wa = ((b.x - x) * (c.y - y) - (c.x - x) * (b.y - y)) / area;
        wb = ((c.x - x) * (a.y - y) - (a.x - x) * (c.y - y)) / area;
        wc = 1 - wa - wb;
      };
      for (int py = y0; py <= y1; py++) {
        for (int px = x0; px <= x1; px++) {
          double wa, wb, wc;  // at the pixel centre: the colour of every sample it covers
          weights(px + 0.5, py + 0.5, wa, wb, wc);
          if (front) envelopeUpdate(px, py, wa, wb, wc);
          for (int s = 0; s < S; s++) {
            double sa, sb, sc;
            weights(px + sampleX[s], py + sampleY[s], sa, sb, sc);
            // Inclusive on edges: a sample exactly on a shared edge may be drawn twice, which
            // is harmless (same depth and colour), while it can never fall into a gap.
            if (sa < 0 || sb < 0 || sc < 0) continue;
            const double z = sa * a.z + sb * b.z + sc * c.z;  // NDC z is affine on screen
            const size_t idx = (size_t(py) * W + px) * S + size_t(s);
            if (z > 1 || z > depth[idx]) continue;  // depth test LEQUAL
            color[idx] = colorAt(wa, wb, wc);
            depth[idx] = z;
            owner[idx] = int(si);
            ownerTriangle[idx] = int(ti);
            edgeDist[idx] = std::min({sa * ga, sb * gb, sc * gc});
          }
        }
      }
    }
  }

  // Output: clamp to [0,1] at the RGBA8 write, * 255 and round; coverage and interior flags.
  Image img;
  img.width = W;
  img.height = H;
  img.pixels.resize(size_t(W) * H);
  // The sphere every sample of pixel (x, y) shows, or -2 when they differ (-1: background).
  auto pixelOwner = [&](int x, int y) {
    const size_t i = (size_t(y) * W + x) * S;
    int o = owner[i];
    for (int s = 1; s < S; s++)
      if (owner[i + size_t(s)] != o) o = -2;
    return o;
  };
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      const size_t idx = size_t(y) * W + x;
      Pixel& p = img.pixels[idx];
      for (int k = 0; k < 3; k++) {  // the mean of the samples, each clamped as it is stored
        double sum = 0;
        for (int s = 0; s < S; s++) sum += std::min(std::max(color[idx * S + size_t(s)][k], 0.0), 1.0) * 255;
        p.exact[k] = sum / S;
        p.rgb[k] = std::round(p.exact[k]);
      }
      // The first covered sample's sphere and triangle (S = 1: the centre's).
      size_t first = idx * S;
      for (int s = 0; s < S; s++)
        if (owner[idx * S + size_t(s)] >= 0) {
          first = idx * S + size_t(s);
          break;
        }
      p.sphere = owner[first];
      p.triangle = ownerTriangle[first];
      p.edgeDistance = edgeDist[first];
      p.nearLo = p.nearHi = p.exact;
      if (p.sphere >= 0) {
        const Envelope& e = envelope[size_t(p.sphere)][idx];
        p.triangles = e.triangles;
        for (int k = 0; k < 3; k++) {
          p.lo[k] = e.triangles ? e.lo[k] : p.exact[k];
          p.hi[k] = e.triangles ? e.hi[k] : p.exact[k];
          if (e.near) {
            p.nearLo[k] = std::min(p.nearLo[k], e.nearLo[k]);
            p.nearHi[k] = std::max(p.nearHi[k], e.nearHi[k]);
          }
        }
      }
      p.covered = owner[first] >= 0;
      bool interior = p.covered && pixelOwner(x, y) == p.sphere;
      for (int dy = -1; dy <= 1 && interior; dy++) {
        for (int dx = -1; dx <= 1 && interior; dx++) {
          int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= W || ny >= H || pixelOwner(nx, ny) != p.sphere) interior = false;
        }
      }
      p.interior = interior;
    }
  }
  return img;
}

}  // namespace p3dref
