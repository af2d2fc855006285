// p3d_lighting.glsl - Processing 4's per-vertex lighting terms, as in its LightVert.glsl.
// All vectors are in eye space (the eye at the origin, looking down -z).

// normalize() that returns 0 for a vector with no length (GLSL's gives NaN, which would spread
// into every pixel): a light at the shaded point then adds no diffuse or specular light.
vec3 safeNormalize(vec3 v) {
  float len = length(v);
  return len > 0.0 ? v / len : vec3(0.0);
}

// Attenuation 1 / (c + l*d + q*d^2), d the eye-space distance from the light.
float falloffFactor(vec3 lightPos, vec3 vertPos, vec3 coeff) {
  vec3 lpv = lightPos - vertPos;
  vec3 dist = vec3(1.0);
  dist.z = dot(lpv, lpv);
  dist.y = sqrt(dist.z);
  return 1.0 / dot(dist, coeff);
}

// pow(x, e) for x >= 0 with pow(0, 0) = 1 and pow(0, e > 0) = 0, as C defines it; GLSL
// leaves pow(0, y <= 0) undefined (llvmpipe returns NaN for pow(0, 0)).
float safePow(float x, float e) {
  return x > 0.0 ? pow(x, e) : (e == 0.0 ? 1.0 : 0.0);
}

// Hard-edged cone: 0 outside cos(cutoff), cos^exponent inside. No penumbra.
float spotFactor(vec3 lightPos, vec3 vertPos, vec3 lightNorm, float minCos, float spotExp) {
  vec3 lpv = safeNormalize(lightPos - vertPos);
  float spotCos = dot(-lightNorm, lpv);
  return spotCos <= minCos ? 0.0 : safePow(spotCos, spotExp);
}

// Lambert: max(0, N.L).
float lambertFactor(vec3 lightDir, vec3 vecNormal) {
  return max(0.0, dot(lightDir, vecNormal));
}

// Processing's Blinn-Phong: max(0, N.H)^shine with H = normalize(L + V), V = -P/|P|.
// There is no N.L > 0 gate (processing/processing#5362), kept for fidelity.
float blinnPhongFactor(vec3 lightDir, vec3 vertPos, vec3 vecNormal, float shine) {
  vec3 np = safeNormalize(vertPos);
  vec3 ldp = safeNormalize(lightDir - np);  // L = -V has no half vector: no highlight
  return safePow(max(0.0, dot(ldp, vecNormal)), shine);
}
