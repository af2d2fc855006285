// p3d_raycast.vert - the ray caster's proxy: the sphere's silhouette as a fan of triangles from
// its centre to each rim edge (an edge between a facet that faces the eye and one that does
// not). The rim vertices are the mesh's own and go through the same arithmetic as in
// p3d_light.vert / p3d_unlit.vert, so the rasteriser snaps them to the same window positions
// and covers exactly the samples the mesh's front facets cover: the silhouette, and its
// sample coverage, come from the rasteriser itself.
layout(location = 0) in vec3 position;
uniform mat4 modelview;
uniform mat4 projection;
void main() {
  vec4 eyePos = modelview * vec4(position, 1.0);
  gl_Position = projection * eyePos;
}
