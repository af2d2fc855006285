// lighting_adapter.h - TEMPORARY: the shared lighting source's proposed C++ entry (contract C1
// in the team's CONTRACTS.md), built from the old CPU vertex pass (render/cpu_vertex.cpp) until
// `gl` commits runtime/shading/. The CPU renderer codes against exactly these names; when C1
// is ready this file and lighting_adapter.cpp are deleted and the include is switched.
#pragma once
#include <glm/glm.hpp>

#include "../../core/state.h"

namespace p3d::shading {

// A material as the lighting reads it (k_d with alpha, k_a, k_s, k_e, the chapter's models).
struct MaterialParams {
  glm::vec4 kd{1};
  glm::vec3 ka{1}, ks{0}, ke{0};
  float shininess = 1, roughness = 0.3f;
  glm::vec3 iorN{1.5f}, iorK{0};
  int specularModel = 0;  // SpecularModel's value
};

// One light in eye space with the terms it can contribute (decided once per draw).
struct LightParams {
  int kind = 0;           // 0 ambient, 1 directional, 2 point, 3 spot (a cone)
  glm::vec4 position{0};  // w = 0: directional
  glm::vec3 normal{0}, ambient{0}, diffuse{0}, specular{0}, falloff{1, 0, 0};
  float spotCos = 0, spotExp = 0;
  bool ambientTerm = false, diffuseTerm = false, specularTerm = false, falloffTerm = false;
  bool any() const { return ambientTerm || diffuseTerm || specularTerm; }
};

MaterialParams materialParams(const Material& m);
LightParams lightParams(const Light& l, const Material& m, bool allTerms);

// P, N in eye space, N unit (the caller picks -N for back faces): unclamped RGB.
glm::vec3 shadePoint(const MaterialParams& m, const LightParams* lights, int count, bool orthographic, glm::vec3 P,
                     glm::vec3 N);

}  // namespace p3d::shading
