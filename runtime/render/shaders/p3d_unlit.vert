// p3d_unlit.vert - fills with lights off (Processing's ColorVert.glsl): the fill colour as is.
layout(location = 0) in vec3 position;
uniform mat4 modelview;
uniform mat4 projection;
uniform vec4 kd;
#if VERTEX_COLORS
layout(location = 3) in vec4 vertexKd;  // beginShape(): the fill at each vertex()
#endif
out vec4 vertColor;
out vec4 backVertColor;
void main() {
  gl_Position = projection * (modelview * vec4(position, 1.0));
#if VERTEX_COLORS
  vertColor = vertexKd;
#else
  vertColor = kd;
#endif
  backVertColor = vertColor;
}
