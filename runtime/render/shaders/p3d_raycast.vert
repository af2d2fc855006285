// p3d_raycast.vert - the ray caster's proxy: one screen rectangle (NDC) that covers the
// sphere's silhouette; four vertices of a triangle strip, no vertex buffer.
uniform vec4 rect;  // x0, y0, x1, y1 in NDC
void main() {
  vec2 c = vec2((gl_VertexID & 1) != 0 ? rect.z : rect.x, (gl_VertexID & 2) != 0 ? rect.w : rect.y);
  gl_Position = vec4(c, 0.0, 1.0);
}
