// shade.h - the C++ entry to the shared lighting source (lighting.h): a draw's material and
// lights as its parameters, and a point lit by every light. The CPU renderer calls
// shadePoint(); the GL renderer uses lightFlags() to specialise its shaders, so both light
// exactly the same terms.
#pragma once
#include "../core/state.h"
#include "lighting.h"

namespace p3d::shading {

// A material as lighting.h reads it.
inline MaterialParams materialParams(const Material& m) {
  MaterialParams p;
  p.kd = m.fill;
  p.ka = m.ambient;
  p.ks = m.specular;
  p.ke = m.emissive;
  p.shininess = m.shininess;
  p.roughness = m.roughness;
  p.iorN = m.iorN;
  p.iorK = m.iorK;
  p.specularModel = int(m.specularModel);
  return p;
}

inline bool positive(vec3 v) { return v.r > 0 || v.g > 0 || v.b > 0; }

// The terms light l can contribute to a surface of material m (LIGHT_AMBIENT, ...): a term
// whose light colour or reflectance is 0 everywhere is left out, and so are a falloff of
// (1, 0, 0) and a spot cone of exponent <= 0 (Processing then lights as a point light).
// 0: the light adds nothing.
inline int lightFlags(const Light& l, const Material& m) {
  int flags = 0;
  if (positive(l.ambient) && positive(m.ambient)) flags |= LIGHT_AMBIENT;
  if (positive(l.diffuse) && positive(vec3(m.fill))) flags |= LIGHT_DIFFUSE;
  if (positive(l.specular) && positive(m.specular)) flags |= LIGHT_SPECULAR;
  if (flags == 0) return 0;
  if (l.kind == LightKind::Directional) flags |= LIGHT_DIRECTIONAL;
  else if (l.falloff != vec3(1, 0, 0)) flags |= LIGHT_FALLOFF;
  if (l.kind == LightKind::Spot && l.spotExp > 0) flags |= LIGHT_SPOT;
  return flags;
}

// A light as lighting.h reads it, with its flags for material m.
inline LightParams lightParams(const Light& l, const Material& m) {
  LightParams p;
  p.position = l.position;
  p.normal = l.normal;
  p.ambient = l.ambient;
  p.diffuse = l.diffuse;
  p.specular = l.specular;
  p.falloff = l.falloff;
  p.spotCos = l.spotCos;
  p.spotExp = l.spotExp;
  p.flags = lightFlags(l, m);
  return p;
}

// The lights of a set that contribute to material m, into out[0..count); returns count (0
// also when the set is off: the caller then draws unlit).
inline int lightParams(const LightSet& set, const Material& m, LightParams (&out)[kMaxLights]) {
  int count = 0;
  if (!set.enabled) return 0;
  for (int i = 0; i < set.count; i++) {
    LightParams p = lightParams(set.light[size_t(i)], m);
    if (p.flags != 0) out[count++] = p;
  }
  return count;
}

// The colour of eye-space point P with unit normal N (the caller passes -N for a back face),
// lit by lights[0..count), unclamped: Processing's sum over the lights (lighting.h).
inline vec3 shadePoint(const MaterialParams& m, const LightParams* lights, int count, bool orthographic, vec3 P,
                       vec3 N) {
  LightSum sum = {vec3(0.0f), vec3(0.0f), vec3(0.0f)};
  for (int i = 0; i < count; i++) shadeLight(m, lights[i], lights[i].flags, m.specularModel, orthographic, P, N, sum);
  return shadeTotal(m, sum);
}

}  // namespace p3d::shading
