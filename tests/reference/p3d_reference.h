// p3d_reference.h - an independent double-precision CPU reference for P3D sphere scenes.
//
// Written from /work/shared/spec/processing-p3d.md (sections 1-5) only; it shares no code with
// runtime/. It builds Processing's sphere mesh (spec section 5), places it with the default
// camera and projection (section 4), lights every vertex in eye space (sections 1-2, Gouraud,
// two-sided) and rasterizes one sample per pixel at the pixel centre with perspective-correct
// interpolation of the unclamped vertex colours and a depth test.
//
// Only the mesh construction and the sketch-side inputs (colorCalc, map) are done in float32,
// because there float32 changes *which* numbers Processing uses (LUT indices, 8-bit
// truncation). Everything downstream of that is double.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace p3dref {

using Vec3 = std::array<double, 3>;

// ---- sketch-side helpers (float32, exactly as Processing computes them) ----------------------

// PApplet.map in float: c + (d - c) * ((v - a) / (b - a)).
float mapf(float v, float a, float b, float c, float d);
// PGraphics.colorCalc for one channel in colorMode(RGB, 255): clamp to [0, 255], divide by 255,
// then the material byte is (int)(255 * x), a truncation (spec section 2 "Quantization").
int colorByte(float v);

// ---- scene description -------------------------------------------------------------------------

// A material colour as Processing stores it: 8-bit per channel (0..255).
struct RGB8 {
  int r = 0, g = 0, b = 0;
};
inline RGB8 gray8(float v) { return {colorByte(v), colorByte(v), colorByte(v)}; }
inline RGB8 rgb8(float r, float g, float b) { return {colorByte(r), colorByte(g), colorByte(b)}; }

struct Material {
  RGB8 fill{255, 255, 255};      // k_d
  RGB8 ambient{255, 255, 255};   // k_a (the caller decides whether it follows fill, section 8.1)
  RGB8 specular{125, 125, 125};  // k_s, default 0xFF7D7D7D
  RGB8 emissive{0, 0, 0};        // k_e
  double shininess = 1;          // per-vertex float exponent
};

// A light frozen in EYE space (section 1 "How light parameters are stored at call time").
// Colours are floats x/255 in [0,1] (not quantized).
struct Light {
  enum Type { Ambient, Directional, Point } type = Ambient;
  Vec3 ambient{0, 0, 0}, diffuse{0, 0, 0}, specular{0, 0, 0};  // A_i, D_i, S_i
  Vec3 position{0, 0, 0};   // Q_i, eye space (ambient and point lights)
  Vec3 direction{0, 0, 0};  // d_i, unit, eye space (directional)
  double falloffConstant = 1, falloffLinear = 0, falloffQuadratic = 0;
};

struct SphereDraw {
  Vec3 translate{0, 0, 0};  // world position of the centre (the modelview's translate())
  double radius = 100;      // passed to the mesh as a float, like sphere(r)
  int detailU = 30, detailV = 30;  // after sphereDetail's clamping (see clampDetail)
  Material material;
  std::vector<Light> lights;  // the lights active at this draw; empty list = no light at all
};

struct Scene {
  int width = 400, height = 300;
  double background = 32;  // background(gray)
  std::vector<SphereDraw> spheres;
};

// sphereDetail(ures, vres) clamping: ures < 3 -> 3, vres < 2 -> 2.
void clampDetail(int& ures, int& vres);

// Builders for lights declared right after the default camera (modelview = camera, a pure
// translation by (-w/2, -h/2, -eyeZ)), the case of every chapter sketch. Colour arguments are
// in 0..255, as passed to the Processing call. `spec` is the current lightSpecular.
Light ambientLight(const Scene& s, double r, double g, double b, Vec3 worldPos = {0, 0, 0});
Light directionalLight(const Scene& s, double r, double g, double b, Vec3 dir, Vec3 spec = {0, 0, 0});
Light pointLight(const Scene& s, double r, double g, double b, Vec3 worldPos, Vec3 spec = {0, 0, 0},
                 Vec3 falloff = {1, 0, 0});

// ---- the mesh (section 5) -----------------------------------------------------------------------

struct SphereMesh {
  std::vector<Vec3> positions;  // object space, = r * unit vector (float32 products)
  std::vector<Vec3> normals;    // the unit vectors (not re-normalized here; the shader does it)
  std::vector<std::array<int, 3>> triangles;  // Processing's exact index order
};
SphereMesh buildSphere(double radius, int detailU, int detailV);

// ---- rendering ---------------------------------------------------------------------------------

// Tests that must be able to fail run the reference with a deliberately wrong term.
struct Variant {
  bool specularNdotLGate = false;  // wrong: drop the specular term where N.L <= 0
};

struct Pixel {
  std::array<double, 3> rgb{0, 0, 0};  // clamp(c, 0, 1) * 255, rounded to an integer value
  std::array<double, 3> exact{0, 0, 0};  // the same before rounding
  // Multisampling bound: the range of the (clamped, * 255) colour over the pixel's square on
  // every front-facing triangle of the same sphere that overlaps the square. Whatever points a
  // multisampled rasterizer evaluates or blends inside this pixel, its value lies in [lo, hi]
  // (up to rounding). `triangles` counts those triangles: 1 = the square lies inside a single
  // triangle ("flat"), so MSAA must give the centre value itself.
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  int triangles = 0;
  bool covered = false;   // the pixel centre lies inside some front or back triangle
  bool interior = false;  // the 3x3 neighbourhood's centres are all covered by the same sphere
  int sphere = -1;        // index of the sphere draw seen at the centre, -1 = background
};

struct Image {
  int width = 0, height = 0;
  std::vector<Pixel> pixels;  // row-major, row 0 at the top
  const Pixel& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

Image render(const Scene& scene, const Variant& variant = {});

// Default camera helpers (section 4), exposed for tests.
double eyeZ(int height);

}  // namespace p3dref
