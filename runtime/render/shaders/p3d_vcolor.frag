// p3d_vcolor.frag - the interpolated vertex colour (strokes with a colour per end).
in vec4 vertColor;
out vec4 fragColor;
void main() {
  fragColor = vertColor;
}
