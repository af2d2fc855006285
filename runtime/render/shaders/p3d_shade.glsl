// p3d_shade.glsl - one point lit by every light in use: shade(P, N).
//
// Used by every shading method: the vertex shader calls it per vertex (Gouraud: P3D's
// default), per polygon (flat: at the centroid, with the face normal) or the fragment shader
// per pixel (Phong shading). The runtime defines SPECULAR_MODEL and replaces the LIGHTS marker
// with one block per light that can contribute (see shader_cache.cpp).

#if VERTEX_COLORS
// beginShape() shapes carry k_d and k_a per vertex: main() sets these before calling shade().
vec4 kd;                   // fill (diffuse) colour and alpha
vec3 ka;                   // ambient reflectance
uniform vec3 ks, ke;       // specular, emissive reflectance
#else
uniform vec4 kd;           // fill (diffuse) colour and alpha
uniform vec3 ka, ks, ke;   // ambient, specular, emissive reflectance
#endif
uniform float shininess;   // exponent of Processing's, Phong's and Blinn's power terms
uniform float roughness;   // m of the Gaussian, Trowbridge-Reitz and Beckmann distributions
uniform vec3 iorN, iorK;   // complex refractive index n + ik per channel (k = 0: dielectric)
uniform bool orthographic; // the view direction is +z everywhere under ortho()

uniform vec4 lightPosition[8];  // w = 0: directional
uniform vec3 lightNormal[8];
uniform vec3 lightAmbient[8];
uniform vec3 lightDiffuse[8];
uniform vec3 lightSpecular[8];
uniform vec3 lightFalloff[8];
uniform vec2 lightSpot[8];      // cos(cutoff), concentration

const int PROCESSING_SPECULAR = 0;
const int PHONG_SPECULAR = 1;
const int BLINN_SPECULAR = 2;
const int BLINN_GAUSSIAN = 3;
const int BLINN_TROWBRIDGE_REITZ = 4;
const int COOK_TORRANCE = 5;

// SPECULAR_MODEL is a constant in a specialised shader (the compiler folds the branches below
// away) and the uniform `specularModel` in the one-shader-does-all variant (P3D_PLAIN=1).
#ifdef SPECULAR_MODEL_UNIFORM
uniform int specularModel;
#define SPECULAR_MODEL specularModel
#endif

// The specular term of one light (L toward the light, P the point, N the unit normal), before
// the light's colour, falloff and spot factor and the material's ks.
vec3 specularTerm(vec3 L, vec3 P, vec3 N) {
  if (SPECULAR_MODEL == PROCESSING_SPECULAR)
    return vec3(blinnPhongFactor(L, P, N, shininess));  // no N.L gate, as P3D
  float NdotL = dot(N, L);
  if (!(NdotL > 0.0)) return vec3(0.0);  // the chapter's models: no highlight on the unlit side
  // Toward the eye. (Processing's own term above uses -P/|P| even under ortho(); the chapter's
  // models use the true view direction, which is +z for a parallel projection.)
  vec3 V = orthographic ? vec3(0.0, 0.0, 1.0) : -safeNormalize(P);
  if (SPECULAR_MODEL == PHONG_SPECULAR) {
    vec3 R = 2.0 * NdotL * N - L;
    return vec3(phong(dot(R, V), shininess));
  }
  vec3 H;
  if (!halfVector(L, V, H)) return vec3(0.0);
  float NdotH = dot(N, H);
  if (SPECULAR_MODEL == BLINN_SPECULAR) return vec3(blinnPhong(NdotH, shininess));
  if (SPECULAR_MODEL == BLINN_GAUSSIAN) return vec3(gaussian(NdotH, roughness));
  if (SPECULAR_MODEL == BLINN_TROWBRIDGE_REITZ) return vec3(trowbridgeReitz(NdotH, roughness));
  // COOK_TORRANCE: rho_s = (F / pi) D G / ((N.L)(N.V)). The light reflected is rho_s E with
  // E = I (N.L). Processing's diffuse term k_d I (N.L) is pi times a Lambert BRDF k_d / pi,
  // so in the same units the highlight is pi rho_s (N.L) = F D G / (N.V).
  float NdotV = dot(N, V);
  if (!(NdotV > 0.0)) return vec3(0.0);
  float VdotH = dot(V, H);
  float DG = beckmann(NdotH, roughness) * geometry(NdotH, NdotV, NdotL, VdotH) / NdotV;
  vec3 F;
  for (int c = 0; c < 3; c++)
    F[c] = iorK[c] > 0.0 ? fresnelConductor(VdotH, iorN[c], iorK[c]) : fresnelDielectric(VdotH, iorN[c]);
  return F * DG;
}

vec3 shade(vec3 ecVertex, vec3 ecNormal) {
  vec3 totalAmbient = vec3(0.0), totalDiffuse = vec3(0.0), totalSpecular = vec3(0.0);
  vec3 lightDir;
  float falloff, spotf;

  //@LIGHTS@

  // No clamping here: colours over 1 are interpolated and clamped when written (RGBA8).
  return totalAmbient * ka + totalDiffuse * kd.rgb + totalSpecular * ks + ke;
}
