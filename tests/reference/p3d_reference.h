// p3d_reference.h - an independent double-precision CPU reference for P3D sphere scenes.
//
// Written from Processing 4's P3D rules (PGraphicsOpenGL, LightVert.glsl) only; it shares no code with
// runtime/ except the header-only formulas of runtime/shading/brdf.h (see below). It builds
// Processing's sphere mesh (InGeometry.addSphere), places it with the default camera and projection
// (section 4), lights it in eye space (sections 1-2, two-sided; per vertex = Gouraud, P3D's
// way, or per triangle or per pixel, see ShadingMethod) and rasterizes one sample per pixel at
// the pixel centre with perspective-correct interpolation and a depth test.
//
// Only the mesh construction and the sketch-side inputs (colorCalc, map) are done in float32,
// because there float32 changes *which* numbers Processing uses (LUT indices, 8-bit
// truncation). Everything downstream of that is double.
//
// The chapter's extensions (not Processing; processing.h "The chapter's shading models"):
// a per-draw specular model (Material::model) and shading method (Material::method). Their
// terms are evaluated by CALLING p3d::brdf (runtime/shading/brdf.h) in double, so that the
// pixel tests check the renderer's GLSL against the C++ source of truth of every formula. The
// way the terms are combined (masks, V = -P/|P|, the F D G / (N.V) form of Cook-Torrance,
// per-channel Fresnel, the flat/Gouraud/Phong evaluation points) is written here from
// processing.h and p3d_shade.glsl's specularTerm() contract, not copied from the GLSL.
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
// then the material byte is (int)(255 * x), a truncation (Processing's colorCalc).
int colorByte(float v);

// ---- scene description -------------------------------------------------------------------------

// A material colour as Processing stores it: 8-bit per channel (0..255).
struct RGB8 {
  int r = 0, g = 0, b = 0;
};
inline RGB8 gray8(float v) { return {colorByte(v), colorByte(v), colorByte(v)}; }
inline RGB8 rgb8(float r, float g, float b) { return {colorByte(r), colorByte(g), colorByte(b)}; }

// The chapter's specular reflection models (values = processing.h's constants).
enum class SpecularModel {
  Processing = 0,            // P3D's max(N.H, 0)^shininess, no N.L mask (what it did before)
  Phong = 1,                 // brdf::phong(R.V, shininess), R = brdf::reflect(L, N)
  Blinn = 2,                 // brdf::blinnPhong(N.H, shininess)
  BlinnGaussian = 3,         // brdf::gaussian(N.H, m)
  BlinnTrowbridgeReitz = 4,  // brdf::trowbridgeReitz(N.H, m)
  CookTorrance = 5,          // pi (N.L) brdf::cookTorrance(N, L, V, m, n, k) = F D G / (N.V)
};
// Where the lighting is evaluated (values = processing.h's constants).
enum class ShadingMethod {
  Flat = 0,     // once per triangle: at its centroid, with its right-hand face normal
  Gouraud = 1,  // per vertex, the colours interpolated perspective-correct (P3D's way)
  Phong = 2,    // per pixel: perspective-correct eye-space position and vertex normal,
                // renormalised, negated on back faces
};

struct Material {
  RGB8 fill{255, 255, 255};      // k_d
  RGB8 ambient{255, 255, 255};   // k_a (the caller decides whether it follows fill, section 8.1)
  RGB8 specular{125, 125, 125};  // k_s, default 0xFF7D7D7D
  RGB8 emissive{0, 0, 0};        // k_e
  double shininess = 1;          // per-vertex float exponent
  // The chapter's extensions; the defaults are the runtime's (PROCESSING_SPECULAR, GOURAUD,
  // roughness 0.3, glass n = 1.5).
  SpecularModel model = SpecularModel::Processing;
  ShadingMethod method = ShadingMethod::Gouraud;
  double roughness = 0.3;        // m of the Gaussian, Trowbridge-Reitz and Beckmann terms
  Vec3 iorN{1.5, 1.5, 1.5};      // complex refractive index n + ik per channel (R, G, B);
  Vec3 iorK{0, 0, 0};            // k > 0: conductor Fresnel, else dielectric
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
  // 1: one sample at each pixel centre. 2: the standard 2x pattern (D3D's, which GL drivers
  // report: (0.75, 0.75) and (0.25, 0.25) from a pixel's lower-left corner, window y up),
  // Processing's default smooth(): each sample is covered and depth-tested at its own
  // position and takes its triangle's colour at the pixel centre (multisampling without
  // sample shading, as GL defines it); a pixel is the mean of its samples.
  int samples = 1;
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
  // The chapter's models (Material::model != Processing):
  bool noNdotLMask = false;          // wrong: no "N.L <= 0 gives 0" mask (Phong, Blinn, Gaussian, TR)
  bool fresnelTextbookTypo = false;  // wrong: Cook-Torrance's F by the chapter's printed angle
                                     // form with its sign typo (dielectric channels only)
  bool beckmannCT1982 = false;       // wrong: D = exp(-tan^2/m^2) / (m^2 cos^4), 4x the chapter's
};

// The specular term of one light before its colour, falloff and the material's k_s, per
// channel: L unit toward the light, P the eye-space point, N the unit normal (already negated
// for a back face). Exposed for tests.
Vec3 specularTerm(Vec3 L, Vec3 P, Vec3 N, const Material& m, const Variant& v = {});
// The chapter's printed Fresnel (13.4), 1/2 {sin^2(t1-t2)/sin^2(t1+t2) -/+ tan^2(t1-t2)/tan^2(t1+t2)},
// with t1 = acos(c), sin t2 = sin t1 / n: `typo` = the printed "-", else "+" (= (Rs + Rp) / 2).
// c <= 1e-9 or total internal reflection gives 1; normal incidence gives its limit. Tests only.
double fresnelTextbook(double cosTheta, double n, bool typo);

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
  bool covered = false;   // the pixel centre (2x: a sample) lies inside some front or back triangle
  bool interior = false;  // the 3x3 neighbourhood's centres (samples) all covered by the same sphere
  int sphere = -1;        // index of the sphere draw seen at the centre, -1 = background
  // Distance in pixels from the centre to the nearest edge of the triangle seen there
  // (+inf for the background). Under flat shading a centre closer to an edge than the GPU's
  // vertex snapping (1/256 px on llvmpipe) may legitimately take the neighbour's colour.
  double edgeDistance = 0;
  int triangle = -1;      // index (into the sphere's mesh) of the triangle seen at the centre
  // FLAT_SHADING only (else both = exact): the range of the (clamped, * 255) colour over the
  // front triangles of the same sphere that come within kEdgeAmbiguity pixels of the centre:
  // the values a rasteriser may pick whose vertex snapping moves an edge across the centre.
  // (Under Gouraud and Phong shading the colour is continuous across edges.)
  std::array<double, 3> nearLo{0, 0, 0}, nearHi{0, 0, 0};
};

// llvmpipe snaps vertices to 1/256 px (8 sub-pixel bits), which moves an edge by at most
// ~0.003 px (measured on the model pixel tests: every flat pixel that took a neighbour's
// colour had its centre within 0.0007 px of the edge). 1/256 px leaves 5x over that.
constexpr double kEdgeAmbiguity = 1.0 / 256;

struct Image {
  int width = 0, height = 0;
  std::vector<Pixel> pixels;  // row-major, row 0 at the top
  const Pixel& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

Image render(const Scene& scene, const Variant& variant = {});

// Default camera helpers (section 4), exposed for tests.
double eyeZ(int height);

}  // namespace p3dref
