// p3d_text.vert - text() glyph quads: position in the current transform, atlas coordinates.
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 texCoord;
uniform mat4 modelview;
uniform mat4 projection;
out vec2 vertTexCoord;
void main() {
  gl_Position = projection * (modelview * vec4(position, 1.0));
  vertTexCoord = texCoord;
}
