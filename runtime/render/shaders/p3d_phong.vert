// p3d_phong.vert - Phong shading, vertex part: pass the eye-space position and normal on to
// be interpolated (the lighting happens per pixel in p3d_phong.frag).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
#if VERTEX_COLORS
layout(location = 3) in vec4 vertexKd;  // beginShape(): the fill at each vertex()
layout(location = 4) in vec3 vertexKa;  // and the ambient
out vec4 fragKd;
out vec3 fragKa;
#endif

uniform mat4 modelview;
uniform mat4 projection;
uniform mat3 normalMatrix;

out vec3 ecPosition;
out vec3 ecNormalRaw;  // not normalised: interpolation shrinks it anyway

void main() {
  vec4 eyePos = modelview * vec4(position, 1.0);
  gl_Position = projection * eyePos;
  ecPosition = eyePos.xyz;
  ecNormalRaw = normalMatrix * normal;
#if VERTEX_COLORS
  fragKd = vertexKd;
  fragKa = vertexKa;
#endif
}
