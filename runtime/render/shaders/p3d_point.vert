// p3d_point.vert - point() as P3D draws it (its PointVert.glsl): a screen-space square of
// side strokeWeight pixels centred on the projected point, whatever the depth. Never lit.
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
layout(location = 2) in vec3 cornerWeight;  // corner (-1 or +1, -1 or +1), weight in pixels

uniform mat4 modelview;
uniform mat4 projection;
uniform vec3 displacement;
uniform vec2 viewport;

out vec4 vertColor;
out vec2 corner;  // -1..1 across the square: the disc of a round point is |corner| <= 1

void main() {
  vec4 e = modelview * vec4(position, 1.0);
  vec4 p = projection * vec4(e.xyz * displacement, 1.0);
  vec2 offset = cornerWeight.xy * (0.5 * cornerWeight.z);  // pixels
  gl_Position = p + vec4(offset / (0.5 * viewport) * p.w, 0.0, 0.0);
  vertColor = color;
  corner = cornerWeight.xy;
}
