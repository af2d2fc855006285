// p3d_line.frag - the stroke colour.
uniform vec4 strokeColor;
out vec4 fragColor;
void main() {
  fragColor = strokeColor;
}
