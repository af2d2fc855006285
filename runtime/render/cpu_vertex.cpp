// cpu_vertex.cpp - p3d_light.vert / p3d_unlit.vert in C++ (see cpu_vertex.h).
//
// Each function names the GLSL it mirrors. Float throughout, as the shaders.
#include "cpu_vertex.h"

#include <cmath>

#include "../shading/brdf.h"
#include "light_terms.h"

namespace p3d {

namespace {

using glm::vec3;
using glm::vec4;

// Matrix times vector as the GLSL compiler emits it on llvmpipe: column by column, left to
// right, a product then a sum each (no fused multiply-add: CMake builds this file with
// -ffp-contract=off), so positions match llvmpipe's bit for bit (tests/raycast). For
// `modelview * vec4(position, 1.0)` the compiler drops the product by 1.
vec4 transformPoint(const glm::mat4& m, float x, float y, float z) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * x + m[1][i] * y + m[2][i] * z + m[3][i];
  return r;
}
vec4 transform(const glm::mat4& m, vec4 v) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z + m[3][i] * v.w;
  return r;
}
vec3 transform(const glm::mat3& m, const float* v) {
  vec3 r;
  for (int i = 0; i < 3; i++) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
  return r;
}

// p3d_lighting.glsl. (Colours need only agree to float rounding with the GLSL, so a vector
// is scaled by one reciprocal rather than divided three times: the pass is ~30 % faster.)
vec3 safeNormalize(vec3 v) {
  float len = glm::length(v);
  return len > 0.0f ? v * (1.0f / len) : vec3(0.0f);
}
// (lightFalloff() keeps the coefficients >= 0 and not all 0, so this is finite and positive
// except with c = l = 0 at the light itself: +inf there, as in the GLSL; the rasteriser
// clamps the colour, and a NaN channel becomes 0, as a colour buffer would store it.)
float falloffFactor(vec3 lightPos, vec3 vertPos, vec3 coeff) {
  vec3 lpv = lightPos - vertPos;
  float d2 = glm::dot(lpv, lpv);
  return 1.0f / glm::dot(vec3(1.0f, std::sqrt(d2), d2), coeff);
}
// (pow(x, 1) is x exactly: Processing's default shininess costs no pow.)
float safePow(float x, float e) {
  return x > 0.0f ? (e == 1.0f ? x : std::pow(x, e)) : (e == 0.0f ? 1.0f : 0.0f);
}
float spotFactor(vec3 lightPos, vec3 vertPos, vec3 lightNorm, float minCos, float spotExp) {
  vec3 lpv = safeNormalize(lightPos - vertPos);
  float spotCos = glm::dot(-lightNorm, lpv);
  return spotCos <= minCos ? 0.0f : safePow(spotCos, spotExp);
}
// `np` = safeNormalize(vertPos), once per vertex.
float blinnPhongFactor(vec3 lightDir, vec3 np, vec3 vecNormal, float shine) {
  vec3 ldp = safeNormalize(lightDir - np);
  return safePow(std::max(0.0f, glm::dot(ldp, vecNormal)), shine);
}

// One light slot, its terms decided once per draw.
struct Slot {
  SlotTerms t;
  const Light* light = nullptr;
};

struct Shader {
  const Material* m = nullptr;
  bool ortho = false;
  Slot slots[kMaxLights];
  int count = 0;

  // p3d_shade.glsl specularTerm(): the highlight of one light before its colour, falloff,
  // spot factor and ks. The chapter's models come from brdf.h (the C++ source of truth that
  // shading_models.glsl mirrors).
  // `np`: the point's direction from the eye (safeNormalize(P)).
  vec3 specularTerm(vec3 L, vec3 np, vec3 N) const {
    const SpecularModel model = m->specularModel;
    if (model == SpecularModel::Processing) return vec3(blinnPhongFactor(L, np, N, m->shininess));
    const float NdotL = glm::dot(N, L);
    if (!(NdotL > 0.0f)) return vec3(0.0f);
    const vec3 V = ortho ? vec3(0, 0, 1) : -np;
    if (model == SpecularModel::Phong) return vec3(brdf::phong(glm::dot(brdf::reflect(L, N), V), m->shininess));
    vec3 H;
    if (!brdf::halfVector(L, V, H)) return vec3(0.0f);
    const float NdotH = glm::dot(N, H);
    switch (model) {
      case SpecularModel::Blinn: return vec3(brdf::blinnPhong(NdotH, m->shininess));
      case SpecularModel::BlinnGaussian: return vec3(brdf::gaussian(NdotH, m->roughness));
      case SpecularModel::BlinnTrowbridgeReitz: return vec3(brdf::trowbridgeReitz(NdotH, m->roughness));
      default: break;
    }
    // Cook-Torrance: pi rho_s (N.L) = F D G / (N.V) in Processing's units (p3d_shade.glsl).
    vec3 r;
    for (int c = 0; c < 3; c++)
      r[c] = brdf::kPi<float> * NdotL * brdf::cookTorrance(N, L, V, m->roughness, m->iorN[c], m->iorK[c]);
    return r;
  }

