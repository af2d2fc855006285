// state.h - everything P3D remembers between calls: style, material, lights, matrices.
//
// Pure CPU state with no GL, so tests can drive the Processing API against it directly.
// The rules (which calls reset what, when values are captured) are Processing 4's, from
// PGraphicsOpenGL (processing/processing4, core/src/processing/opengl).
#pragma once
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "../include/p3d_shading_ids.h"
#include "color.h"

namespace p3d {

constexpr int kMaxLights = 8;  // PGL.MAX_LIGHTS

// Processing stores material colours as 8-bit channels (PGraphics.colorCalc truncates):
// quantize8 returns byte/255 for an input in 0..255 (clamped).
float quantize8(float v);
// Light colours are floats x/255 clamped to [0,1], not quantised.
float lightChannel(float v);

// The chapter's extensions (not Processing): which specular reflection model, which shading
// method, with the ids of processing.h (p3d_shading_ids.h).
enum class SpecularModel {
  Processing = PROCESSING_SPECULAR, Phong = PHONG_SPECULAR, Blinn = BLINN_SPECULAR, BlinnGaussian = BLINN_GAUSSIAN,
  BlinnTrowbridgeReitz = BLINN_TROWBRIDGE_REITZ, CookTorrance = COOK_TORRANCE
};
enum class ShadingMethod { Flat = FLAT_SHADING, Gouraud = GOURAUD_SHADING, Phong = PHONG_SHADING };

struct Material {
  glm::vec4 fill{1, 1, 1, 1};  // k_d (and alpha)
  glm::vec4 stroke{0, 0, 0, 1};
  bool hasFill = true, hasStroke = true;
  glm::vec3 ambient{1, 1, 1};          // k_a: follows fill until ambient() is called
  glm::vec3 specular{125 / 255.0f, 125 / 255.0f, 125 / 255.0f};  // k_s, default 125
  glm::vec3 emissive{0, 0, 0};         // k_e
  float shininess = 1;                 // default 1: a very broad highlight
  bool setAmbient = false;             // set forever by the first ambient() call
  SpecularModel specularModel = SpecularModel::Processing;
  ShadingMethod shadingMethod = ShadingMethod::Gouraud;  // P3D lights vertices
  float roughness = 0.3f;              // m (Gaussian, Trowbridge-Reitz, Beckmann)
  glm::vec3 iorN{1.5f, 1.5f, 1.5f};    // refractive index per channel (glass)
  glm::vec3 iorK{0, 0, 0};             // extinction coefficient (0: dielectric)
};

enum class LightKind { Ambient, Directional, Point, Spot };

// What a beginShape() vertex is (PGraphics's vertex codes): a plain vertex, or the first
// point of a bezierVertex() (3 points), quadraticVertex() (2) or a curveVertex().
enum ShapeCode : int { kVertex = 0, kBezierVertex = 1, kQuadraticVertex = 2, kCurveVertex = 3 };

// One light, frozen in eye space at the moment it was declared.
struct Light {
  LightKind kind = LightKind::Ambient;
  glm::vec4 position{0, 0, 0, 1};  // eye space; w = 0 for directional
  glm::vec3 normal{0, 0, 0};       // eye-space unit direction (directional, spot)
  glm::vec3 ambient{0}, diffuse{0}, specular{0};
  glm::vec3 falloff{1, 0, 0};      // constant, linear, quadratic
  float spotCos = 0, spotExp = 0;  // cos(cutoff) clamped to >= 0, concentration
};

struct LightSet {
  bool enabled = false;
  int count = 0;
  std::array<Light, kMaxLights> light{};
};

// --- text() settings (textSize, textLeading, textAlign; see text_layout.h) ---
// Processing's alignment constants (PConstants): LEFT 37, RIGHT 39, CENTER 3; TOP 101,
// BOTTOM 102, BASELINE 0. processing.h defines the same values.
enum TextAlignValue : int { kAlignLeft = 37, kAlignRight = 39, kAlignCenter = 3, kAlignTop = 101,
                            kAlignBottom = 102, kAlignBaseline = 0 };

struct TextStyle {
  float size = 12;      // Processing's default text size
  float leading = 0;    // textLeading(), used when leadingSet
  bool leadingSet = false;  // false: Processing's (ascent + descent) * 1.275 at `size`
  int alignX = kAlignLeft, alignY = kAlignBaseline;
};

struct State {
  int width = 100, height = 100;
  Material material;
  LightSet lights;
  glm::vec3 currentFalloff{1, 0, 0};
  glm::vec3 currentLightSpecular{0, 0, 0};
  glm::mat4 modelview{1}, camera{1}, projection{1};
  bool orthographic = false;
  std::vector<glm::mat4> matrixStack;
  float cameraFov = 0, cameraZ = 0, cameraNear = 0, cameraFar = 0;
  int sphereU = 0, sphereV = 0;  // 0 until first sphere(): then 30x30 (Processing's lazy default)
  float sphereAutoTarget = 0;    // extension sphereDetailAuto(target): > 0 while it is on
  glm::vec4 backgroundColor{204 / 255.0f, 204 / 255.0f, 204 / 255.0f, 1};
  TextStyle text;  // persists across frames, as in Processing

