// p3d_shade.glsl - one point lit by every light in use: shade(kd, ka, P, N), the GL side of
// shadePoint() (runtime/shading/shade.h). Every formula is in runtime/shading/lighting.h;
// here the material and the lights are uniforms.
//
// Used by every shading method: the vertex shader calls it per vertex (Gouraud: P3D's
// default), per polygon (flat: at the centroid, with the face normal) or the fragment shader
// per pixel (Phong shading). The runtime puts in front: #version, SPECULAR_MODEL,
// LIGHT_FLAGS_0 .. LIGHT_FLAGS_7 (each light's terms, lightFlags() in shade.h: 0 for a light
// that adds nothing), MAX_LIGHTS, p3d_shading_ids.h and lighting.h (shader_cache.cpp).

uniform MaterialParams material;
uniform LightParams lights[MAX_LIGHTS];
uniform bool orthographic;  // the view direction is +z everywhere under ortho()

// Light i with its terms `flags`, a constant: the compiler keeps only those terms, and only
// SPECULAR_MODEL's highlight, and drops the light when flags is 0.
#define SHADE_LIGHT(i, flags) \
  if ((flags) != 0) shadeLight(m, lights[i], flags, SPECULAR_MODEL, orthographic, P, N, sum);

// kd, ka: the material's, or (beginShape()) the fill and ambient at the vertex.
vec3 shade(vec4 kd, vec3 ka, vec3 P, vec3 N) {
  MaterialParams m = material;
  m.kd = kd;
  m.ka = ka;
  LightSum sum = LightSum(vec3(0.0f), vec3(0.0f), vec3(0.0f));
  SHADE_LIGHT(0, LIGHT_FLAGS_0)
  SHADE_LIGHT(1, LIGHT_FLAGS_1)
  SHADE_LIGHT(2, LIGHT_FLAGS_2)
  SHADE_LIGHT(3, LIGHT_FLAGS_3)
  SHADE_LIGHT(4, LIGHT_FLAGS_4)
  SHADE_LIGHT(5, LIGHT_FLAGS_5)
  SHADE_LIGHT(6, LIGHT_FLAGS_6)
  SHADE_LIGHT(7, LIGHT_FLAGS_7)
  return shadeTotal(m, sum);
}