  // p3d_shade.glsl shade(): every light slot that can contribute.
  vec3 shade(vec3 P, vec3 np, vec3 N) const {
    vec3 ambient(0.0f), diffuse(0.0f), specular(0.0f);
    for (int i = 0; i < count; i++) {
      const SlotTerms& t = slots[i].t;
      const Light& l = *slots[i].light;
      const vec3 lp(l.position);
      vec3 L(0.0f);
      if (t.kind == 'D') L = -l.normal;
      else if (t.diffuse || t.specular) L = safeNormalize(lp - P);
      const float falloff = t.falloff ? falloffFactor(lp, P, l.falloff) : 1.0f;
      const float spotf = t.kind == 'S' ? spotFactor(lp, P, l.normal, l.spotCos, l.spotExp) : 1.0f;
      if (t.ambient) ambient += l.ambient * falloff;
      if (t.diffuse) diffuse += l.diffuse * falloff * spotf * std::max(0.0f, glm::dot(L, N));
      if (t.specular) specular += l.specular * falloff * spotf * specularTerm(L, np, N);
    }
    return ambient * m->ambient + diffuse * vec3(m->fill) + specular * m->specular + m->emissive;
  }
};

}  // namespace

bool cpuVertexPassTakes(const DrawCall& dc) {
  return dc.mesh && !dc.immediate && (!dc.lights.enabled || dc.material.shadingMethod == ShadingMethod::Gouraud);
}

void cpuVertexPass(const DrawCall& dc, int width, int height, const std::vector<uint32_t>* ids,
                   std::vector<PassVertex>& out, const ForRanges& forRanges) {
  const Mesh& mesh = *dc.mesh;
  const size_t count = ids ? ids->size() : size_t(mesh.vertexCount());
  out.resize(count);
  Shader s;
  s.m = &dc.material;
  s.ortho = dc.projection[2][3] == 0.0f;
  const bool lit = dc.lights.enabled;
  if (lit)
    for (int i = 0; i < dc.lights.count; i++) {
      const Light& l = dc.lights.light[size_t(i)];
      SlotTerms t = lightTerms(l, dc.material, dc.allTerms);
      if (t.any()) s.slots[s.count++] = {t, &l};
    }
  // A sphere's normals are its positions (core/mesh.cpp): one array read instead of two.
  const float* normals = mesh.sphereU >= 3 ? mesh.positions.data() : mesh.normals.data();
  const float halfW = 0.5f * float(width), halfH = 0.5f * float(height);
  auto body = [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; k++) {
      const uint32_t id = ids ? (*ids)[k] : uint32_t(k);
      const float* p = &mesh.positions[size_t(id) * 3];
      // p3d_light.vert: eyePos = modelview * vec4(position, 1); gl_Position = projection * eyePos.
      const vec4 eye = transformPoint(dc.modelview, p[0], p[1], p[2]);
      const vec4 clip = transform(dc.projection, eye);
      // The vertex pass's window position (sphere_raycast.cpp's rayWindow).
      const float iw = 1.0f / clip.w;
      PassVertex& v = out[k];
      v.window = vec4(clip.x * iw * halfW + halfW, clip.y * iw * halfH + halfH, clip.z * iw * 0.5f + 0.5f, iw);
      if (!lit) {
        v.colour = dc.material.fill;  // p3d_unlit.vert
        continue;
      }
      const vec3 ec(eye);
      const vec3 np = safeNormalize(ec);
      // A normal the modelview flattens to nothing has no direction: the one facing the eye
      // (+z for a vertex at the eye).
      const vec3 n = transform(dc.normalMatrix, &normals[size_t(id) * 3]);
      const float len = glm::length(n);
      const vec3 normal = len > 0.0f ? n * (1.0f / len) : (np == vec3(0.0f) ? vec3(0, 0, 1) : -np);
      v.colour = vec4(s.shade(ec, np, normal), dc.material.fill.a);
    }
  };
  if (forRanges) forRanges(count, body);
  else body(0, count);
}

}  // namespace p3d
