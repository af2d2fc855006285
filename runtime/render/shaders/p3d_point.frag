// p3d_point.frag - a square point, or (strokeCap ROUND, Processing's default) the disc inside it.
in vec4 vertColor;
in vec2 corner;
uniform bool roundPoints;
out vec4 fragColor;
void main() {
  if (roundPoints && dot(corner, corner) > 1.0) discard;
  fragColor = vertColor;
}
