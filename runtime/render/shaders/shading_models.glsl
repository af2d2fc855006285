// shading_models.glsl - the chapter's specular reflection functions, in float.
//
// GLSL mirror of runtime/shading/brdf.h (the C++ source of truth, templated on float and
// double, used by the calculator build/bin/brdf and the tests). Same names, same guards:
// no input makes NaN or Inf. Pixel tests keep the two in step.

const float PI = 3.14159265358979;

// Fresnel reflectance of a dielectric, unpolarised: (Rs + Rp) / 2 in cosine form.
// The chapter's angle form has a sign typo (must be +) and is 0/0 at normal incidence.
float fresnelDielectric(float c, float n) {
  c = clamp(c, -1.0, 1.0);
  if (!(n > 0.0)) n = 1.0;
  if (c < 0.0) { c = -c; n = 1.0 / n; }           // from inside: swap the media
  float sin2t = (1.0 - c * c) / (n * n);          // Snell
  if (sin2t >= 1.0) return 1.0;                   // total internal reflection
  float ct = sqrt(1.0 - sin2t);
  float rs = (c - n * ct) / (c + n * ct);
  float rp = (n * c - ct) / (n * c + ct);
  return 0.5 * (rs * rs + rp * rp);
}

// Fresnel reflectance of a conductor with complex index n + ik (real closed form, Lagarde).
float fresnelConductor(float c, float n, float k) {
  c = clamp(c, 0.0, 1.0);
  float c2 = c * c, s2 = 1.0 - c2;
  float t0 = n * n - k * k - s2;
  float a2b2 = sqrt(max(t0 * t0 + 4.0 * n * n * k * k, 0.0));
  float a = sqrt(max(0.5 * (a2b2 + t0), 0.0));
  float t1 = a2b2 + c2, t2 = 2.0 * a * c;
  if (!(t1 + t2 > 0.0)) return 1.0;               // n = 1, k = 0 at grazing
  float rs = (t1 - t2) / (t1 + t2);
  float t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
  float rp = t3 + t4 > 0.0 ? rs * (t3 - t4) / (t3 + t4) : rs;
  return clamp(0.5 * (rs + rp), 0.0, 1.0);
}

// Beckmann distribution exactly as the chapter writes it: exp(-tan^2 xi / m^2) / (4 m^2 cos^4 xi).
// (It integrates to pi/4, which the F/pi prefactor of Cook-Torrance makes right.)
float beckmann(float c, float m) {
  if (!(c > 0.0)) return 0.0;
  c = min(c, 1.0);
  m = clamp(m, 1e-3, 1e3);
  float c2 = c * c, m2 = m * m;
  float tan2 = (1.0 - c) * (1.0 + c) / c2;        // 1 - c is exact near 1
  float denom = 4.0 * m2 * c2 * c2;
  float e = exp(-tan2 / m2);
  return denom > 0.0 ? e / denom : 0.0;
}

// Blinn 1977: Gaussian distribution of facet slopes, exp(-(xi/m)^2), 1 at xi = 0.
float gaussian(float c, float m) {
  if (!(c > 0.0)) return 0.0;
  float xi = acos(min(c, 1.0));
  float r = xi / clamp(m, 1e-3, 1e3);
  return exp(-r * r);
}

// Blinn 1977: Trowbridge-Reitz ellipsoid distribution, (m^2 / (cos^2 xi (m^2 - 1) + 1))^2.
float trowbridgeReitz(float c, float m) {
  if (!(c > 0.0)) return 0.0;
  c = min(c, 1.0);
  float m2 = clamp(m, 1e-3, 1e3);                 // the range brdf.h keeps
  m2 *= m2;
  float d = c * c * m2 + (1.0 - c) * (1.0 + c);   // cos^2 (m^2 - 1) + 1, without cancellation
  float q = m2 / d;
  return q * q;
}

// Geometric attenuation of V-grooves (Torrance-Sparrow): masking and shadowing, in [0, 1].
float geometry(float NdotH, float NdotV, float NdotL, float VdotH) {
  if (!(NdotV > 0.0) || !(NdotL > 0.0) || !(VdotH > 0.0)) return 0.0;
  float g = 2.0 * max(NdotH, 0.0) / VdotH;
  return min(1.0, min(g * NdotV, g * NdotL));
}

// max(x, 0)^n with pow(0, 0) = 1 and n < 0 treated as 0 (GLSL's pow is undefined there).
float clampedPow(float x, float n) {
  n = max(n, 0.0);
  x = clamp(x, 0.0, 1.0);  // a cosine rounded just past 1 must not grow with n
  return x > 0.0 ? pow(x, n) : (n == 0.0 ? 1.0 : 0.0);
}
float phong(float RdotV, float n) { return clampedPow(RdotV, n); }
float blinnPhong(float NdotH, float n) { return clampedPow(NdotH, n); }

// H = (L + V) / |L + V|; false when L = -V (then one of them is below the surface).
bool halfVector(vec3 L, vec3 V, out vec3 H) {
  vec3 s = L + V;
  float len = length(s);
  H = len > 1e-12 ? s / len : vec3(0.0);
  return len > 1e-12;
}
