// raycast_reference.h - "perfect Phong shading on the true sphere": the error reference of
// build/bin/speed-vs-error (docs/speed-vs-error.md).
//
// A CPU renderer in double precision. Each pixel centre is ray-cast through the same default
// camera and perspective as P3D (eye at (w/2, h/2, eyeZ) looking down -z, y down on screen,
// 60 degree field of view); the nearest hit of an analytic sphere gives the exact point P and
// the exact normal N = (P - C) / r, and the pixel is lit there by the selected reflection
// model, every formula a call of runtime/shading/brdf.h in double (the functions the
// calculator build/bin/brdf prints). Light and material semantics are P3D's (falloff, spot
// cones, ambient, emissive, 8-bit truncated material colours, lights frozen in eye space);
// a convex sphere seen from outside only shows front faces, so the two-sided rule never
// applies. Nothing here uses the GL renderer or the runtime's state: the scene is described
// once (SceneSpec, the numbers a sketch passes to Processing) and both this reference and the
// tool's GL pass read that description.
#pragma once
#include <array>
#include <string>
#include <vector>

namespace p3d::raycast {

using Vec3 = std::array<double, 3>;

// One light call, made right after the default camera (modelview = camera), as in every
// chapter sketch. Colours in 0..255 as passed to Processing.
struct LightSpec {
  enum Kind { Ambient, Directional, Point, Spot } kind = Directional;
  Vec3 color{255, 255, 255};
  Vec3 xyz{0, 0, -1};           // world position (ambient, point, spot) or direction (directional)
  Vec3 spotDirection{0, 0, -1};  // spot only
  double spotAngle = 0.5, spotConcentration = 1;
  Vec3 specular{0, 0, 0};       // lightSpecular() in effect at the call
  Vec3 falloff{1, 0, 0};        // lightFalloff() in effect at the call
};

// The chapter's extension constants (processing.h values).
enum Model { kProcessing = 0, kPhong = 1, kBlinn = 2, kBlinnGaussian = 3, kBlinnTrowbridgeReitz = 4, kCookTorrance = 5 };

// One sphere(radius) after translate(centre); material values as passed (0..255).
struct SphereSpec {
  Vec3 centre{200, 150, 0};
  double radius = 100;
  Vec3 fill{255, 255, 255};
  Vec3 ambient{255, 255, 255};  // the scene builder decides (ambient follows fill until ambient())
  Vec3 specular{125, 125, 125};
  Vec3 emissive{0, 0, 0};
  double shininess = 1;
  int model = kProcessing;
  double roughness = 0.3;
  Vec3 iorN{1.5, 1.5, 1.5}, iorK{0, 0, 0};
};

struct SceneSpec {
  std::string name;
  int width = 400, height = 300;
  double background = 32;  // background(gray)
  std::vector<LightSpec> lights;
  std::vector<SphereSpec> spheres;
};

// The result: per pixel (row 0 at the top) the colour clamped to [0, 1] times 255, NOT
// rounded (a perfect 8-bit renderer is within 0.5 of it), and which sphere the centre ray hit.
struct Image {
  int width = 0, height = 0;
  std::vector<Vec3> rgb;
  std::vector<int> sphere;  // -1: background
  const Vec3& at(int x, int y) const { return rgb[size_t(y) * width + x]; }
  int sphereAt(int x, int y) const { return sphere[size_t(y) * width + x]; }
};

Image render(const SceneSpec& scene);

// ---- pieces, exposed for the tests -------------------------------------------------------------
// Processing's colorCalc: clamp to [0, 255], the byte is (int)(255 * (v / 255)) in float32.
int colorByte(double v);
// eyeZ = (h / 2) / tan(30 degrees): the default camera's distance.
double eyeZ(int height);
// The eye-space ray direction (z = -1) through the point (sx, sy) of the screen (pixels, y down).
Vec3 rayDirection(int width, int height, double sx, double sy);
// The unclamped colour (0..1 per channel) of eye-space point P with unit outward normal N.
Vec3 shade(const SceneSpec& scene, const SphereSpec& sphere, const Vec3& P, const Vec3& N);
// The radius in pixels of a sphere's outline seen by the default camera: f r / sqrt(D^2 - r^2),
// f = eyeZ, D = distance from the eye. Exact for a sphere centred on the view axis; off the
// axis the outline is an ellipse a little larger (by about 1 / cos of the angle off the axis).
double projectedRadius(const SceneSpec& scene, const SphereSpec& sphere);

}  // namespace p3d::raycast
