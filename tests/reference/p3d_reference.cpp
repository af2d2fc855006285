// p3d_reference.cpp - see p3d_reference.h. Section numbers refer to
// /work/shared/spec/processing-p3d.md.
#include "p3d_reference.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

// ---- sections 1-2: per-vertex lighting in eye space ----------------------------------------
// Returns the UNCLAMPED vertex colour for normal N (front: N, back: -N; section 1 two-sided).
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
    if (anyPositive(li.specular)) {
      // Blinn-Phong: H = normalize(L + V), V = -normalize(P). No N.L > 0 gate (issue #5362).
      Vec3 H = normalize(sub(L, normalize(P)));
      double nh = std::max(0.0, dot(N, H));
      double sigma = std::pow(nh, m.shininess);  // std::pow(0, 0) == 1, as spec'd
      if (v.specularNdotLGate && dot(N, L) <= 0) sigma = 0;  // deliberately wrong variant
      spec = add(spec, mul(li.specular, falloff * spot * sigma));
    }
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
  Vec3 front, back; // unclamped lit colours
};

}  // namespace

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

  std::vector<Vec3> color(size_t(W) * H, Vec3{scene.background / 255, scene.background / 255,
                                                 scene.background / 255});
  std::vector<double> depth(size_t(W) * H, 1.0);  // cleared to the far plane (NDC z = 1)
  std::vector<int> owner(size_t(W) * H, -1);
  // Per pixel and sphere draw: the colour range over the pixel square (see Pixel::lo/hi).
  struct Envelope {
    Vec3 lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
    int triangles = 0;
  };
  std::vector<std::vector<Envelope>> envelope(scene.spheres.size(),
                                              std::vector<Envelope>(size_t(W) * H));

  for (size_t si = 0; si < scene.spheres.size(); si++) {
    const SphereDraw& d = scene.spheres[si];
    const SphereMesh mesh = buildSphere(d.radius, d.detailU, d.detailV);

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
      v.front = shade(P, N, d.material, d.lights, variant);
      v.back = shade(P, neg(N), d.material, d.lights, variant);
    }

    for (const auto& tri : mesh.triangles) {
      const ScreenVertex& a = sv[tri[0]];
      const ScreenVertex& b = sv[tri[1]];
      const ScreenVertex& c = sv[tri[2]];
      // Signed area on the y-down screen: > 0 is clockwise as seen = front-facing (section 1).
      double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      if (area == 0) continue;  // the degenerate seam triangles
      const bool front = area > 0;
      // Barycentric weights at any point, extrapolated outside the triangle, and the colour
      // there (perspective-correct: c/w and 1/w are affine on screen).
      auto colorAt = [&](double wa, double wb, double wc) {
        const double pa = wa * a.invW, pb = wb * b.invW, pc = wc * c.invW, sum = pa + pb + pc;
        const Vec3 &ca = front ? a.front : a.back, &cb = front ? b.front : b.back,
                   &cc = front ? c.front : c.back;
        Vec3 out;
        for (int k = 0; k < 3; k++) out[k] = (pa * ca[k] + pb * cb[k] + pc * cc[k]) / sum;
        return out;
      };
      // The weights are affine in (x, y); these are their screen-space derivatives.
      const double dwa[2] = {(b.y - c.y) / area, (c.x - b.x) / area};
      const double dwb[2] = {(c.y - a.y) / area, (a.x - c.x) / area};
      const double minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
      const double minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
      // Front faces only: on a closed convex mesh they are exactly the visible surface. The
      // square [px, px+1] x [py, py+1] overlaps the triangle unless a bounding-box axis or one
      // edge separates them; each weight's maximum over the square is its centre value plus
      // half the sum of its absolute derivatives. The range of the colour over the square is
      // spanned by the corners (the colour is affine up to the tiny perspective term).
      auto envelopeUpdate = [&](int px, int py, double wa, double wb, double wc) {
        if (px > maxX || px + 1 < minX || py > maxY || py + 1 < minY) return;
        const double ra = (std::abs(dwa[0]) + std::abs(dwa[1])) / 2;
        const double rb = (std::abs(dwb[0]) + std::abs(dwb[1])) / 2;
        const double rc = (std::abs(dwa[0] + dwb[0]) + std::abs(dwa[1] + dwb[1])) / 2;
        if (wa + ra < 0 || wb + rb < 0 || wc + rc < 0) return;
        Envelope& e = envelope[si][size_t(py) * W + px];
        e.triangles++;
        for (double sx : {-0.5, 0.5}) {
          for (double sy : {-0.5, 0.5}) {
            const double ca = wa + sx * dwa[0] + sy * dwa[1], cb = wb + sx * dwb[0] + sy * dwb[1];
            const Vec3 col = colorAt(ca, cb, 1 - ca - cb);
            for (int k = 0; k < 3; k++) {
              const double v = std::min(std::max(col[k], 0.0), 1.0) * 255;
              e.lo[k] = std::min(e.lo[k], v);
              e.hi[k] = std::max(e.hi[k], v);
            }
          }
        }
      };
      const int x0 = std::max(0, int(std::floor(minX))), x1 = std::min(W - 1, int(std::ceil(maxX)));
      const int y0 = std::max(0, int(std::floor(minY))), y1 = std::min(H - 1, int(std::ceil(maxY)));
      for (int py = y0; py <= y1; py++) {
        for (int px = x0; px <= x1; px++) {
          const double x = px + 0.5, y = py + 0.5;
          // Barycentric weights from edge functions (same sign convention as `area`).
          double wa = ((b.x - x) * (c.y - y) - (c.x - x) * (b.y - y)) / area;
          double wb = ((c.x - x) * (a.y - y) - (a.x - x) * (c.y - y)) / area;
          double wc = 1 - wa - wb;
          if (front) envelopeUpdate(px, py, wa, wb, wc);
          // Inclusive on edges: a centre exactly on a shared edge may be drawn twice, which is
          // harmless (same depth and colour), while it can never fall into a gap.
          if (wa < 0 || wb < 0 || wc < 0) continue;
          const double z = wa * a.z + wb * b.z + wc * c.z;  // NDC z is affine on screen
          const size_t idx = size_t(py) * W + px;
          if (z > 1 || z > depth[idx]) continue;  // depth test LEQUAL
          color[idx] = colorAt(wa, wb, wc);
          depth[idx] = z;
          owner[idx] = int(si);
        }
      }
    }
  }

  // Output: clamp to [0,1] at the RGBA8 write, * 255 and round; coverage and interior flags.
  Image img;
  img.width = W;
  img.height = H;
  img.pixels.resize(size_t(W) * H);
  for (int y = 0; y < H; y++) {
    for (int x = 0; x < W; x++) {
      const size_t idx = size_t(y) * W + x;
      Pixel& p = img.pixels[idx];
      for (int k = 0; k < 3; k++) {
        p.exact[k] = std::min(std::max(color[idx][k], 0.0), 1.0) * 255;
        p.rgb[k] = std::round(p.exact[k]);
      }
      p.sphere = owner[idx];
      if (p.sphere >= 0) {
        const Envelope& e = envelope[size_t(p.sphere)][idx];
        p.triangles = e.triangles;
        for (int k = 0; k < 3; k++) {
          p.lo[k] = e.triangles ? e.lo[k] : p.exact[k];
          p.hi[k] = e.triangles ? e.hi[k] : p.exact[k];
        }
      }
      p.covered = owner[idx] >= 0;
      bool interior = p.covered;
      for (int dy = -1; dy <= 1 && interior; dy++) {
        for (int dx = -1; dx <= 1 && interior; dx++) {
          int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= W || ny >= H || owner[size_t(ny) * W + nx] != p.sphere)
            interior = false;
        }
      }
      p.interior = interior;
    }
  }
  return img;
}

}  // namespace p3dref
