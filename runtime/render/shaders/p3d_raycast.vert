// p3d_raycast.vert - the ray caster's proxy polygons (core/silhouette.h: a 32-gon around the
// sphere's outline and one a ring inside it), positions on the unit sphere's contact circles,
// through the sphere's own transform. They only choose which pixels run which fragment
// variant; coverage and colour come from the fragment shader (p3d_raycast.frag).
layout(location = 0) in vec3 position;
uniform mat4 modelview;
uniform mat4 projection;
void main() {
  vec4 eyePos = modelview * vec4(position, 1.0);
  gl_Position = projection * eyePos;
}
