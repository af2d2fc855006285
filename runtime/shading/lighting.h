// lighting.h - how a point is lit: Processing's light terms and the chapter's specular models,
// written once for both renderers. This one text is compiled as C++ (the CPU renderer, the
// calculator `brdf --float`) and as GLSL (the GL renderer puts it in front of its shaders).
//
// It is written in the subset of GLSL that glsl.h spells in C++: floats with an f, no
// swizzles, parameters through IN(T) / OUT(T) / INOUT(T). Nothing here reads a global:
// the material and the lights are passed in (two CPU threads call it at once; the GL
// shaders pass their uniforms).
//
// Vectors are in eye space (the eye at the origin, looking down -z). L points to the light,
// V to the eye, N is the unit normal, P the point. Colours are linear, 1 = level 255, and not
// clamped here (a colour over 1 is interpolated and clamped when written).
//
// The chapter's formulas keep the guards and stable forms of the double-precision reference
// runtime/shading/brdf.h (its comments derive them), so that no input makes NaN or Inf. That
// header is an independent text the tests hold this one to; the renderers never include it.
//
// Specialisation: shadeLight() computes only the terms its `flags` switch on, and only the
// specular model `model`. In C++ they are values (lightParams() decides them per draw); the
// GL renderer #defines them per light, so each shader is compiled with exactly the terms its
// scene can produce (shader_cache.cpp; p3d_shade.glsl calls shadeLight once per light).
#ifdef __cplusplus
#pragma once
#include "../include/p3d_shading_ids.h"
#include "glsl.h"
namespace p3d::shading {
#else
#define INLINE
#define IN(T) T
#define OUT(T) out T
#define INOUT(T) inout T
#endif

const float PI = 3.14159265358979f;
// Roughness m is clamped to [MIN_ROUGHNESS, MAX_ROUGHNESS]: m = 0 is a delta (0/0), and
// above 1e3 the distributions' values (up to ~m^2) would leave the float range.
const float MIN_ROUGHNESS = 1e-3f;
const float MAX_ROUGHNESS = 1e3f;
const float FLOAT_MAX = 3.40282347e38f;

// Which terms one light contributes (LightParams.flags).
const int LIGHT_AMBIENT = 1;
const int LIGHT_DIFFUSE = 2;
const int LIGHT_SPECULAR = 4;
const int LIGHT_FALLOFF = 8;      // attenuation 1 / (c + l d + q d^2); off: 1
const int LIGHT_SPOT = 16;        // the spot cone; off: 1
const int LIGHT_DIRECTIONAL = 32; // L = -normal (else L points to the position)

// The material of one draw (Processing's fill, ambient(), specular(), emissive(), shininess()
// and the chapter's extensions).
struct MaterialParams {
  vec4 kd;          // fill (diffuse reflectance) and alpha
  vec3 ka;          // ambient reflectance
  vec3 ks;          // specular reflectance
  vec3 ke;          // emission
  float shininess;  // exponent of Processing's, Phong's and Blinn's power terms
  float roughness;  // m of the Gaussian, Trowbridge-Reitz and Beckmann distributions
  vec3 iorN;        // complex refractive index n + ik per channel (k = 0: a dielectric)
  vec3 iorK;
  int specularModel;  // PROCESSING_SPECULAR ... COOK_TORRANCE
};

// One light, frozen in eye space when it was declared.
struct LightParams {
  vec4 position;   // w = 0: directional
  vec3 normal;     // unit direction of a directional light or a spot's axis
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  vec3 falloff;    // constant, linear, quadratic coefficients
  float spotCos;   // cos(cutoff angle)
  float spotExp;   // concentration
  int flags;       // LIGHT_AMBIENT | LIGHT_DIFFUSE | ...: the terms that can be non-zero
};

// The lights' sums before the material's reflectances multiply them.
struct LightSum {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

// ---- small guarded helpers ----------------------------------------------------------------

// v / |v|, and 0 for a vector with no length (GLSL's normalize() gives NaN there, which would
// spread into every pixel): a light at the shaded point then adds no diffuse or specular.
INLINE vec3 safeNormalize(vec3 v) {
  float len = length(v);
  return len > 0.0f ? v * (1.0f / len) : vec3(0.0f);
}

// x^e for x >= 0 as C defines it: pow(0, 0) = 1, pow(0, e > 0) = 0 (GLSL leaves pow(0, e)
// undefined; llvmpipe gives NaN for pow(0, 0)). x^1 is x: Processing's default shininess.
INLINE float safePow(float x, float e) {
  return x > 0.0f ? (e == 1.0f ? x : pow(x, e)) : (e == 0.0f ? 1.0f : 0.0f);
}

// sqrt(x^2 + y^2) without overflow or underflow of the squares.
INLINE float hypotSafe(float x, float y) {
  float ax = abs(x), ay = abs(y);
  float big = max(ax, ay);
  if (!(big > 0.0f) || isinf(big)) return big;
  float sx = ax / big, sy = ay / big;
  return big * sqrt(sx * sx + sy * sy);
}

// ---- Processing's light terms (its LightVert.glsl) -----------------------------------------

// Attenuation 1 / (c + l d + q d^2), d the eye-space distance from the light. (lightFalloff()
// keeps the coefficients >= 0 and not all 0, so this is finite and positive except with
// c = l = 0 at the light itself: +inf there, and the written colour is clamped.)
INLINE float falloffFactor(vec3 lightPos, vec3 vertPos, vec3 coeff) {
  vec3 lpv = lightPos - vertPos;
  float d2 = dot(lpv, lpv);
  return 1.0f / dot(vec3(1.0f, sqrt(d2), d2), coeff);
}

// A hard-edged cone: 0 outside cos(cutoff), cos^exponent inside. No penumbra.
INLINE float spotFactor(vec3 lightPos, vec3 vertPos, vec3 lightNorm, float minCos, float spotExp) {
  vec3 lpv = safeNormalize(lightPos - vertPos);
  float spotCos = dot(-lightNorm, lpv);
  return spotCos <= minCos ? 0.0f : safePow(spotCos, spotExp);
}

// Lambert: max(0, N.L).
INLINE float lambertFactor(vec3 lightDir, vec3 vecNormal) {
  return max(0.0f, dot(lightDir, vecNormal));
}

// Processing's Blinn-Phong: max(0, N.H)^shine with H = normalize(L + V), V = -P/|P|.
// There is no N.L > 0 gate (processing/processing#5362), kept for fidelity.
INLINE float blinnPhongFactor(vec3 lightDir, vec3 vertPos, vec3 vecNormal, float shine) {
  vec3 np = safeNormalize(vertPos);
  vec3 ldp = safeNormalize(lightDir - np);  // L = -V has no half vector: no highlight
  return safePow(max(0.0f, dot(ldp, vecNormal)), shine);
}

// ---- the chapter's specular models (section 13.2; brdf.h derives each form) ----------------

// max(x, 0)^n, the base clamped to [0, 1] first (a cosine rounded just past 1 must not grow
// with n; a negative one must not light the far side), n < 0 treated as 0, NaN -> 0.
INLINE float clampedPow(float x, float n) {
  if (isnan(x) || isnan(n)) return 0.0f;
  return safePow(clamp(x, 0.0f, 1.0f), max(n, 0.0f));
}
// Phong: max(R.V, 0)^n. Blinn: max(N.H, 0)^n.
INLINE float phong(float RdotV, float n) { return clampedPow(RdotV, n); }
INLINE float blinnPhong(float NdotH, float n) { return clampedPow(NdotH, n); }

// R = 2 (N.L) N - L, the mirror direction of L about N.
INLINE vec3 reflectDir(vec3 L, vec3 N) { return 2.0f * dot(N, L) * N - L; }

// H = (L + V) / |L + V|; false (and H = 0) when L = -V: one of them is then below the surface.
INLINE bool halfVector(vec3 L, vec3 V, OUT(vec3) H) {
  vec3 s = L + V;
  float len = length(s);
  bool ok = len > 1e-12f;
  H = ok ? s * (1.0f / len) : vec3(0.0f);
  return ok;
}

// Fresnel reflectance of a dielectric, unpolarised, (Rs + Rp) / 2, in Cook-Torrance 1982's
// cosine form (the chapter's angle form has a sign typo and is 0/0 at normal incidence).
// With c = cos t1 and g = n cos t2, every term divided by rho = max(n, 1) first:
//   g^2 = (n - 1)(n + 1) + c^2 (or n^2 - s^2 when n < c), rs = -(n^2 - 1) / (c + g)^2,
//   rp = -rs (c g - s^2) / (c g + s^2), s^2 = (1 - c)(1 + c). g^2 <= 0: total internal
// reflection, F = 1. cosTheta < 0: from inside (n -> 1/n). n <= 0 is n = 1; c = 0 gives 1.
INLINE float fresnelDielectric(float cosTheta, float n) {
  if (isnan(cosTheta) || isnan(n)) return 0.0f;
  if (!(n > 0.0f)) n = 1.0f;
  float c = clamp(cosTheta, -1.0f, 1.0f);
  if (c == 0.0f) return 1.0f;  // grazing
  float eta = n;
  if (c < 0.0f) {  // from inside: swap the media
    c = -c;
    eta = 1.0f / n;
  }
  float ir = eta > 1.0f ? 1.0f / eta : 1.0f;  // 1 / rho
  float e = eta > 1.0f ? 1.0f : eta;          // eta / rho
  float cr = c * ir;
  float s2 = (1.0f - c) * (1.0f + c);         // sin^2 t1; 1 - c is exact near 1
  float n2m1 = (e - ir) * (e + ir);           // (n^2 - 1) / rho^2
  float g2 = eta < c ? eta * eta - s2 : n2m1 + cr * cr;  // (g / rho)^2
  if (eta < 1.0f && !(g2 > 0.0f)) return 1.0f;           // total internal reflection
  float g = sqrt(max(g2, 0.0f));
  float gpc = g + cr;                         // (g + c) / rho > 0
  float rs = -(n2m1 / gpc) / gpc;             // (c - g) / (c + g)
  float cg = c * g, s2r = s2 * ir;
  float den = cg + s2r;
  float b = den > 0.0f ? clamp((cg - s2r) / den, -1.0f, 1.0f) : 1.0f;  // -rp / rs
  return clamp(rs * rs * (1.0f + b * b) / 2.0f, 0.0f, 1.0f);
}

// The same formula in complex numbers for a conductor with index n + ik (as pbrt-v4's
// FrComplex): w = sqrt(eta^2 - s^2) (the principal root), Rs = |eta^2 - 1|^2 / |c + w|^4,
// Rp = Rs |c w - s^2|^2 / |c w + s^2|^2, every term divided by rho = max(n, k, 1) first so no
// square overflows. cosTheta is clamped to [0, 1]; n, k < 0 are 0; NaN -> 0.
INLINE float fresnelConductor(float cosTheta, float n, float k) {
  if (isnan(cosTheta) || isnan(n) || isnan(k)) return 0.0f;
  float c = clamp(cosTheta, 0.0f, 1.0f);
  if (c == 0.0f) return 1.0f;
  n = max(n, 0.0f);
  k = max(k, 0.0f);
  if (isinf(n) || isinf(k)) return 1.0f;
  float rho = max(max(n, k), 1.0f);
  float ir = 1.0f / rho, ne = n / rho, ke = k / rho, cr = c * ir;
  float s2 = (1.0f - c) * (1.0f + c);
  float zr = (ne - ir) * (ne + ir) - ke * ke, zi = 2.0f * ne * ke;  // (eta^2 - 1) / rho^2
  float wr2 = n < c ? (ne - ke) * (ne + ke) - s2 * ir * ir : zr + cr * cr;  // Re (w / rho)^2
  // w / rho = a + ib, the root of wr2 + i zi with a, b >= 0.
  float r = hypotSafe(wr2, zi);
  float a, b;
  if (wr2 >= 0.0f) {
    a = sqrt((r + wr2) / 2.0f);
    b = a > 0.0f ? zi / (2.0f * a) : 0.0f;
  } else {
    b = sqrt((r - wr2) / 2.0f);
    a = zi / (2.0f * b);
  }
  float v = hypotSafe(cr + a, b);                                    // |c + w| / rho
  float rs = v > 0.0f ? min(hypotSafe(zr, zi) / v / v, 1.0f) : 1.0f;  // |rs|
  float s2r = s2 * ir;
  float Rs = rs * rs;
  // |c w - s^2|^2 / |c w + s^2|^2 (<= 1; both 0 only in the limit where it is 1).
  float den = hypotSafe(c * a + s2r, c * b);
  float q = den > 0.0f ? min(hypotSafe(c * a - s2r, c * b) / den, 1.0f) : 1.0f;
  float Rp = Rs * q * q;
  return clamp((Rs + Rp) / 2.0f, 0.0f, 1.0f);
}

// The Fresnel term of Cook-Torrance: a conductor where k > 0, else a dielectric.
INLINE float fresnel(float cosTheta, float n, float k) {
  return k > 0.0f ? fresnelConductor(cosTheta, n, k) : fresnelDielectric(cosTheta, n);
}

// exp(-tan^2 xi / m^2) / (scale m^2 cos^4 xi), tan^2 = (1 - c)(1 + c) / c^2 (never tan(acos c)).
// cos <= 0 or NaN -> 0; tiny cos -> 0 (c^2 or exp underflow, never 0/0).
INLINE float beckmannScaled(float c, float m, float scale) {
  if (!(c > 0.0f) || isnan(m)) return 0.0f;
  c = min(c, 1.0f);
  m = clamp(m, MIN_ROUGHNESS, MAX_ROUGHNESS);
  float c2 = c * c;
  if (!(c2 > 0.0f)) return 0.0f;
  float tan2 = (1.0f - c) * (1.0f + c) / c2;
  float e = exp(-(tan2 / m) / m);
  if (!(e > 0.0f)) return 0.0f;
  float q = 1.0f / (m * c2);
  return e * q * q / scale;
}
// The chapter's Beckmann distribution (13.5) as printed, 1 / (4 m^2 cos^4 xi) exp(-(tan xi / m)^2):
// it integrates to pi/4, which the F/pi of Cook-Torrance makes right.
INLINE float beckmann(float cosXi, float m) { return beckmannScaled(cosXi, m, 4.0f); }
// The normalised one (pbrt, Walter 2007): 1 / (pi m^2 cos^4 xi) exp(...), integral 1.
INLINE float beckmannNormalized(float cosXi, float m) { return beckmannScaled(cosXi, m, PI); }

// Blinn 1977's Gaussian distribution of facet slopes, exp(-(xi / m)^2), 1 at xi = 0.
INLINE float gaussian(float cosXi, float m) {
  if (!(cosXi > 0.0f) || isnan(m)) return 0.0f;
  float r = acos(min(cosXi, 1.0f)) / clamp(m, MIN_ROUGHNESS, MAX_ROUGHNESS);
  return exp(-r * r);
}

// Blinn 1977's ellipsoid (Trowbridge-Reitz) distribution, (m^2 / (cos^2 xi (m^2 - 1) + 1))^2,
// the denominator written as c^2 m^2 + sin^2 xi (no cancellation). 1 at xi = 0.
INLINE float trowbridgeReitz(float cosXi, float m) {
  if (!(cosXi > 0.0f) || isnan(m)) return 0.0f;
  float c = min(cosXi, 1.0f);
  float m2 = clamp(m, MIN_ROUGHNESS, MAX_ROUGHNESS);
  m2 = m2 * m2;
  float q = m2 / (c * c * m2 + (1.0f - c) * (1.0f + c));
  return q * q;
}

// Geometric attenuation of V-grooves (Torrance-Sparrow): G = min(1, 2(N.H)(N.V)/(V.H),
// 2(N.H)(N.L)/(V.H)), as x = 2 (N.H) min(N.V, N.L) and G = x >= V.H ? 1 : x / V.H. In [0, 1];
// 0 where a cosine is <= 0.
INLINE float geometry(float NdotH, float NdotV, float NdotL, float VdotH) {
  if (!(NdotH > 0.0f) || !(NdotV > 0.0f) || !(NdotL > 0.0f) || !(VdotH > 0.0f)) return 0.0f;
  NdotH = min(NdotH, 1.0f);
  VdotH = min(VdotH, 1.0f);
  float x = 2.0f * NdotH * min(min(NdotV, NdotL), 1.0f);
  return x >= VdotH ? 1.0f : x / VdotH;
}

// D G / ((N.L)(N.V)) of Cook-Torrance with the chapter's D, G's N.V and N.L cancelled term by
// term: min(1 / (N.L N.V), 2 N.H / (V.H N.L), 2 N.H / (V.H N.V)) D, finite at a grazing view.
// Arguments as cookTorrance() computes them (N.L, N.V, N.H, V.H in (0, 1]).
INLINE float cookTorranceDG(float NdotL, float NdotV, float NdotH, float VdotH, float m) {
  float d = beckmann(NdotH, m);
  if (!(d > 0.0f)) return 0.0f;  // (no 0 * Inf below)
  float twoHV = 2.0f * NdotH / VdotH;
  float GoverLV = min(min((1.0f / NdotL) / NdotV, twoHV / NdotL), twoHV / NdotV);
  float dg = d * GoverLV;
  return dg < FLOAT_MAX ? dg : FLOAT_MAX;  // +Inf only where the model itself diverges
}

// The cosines Cook-Torrance needs, or false where it is exactly 0 (N.L <= 0, N.V <= 0, no
// half vector).
INLINE bool cookTorranceCosines(vec3 N, vec3 L, vec3 V, OUT(float) NdotL, OUT(float) NdotV,
                         OUT(float) NdotH, OUT(float) VdotH) {
  NdotL = dot(N, L);
  NdotV = dot(N, V);
  NdotH = 0.0f;
  VdotH = 0.0f;
  if (!(NdotL > 0.0f) || !(NdotV > 0.0f)) return false;
  vec3 H;
  if (!halfVector(L, V, H)) return false;
  NdotL = min(NdotL, 1.0f);
  NdotV = min(NdotV, 1.0f);
  NdotH = min(dot(N, H), 1.0f);
  VdotH = min(dot(V, H), 1.0f);
  return NdotH > 0.0f && VdotH > 0.0f;
}

// Cook-Torrance (13.3): rho_s = (F / pi) D G / ((N.L)(N.V)), the BRDF value (it may exceed 1),
// F at V.H with index n + ik. N, L, V unit.
INLINE float cookTorrance(vec3 N, vec3 L, vec3 V, float m, float n, float k) {
  float NdotL, NdotV, NdotH, VdotH;
  if (isnan(m) || !cookTorranceCosines(N, L, V, NdotL, NdotV, NdotH, VdotH)) return 0.0f;
  float rho = fresnel(VdotH, n, k) / PI * cookTorranceDG(NdotL, NdotV, NdotH, VdotH, m);
  return rho < FLOAT_MAX ? rho : FLOAT_MAX;
}

// ---- one light, one point ----------------------------------------------------------------

// V, toward the eye: -P/|P|, or +z everywhere under ortho() for the chapter's models.
// (Processing's own term, blinnPhongFactor(), uses -P/|P| even under ortho().)
INLINE vec3 viewDirection(int model, vec3 P, bool orthographic) {
  return orthographic && model != PROCESSING_SPECULAR ? vec3(0.0f, 0.0f, 1.0f) : -safeNormalize(P);
}

// The highlight of one light (L toward it) at P with unit normal N, before the light's
// colour, falloff and spot factor and the material's ks.
INLINE vec3 specularTerm(int model, IN(MaterialParams) m, vec3 L, vec3 P, vec3 N, bool orthographic) {
  if (model == PROCESSING_SPECULAR) return vec3(blinnPhongFactor(L, P, N, m.shininess));  // no N.L gate
  float NdotL = dot(N, L);
  if (!(NdotL > 0.0f)) return vec3(0.0f);  // the chapter's models: no highlight on the unlit side
  vec3 V = viewDirection(model, P, orthographic);
  if (model == PHONG_SPECULAR) return vec3(phong(dot(reflectDir(L, N), V), m.shininess));
  if (model == COOK_TORRANCE) {
    // The light reflected is rho_s E with E = I (N.L). Processing's diffuse term k_d I (N.L)
    // is pi times a Lambert BRDF k_d / pi, so in the same units the highlight is
    // pi rho_s (N.L) = F D G / (N.V), F per channel.
    float cL, cV, cH, cVH;
    if (!cookTorranceCosines(N, L, V, cL, cV, cH, cVH)) return vec3(0.0f);
    float dg = cL * cookTorranceDG(cL, cV, cH, cVH, m.roughness);
    return vec3(fresnel(cVH, m.iorN.x, m.iorK.x) * dg, fresnel(cVH, m.iorN.y, m.iorK.y) * dg,
                fresnel(cVH, m.iorN.z, m.iorK.z) * dg);
  }
  vec3 H;
  if (!halfVector(L, V, H)) return vec3(0.0f);
  float NdotH = dot(N, H);
  if (model == BLINN_SPECULAR) return vec3(blinnPhong(NdotH, m.shininess));
  if (model == BLINN_GAUSSIAN) return vec3(gaussian(NdotH, m.roughness));
  return vec3(trowbridgeReitz(NdotH, m.roughness));  // BLINN_TROWBRIDGE_REITZ
}

// The factors of one light at P (unit normal N): what shadeLight() multiplies, kept in one
// record so that the pixel probe (runtime/render/cpu/probe.cpp) shows the numbers that made
// the pixel rather than a second computation of them. A term `flags` leaves out is 0.
struct LightFactors {
  vec3 L;         // unit, toward the light
  float falloff;  // f_i: 1 / (c + l d + q d^2), or 1
  float spot;     // s_i: the cone's cos^exponent, or 1
  float lambert;  // max(0, N.L)
  vec3 specular;  // specularTerm(): the model's highlight before S_i, f_i, s_i and k_s
};

INLINE void lightFactors(IN(MaterialParams) m, IN(LightParams) l, int flags, int model, bool orthographic, vec3 P,
                       vec3 N, OUT(LightFactors) t) {
  vec3 lightPos = vec3(l.position);
  t.L = (flags & LIGHT_DIRECTIONAL) != 0 ? -l.normal : safeNormalize(lightPos - P);
  t.falloff = (flags & LIGHT_FALLOFF) != 0 ? falloffFactor(lightPos, P, l.falloff) : 1.0f;
  t.spot = (flags & LIGHT_SPOT) != 0 ? spotFactor(lightPos, P, l.normal, l.spotCos, l.spotExp) : 1.0f;
  t.lambert = (flags & LIGHT_DIFFUSE) != 0 ? lambertFactor(t.L, N) : 0.0f;
  t.specular = (flags & LIGHT_SPECULAR) != 0 ? specularTerm(model, m, t.L, P, N, orthographic) : vec3(0.0f);
}

// Adds what light l gives point P (unit normal N) to `sum`: Processing's per-light sum,
//   ambient  += A_i f_i
//   diffuse  += D_i f_i s_i max(0, N.L)
//   specular += S_i f_i s_i specularTerm
// (f_i the falloff, s_i the spot factor), only the terms `flags` switch on.
INLINE void shadeLight(IN(MaterialParams) m, IN(LightParams) l, int flags, int model, bool orthographic, vec3 P,
                vec3 N, INOUT(LightSum) sum) {
  LightFactors t;
  lightFactors(m, l, flags, model, orthographic, P, N, t);
  if ((flags & LIGHT_AMBIENT) != 0) sum.ambient += l.ambient * t.falloff;
  if ((flags & LIGHT_DIFFUSE) != 0) sum.diffuse += l.diffuse * t.falloff * t.spot * t.lambert;
  if ((flags & LIGHT_SPECULAR) != 0) sum.specular += l.specular * t.falloff * t.spot * t.specular;
}

// The colour: k_a sum(ambient) + k_d sum(diffuse) + k_s sum(specular) + k_e.
INLINE vec3 shadeTotal(IN(MaterialParams) m, IN(LightSum) sum) {
  return sum.ambient * m.ka + sum.diffuse * vec3(m.kd) + sum.specular * m.ks + m.ke;
}

#ifdef __cplusplus
}  // namespace p3d::shading
#undef INLINE
#undef IN
#undef OUT
#undef INOUT
#endif
