// shader_cache.h - specialised shader programs, compiled on first use and kept.
//
// Model only what a scene needs: the lit vertex shader is generated per combination of
// lights in use (kind, and which of ambient / diffuse / specular / falloff / spot each can
// produce with the current material) and of one- or two-sided lighting. A scene with one
// directional light and no specular runs a shader with exactly one Lambert term.
#pragma once
#include <glad/gl.h>

#include <string>
#include <vector>
#include <unordered_map>

#include "../core/renderer.h"

namespace p3d {

struct Program {
  GLuint id = 0;
  GLint modelview = -1, projection = -1, normalMatrix = -1;
  GLint kd = -1;  // the unlit shaders' fill
  // Lit shaders: the uniforms `material` and `lights[i]` of p3d_shade.glsl, lighting.h's
  // MaterialParams and LightParams (their flags and model are compiled in instead).
  struct {
    GLint kd = -1, ka = -1, ks = -1, ke = -1, shininess = -1, roughness = -1, iorN = -1, iorK = -1;
  } material;
  struct LightLocations {
    GLint position = -1, normal = -1, ambient = -1, diffuse = -1, specular = -1, falloff = -1, spotCos = -1,
          spotExp = -1;
  } light[kMaxLights];
  GLint orthographic = -1;
  GLint displacement = -1, strokeColor = -1, viewport = -1, roundPoints = -1;
  void setCommon(const DrawCall& dc) const;  // transforms, material, lights
  void setLine(const DrawCall& dc) const;    // transforms, stroke colour
};

// The variant a draw call needs, as a readable key such as "lit 2s G0 0D:ds 1P:a": sides,
// shading method, specular model, and per light that contributes its kind and terms
// (shading::lightFlags).
std::string variantKey(const DrawCall& dc);

// "#version" header + the defines of this call's variant (specular model, each light's
// terms) + p3d_shading_ids.h + lighting.h + p3d_shade.glsl: everything a shader needs to
// call shade(kd, ka, P, N) as the mesh path does.
std::string litLibrary(const DrawCall& dc, const char* header);
// Compiles and links (or loads from the program cache).
Program buildProgram(const std::string& vs, const std::string& fs, const std::string& what);

class ShaderCache {
 public:
  // `cacheDir`: where linked programs are kept between runs ("" = nowhere); `context`: which
  // backend's GL this is (the program cache keeps their programs apart).
  void init(const std::string& cacheDir, const std::string& context);
  // Float colour buffers: the fill shaders clamp their output as an 8-bit buffer would.
  void setFloatTargets(bool on) { floatTargets_ = on; }
  const Program& fill(const DrawCall& dc);
  // Compiled on first use (see shader_cache.cpp).
  const Program& line();    // a shape's outline (stroke())
  const Program& stroke();  // line(), outlines: per-end colour, weight
  const Program& point();   // point()

 private:
  std::unordered_map<std::string, Program> fill_;
  Program line_, stroke_, point_;
  const Program& onFirstUse(Program& p, const char* vs, const char* fs, const char* what);
  bool floatTargets_ = false;
  const char* clampColour() const { return floatTargets_ ? "#define CLAMP_COLOUR 1\n" : ""; }
};

}  // namespace p3d
