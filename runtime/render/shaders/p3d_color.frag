// p3d_color.frag - two-sided colour: the front or back vertex colour by screen winding.
in vec4 vertColor;
in vec4 backVertColor;
out vec4 fragColor;
void main() {
  fragColor = gl_FrontFacing ? vertColor : backVertColor;
#if defined(CLAMP_COLOUR)
  // Float colour buffers (P3D_FLOAT_TARGETS=1, tests): clamped as an 8-bit buffer clamps
  // each sample when it is written.
  fragColor = clamp(fragColor, 0.0, 1.0);
#endif
}
