// lighting_adapter.cpp - TEMPORARY (see lighting_adapter.h): render/cpu_vertex.cpp's lighting
// behind C1's proposed signature. Deleted when the shared lighting source lands.
#include "lighting_adapter.h"

#include <cmath>

#include "../../shading/brdf.h"
#include "../light_terms.h"

namespace p3d::shading {

namespace {

using glm::vec3;

vec3 safeNormalize(vec3 v) {
  float len = glm::length(v);
  return len > 0.0f ? v * (1.0f / len) : vec3(0.0f);
}
float falloffFactor(vec3 lightPos, vec3 vertPos, vec3 coeff) {
  vec3 lpv = lightPos - vertPos;
  float d2 = glm::dot(lpv, lpv);
  return 1.0f / glm::dot(vec3(1.0f, std::sqrt(d2), d2), coeff);
}
float safePow(float x, float e) { return x > 0.0f ? (e == 1.0f ? x : std::pow(x, e)) : (e == 0.0f ? 1.0f : 0.0f); }
float spotFactor(vec3 lightPos, vec3 vertPos, vec3 lightNorm, float minCos, float spotExp) {
  vec3 lpv = safeNormalize(lightPos - vertPos);
  float spotCos = glm::dot(-lightNorm, lpv);
  return spotCos <= minCos ? 0.0f : safePow(spotCos, spotExp);
}
float blinnPhongFactor(vec3 lightDir, vec3 np, vec3 vecNormal, float shine) {
  vec3 ldp = safeNormalize(lightDir - np);
  return safePow(std::max(0.0f, glm::dot(ldp, vecNormal)), shine);
}

vec3 specularTerm(const MaterialParams& m, bool ortho, vec3 L, vec3 np, vec3 N) {
  const SpecularModel model = SpecularModel(m.specularModel);
  if (model == SpecularModel::Processing) return vec3(blinnPhongFactor(L, np, N, m.shininess));
  const float NdotL = glm::dot(N, L);
  if (!(NdotL > 0.0f)) return vec3(0.0f);
  const vec3 V = ortho ? vec3(0, 0, 1) : -np;
  if (model == SpecularModel::Phong) return vec3(brdf::phong(glm::dot(brdf::reflect(L, N), V), m.shininess));
  vec3 H;
  if (!brdf::halfVector(L, V, H)) return vec3(0.0f);
  const float NdotH = glm::dot(N, H);
  switch (model) {
    case SpecularModel::Blinn: return vec3(brdf::blinnPhong(NdotH, m.shininess));
    case SpecularModel::BlinnGaussian: return vec3(brdf::gaussian(NdotH, m.roughness));
    case SpecularModel::BlinnTrowbridgeReitz: return vec3(brdf::trowbridgeReitz(NdotH, m.roughness));
    default: break;
  }
  vec3 r;
  for (int c = 0; c < 3; c++)
    r[c] = brdf::kPi<float> * NdotL * brdf::cookTorrance(N, L, V, m.roughness, m.iorN[c], m.iorK[c]);
  return r;
}

}  // namespace

MaterialParams materialParams(const Material& m) {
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

LightParams lightParams(const Light& l, const Material& m, bool allTerms) {
  const SlotTerms t = lightTerms(l, m, allTerms);
  LightParams p;
  p.kind = t.kind == 'A' ? 0 : t.kind == 'D' ? 1 : t.kind == 'P' ? 2 : 3;
  p.position = l.position;
  p.normal = l.normal;
  p.ambient = l.ambient;
  p.diffuse = l.diffuse;
  p.specular = l.specular;
  p.falloff = l.falloff;
  p.spotCos = l.spotCos;
  p.spotExp = l.spotExp;
  p.ambientTerm = t.ambient;
  p.diffuseTerm = t.diffuse;
  p.specularTerm = t.specular;
  p.falloffTerm = t.falloff;
  return p;
}

vec3 shadePoint(const MaterialParams& m, const LightParams* lights, int count, bool orthographic, vec3 P, vec3 N) {
  const vec3 np = safeNormalize(P);
  vec3 ambient(0.0f), diffuse(0.0f), specular(0.0f);
  for (int i = 0; i < count; i++) {
    const LightParams& l = lights[i];
    const vec3 lp(l.position);
    vec3 L(0.0f);
    if (l.kind == 1) L = -l.normal;
    else if (l.diffuseTerm || l.specularTerm) L = safeNormalize(lp - P);
    const float falloff = l.falloffTerm ? falloffFactor(lp, P, l.falloff) : 1.0f;
    const float spotf = l.kind == 3 ? spotFactor(lp, P, l.normal, l.spotCos, l.spotExp) : 1.0f;
    if (l.ambientTerm) ambient += l.ambient * falloff;
    if (l.diffuseTerm) diffuse += l.diffuse * falloff * spotf * std::max(0.0f, glm::dot(L, N));
    if (l.specularTerm) specular += l.specular * falloff * spotf * specularTerm(m, orthographic, L, np, N);
  }
  return ambient * m.ka + diffuse * vec3(m.kd) + specular * m.ks + m.ke;
}

}  // namespace p3d::shading
