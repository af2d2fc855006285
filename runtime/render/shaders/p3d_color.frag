// p3d_color.frag - two-sided colour: the front or back vertex colour by screen winding.
in vec4 vertColor;
in vec4 backVertColor;
out vec4 fragColor;
void main() {
  fragColor = gl_FrontFacing ? vertColor : backVertColor;
}
