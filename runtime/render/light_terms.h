// light_terms.h - which terms one light can contribute with a material: the one decision the
// specialised shaders (shader_cache.cpp) and the CPU vertex pass (cpu_vertex.cpp) share, so
// both light exactly the same terms. GL-free.
#pragma once
#include "../core/state.h"

namespace p3d {

struct SlotTerms {
  char kind = 0;  // 'A'mbient, 'D'irectional, 'P'oint, 'S'pot
  bool ambient = false, diffuse = false, specular = false, falloff = false;
  bool any() const { return ambient || diffuse || specular; }
};

inline bool positive(glm::vec3 v) { return v.r > 0 || v.g > 0 || v.b > 0; }  // GLSL any(greaterThan(v, 0))

// `all`: every term of every light (P3D_PLAIN's one-shader-does-all variant).
inline SlotTerms lightTerms(const Light& l, const Material& m, bool all) {
  SlotTerms t;
  switch (l.kind) {
    case LightKind::Ambient: t.kind = 'A'; break;
    case LightKind::Directional: t.kind = 'D'; break;
    case LightKind::Point: t.kind = 'P'; break;
    case LightKind::Spot: t.kind = l.spotExp > 0 ? 'S' : 'P'; break;  // no cone when exp <= 0
  }
  t.ambient = positive(l.ambient) && positive(m.ambient);
  t.diffuse = positive(l.diffuse) && positive(glm::vec3(m.fill));
  t.specular = positive(l.specular) && positive(m.specular);
  t.falloff = t.kind != 'D' && l.falloff != glm::vec3(1, 0, 0);
  if (all) t.ambient = t.diffuse = t.specular = t.falloff = true;
  return t;
}

}  // namespace p3d
