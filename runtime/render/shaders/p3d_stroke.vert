// p3d_stroke.vert - line() and shape outlines as P3D draws them (its LineVert.glsl): each
// segment is a quad whose two long sides lie strokeWeight / 2 pixels either side of the
// projected segment, whatever the depth. Never lit. Vertices move 0.1% toward the eye
// (PGL.STROKE_DISPLACEMENT) so an outline wins the depth test against its own fill.
layout(location = 0) in vec3 position;  // this end of the segment (object space)
layout(location = 1) in vec3 other;     // the other end
layout(location = 2) in vec4 color;     // the stroke at this end
layout(location = 3) in vec2 sideWeight;  // which long side (-1 or +1), weight in pixels

uniform mat4 modelview;
uniform mat4 projection;
uniform vec3 displacement;  // (0.999, 0.999, 0.999), or (1, 1, 0.999) under ortho()
uniform vec2 viewport;      // the framebuffer size in pixels

out vec4 vertColor;

vec4 toClip(vec3 p) {
  vec4 e = modelview * vec4(p, 1.0);
  return projection * vec4(e.xyz * displacement, 1.0);
}

void main() {
  vec4 p = toClip(position);
  vec4 q = toClip(other);
  vertColor = color;
  // An end behind the eye (w <= 0) would flip the direction on screen: cut the segment at
  // w = eps first. Both ends behind: the quad goes outside the clip volume.
  const float eps = 1e-5;
  if (p.w < eps && q.w < eps) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  if (p.w < eps) p = mix(p, q, (eps - p.w) / (q.w - p.w));
  if (q.w < eps) q = mix(q, p, (eps - q.w) / (p.w - q.w));
  vec2 halfVp = 0.5 * viewport;
  vec2 t = q.xy / q.w * halfVp - p.xy / p.w * halfVp;  // the segment on screen, in pixels
  float len = length(t);
  vec2 perp = len > 0.0 ? vec2(-t.y, t.x) / len : vec2(0.0);  // a point-long segment: no quad
  vec2 offset = perp * (sideWeight.x * 0.5 * sideWeight.y);   // pixels
  gl_Position = p + vec4(offset / halfVp * p.w, 0.0, 0.0);
}
