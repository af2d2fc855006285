// p3d_phong.frag - Phong shading: interpolate normals, renormalise, light every pixel.
in vec3 ecPosition;
in vec3 ecNormalRaw;
#if VERTEX_COLORS
in vec4 fragKd;  // beginShape(): the per-vertex fill and ambient, interpolated
in vec3 fragKa;
#endif
out vec4 fragColor;

void main() {
#if VERTEX_COLORS
  vec4 kd = fragKd;
  vec3 ka = fragKa;
#else
  vec4 kd = material.kd;
  vec3 ka = material.ka;
#endif
  // Interpolated unit normals are shorter than 1 inside a triangle (0.43 at worst for
  // sphereDetail(3)) and vanish where the vertex normals are opposite: renormalise, and fall
  // back to the normal facing the eye when there is no direction left.
  float len = length(ecNormalRaw);
  vec3 toEye = length(ecPosition) > 0.0 ? -normalize(ecPosition) : vec3(0.0, 0.0, 1.0);
  vec3 N = len > 1e-6 ? ecNormalRaw / len : toEye;
  if (!gl_FrontFacing) N = -N;  // two-sided, as P3D
  fragColor = vec4(shade(kd, ka, ecPosition, N), kd.a);
#if defined(CLAMP_COLOUR)
  // Float colour buffers (P3D_FLOAT_TARGETS=1, tests): clamped as an 8-bit buffer clamps
  // each sample when it is written.
  fragColor = clamp(fragColor, 0.0, 1.0);
#endif
}