  // --- styles that persist across frames (pushStyle() saves them) ---
  ColorMode colorMode;          // colorMode(): RGB 0..255 by default
  int rectMode = 0;             // processing.h CORNER
  int ellipseMode = 3;          // CENTER
  int strokeJoin = 8;           // MITER (P3D ignores it)
  int bezierDetail = 20, curveDetail = 20;  // PGraphics defaults
  float curveTightness = 0;
  // --- hint() (persist across frames, as Processing's hints[]) ---
  bool depthTest = true;        // DISABLE_DEPTH_TEST clears it
  bool depthMask = true;        // DISABLE_DEPTH_MASK clears it
  bool depthSort = false;       // ENABLE_DEPTH_SORT sets it (core/depth_sort.h)
  int renderer = 2;             // what size() asked for: P3D, or P2D / JAVA2D (drawn by P3D)

  // --- beginShape()/vertex()/line()/point() (api/vertex_shapes.cpp) ---
  float strokeWeight = 1;          // persists across frames (PGraphics default 1)
  int strokeCap = 2;               // processing.h ROUND (PGraphics default)
  glm::vec3 normal{0, 0, 1};       // the current normal(): (0, 0, 1) at each frame start
  struct ShapeVertex {
    glm::vec3 position, normal;
    glm::vec4 fill, stroke;        // the fill and stroke current at this vertex() call
    glm::vec3 ambient;             // k_a at this vertex (follows fill until ambient())
    float strokeWeight;
    int code = 0;                  // kVertex, or the first point of a curve (ShapeCode)
  };
  struct Shape {
    bool open = false;
    int kind = 0;                  // processing.h POLYGON, TRIANGLES, ...
    int normalCalls = 0;           // Processing's normalMode: 0 AUTO, 1 SHAPE, 2+ VERTEX
    std::vector<ShapeVertex> vertices;
    // No shape open; the vertex list keeps its memory (a sketch draws shapes of about the same
    // size every frame: growing toroid's 61 strips or space_junk's 12,000 vertices from empty
    // each time was most of their API time, reallocations and page faults, measured by perf).
    void reset() { open = false, kind = 0, normalCalls = 0, vertices.clear(); }
  } shape;
  struct Style {                   // pushStyle()/popStyle()
    Material material;
    float strokeWeight;
    int strokeCap, strokeJoin, rectMode, ellipseMode;
    ColorMode colorMode;
    TextStyle text;
  };
  std::vector<Style> styleStack;

  // size(): the default camera and perspective for w x h (PGraphicsOpenGL.setSize).
  void resize(int w, int h);
  // beginDraw (setGLSettings): modelview = camera, lights off, falloff and lightSpecular reset.
  void beginFrame();

  void setCamera(glm::vec3 eye, glm::vec3 center, glm::vec3 up);
  void setDefaultCamera();
  void setPerspective(float fovy, float aspect, float zNear, float zFar);
  void setDefaultPerspective();
  void setOrtho(float l, float r, float b, float t, float n, float f);

  // Adds a light (eye-space conversion uses the current modelview). Returns false when 8
  // lights already exist (the caller reports it).
  bool addLight(const Light& light);
};

// The normal matrix for a modelview M: the direction of (M^-1)^T, computed as the cofactor
// matrix times sign(det M) so that it stays defined (rank-2 M, e.g. scale(1,1,0)) and keeps
// Processing's orientation when det < 0. The shader normalises, so the scale does not matter.
glm::mat3 normalMatrix(const glm::mat4& m);

}  // namespace p3d
