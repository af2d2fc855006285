// p3d_light.vert - lighting in the vertex shader: Gouraud (P3D's default) and flat shading.
//
// Gouraud: each vertex is lit with its own normal and the colours are interpolated.
// Flat (constant) shading: the three vertices of a triangle carry the triangle's centroid and
// face normal, so all three get the same colour: one colour per polygon.
// The runtime prepends #version, the defines, lighting.h and p3d_shade.glsl (shader_cache.cpp).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;    // vertex normal, or the face normal (flat)
layout(location = 2) in vec3 polygonCenter;  // flat shading: the point the polygon is lit at
#if VERTEX_COLORS
layout(location = 3) in vec4 vertexKd;  // beginShape(): the fill at each vertex()
layout(location = 4) in vec3 vertexKa;  // and the ambient
#endif

uniform mat4 modelview;    // object -> eye
uniform mat4 projection;
uniform mat3 normalMatrix; // direction of the inverse transpose of modelview

out vec4 vertColor;
out vec4 backVertColor;

void main() {
#if VERTEX_COLORS
  vec4 kd = vertexKd;
  vec3 ka = vertexKa;
#else
  vec4 kd = material.kd;
  vec3 ka = material.ka;
#endif
  vec4 eyePos = modelview * vec4(position, 1.0);
  gl_Position = projection * eyePos;
#if FLAT_SHADING_METHOD
  vec3 ecVertex = (modelview * vec4(polygonCenter, 1.0)).xyz;
#else
  vec3 ecVertex = eyePos.xyz;
#endif
  // A normal the modelview flattens to nothing (normal(1, 0, 0) under scale(1, 1, 0)) has no
  // direction: normalize() would give NaN, so fall back to the normal facing the eye, as
  // p3d_phong.frag does for an interpolated normal that vanishes.
  vec3 n = normalMatrix * normal;
  float len = length(n);
  vec3 toEye = length(ecVertex) > 0.0 ? -normalize(ecVertex) : vec3(0.0, 0.0, 1.0);
  vec3 ecNormal = len > 0.0 ? n / len : toEye;
  vertColor = vec4(shade(kd, ka, ecVertex, ecNormal), kd.a);
#if TWO_SIDED
  backVertColor = vec4(shade(kd, ka, ecVertex, -ecNormal), kd.a);  // back faces are lit with -N
#else
  backVertColor = vertColor;
#endif
}
