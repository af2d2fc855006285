// p3d_line.vert - strokes, never lit. Processing moves stroke vertices 0.1% toward the eye
// (PGL.STROKE_DISPLACEMENT = 0.999) so edges win the depth test against their own faces.
layout(location = 0) in vec3 position;
uniform mat4 modelview;
uniform mat4 projection;
uniform vec3 displacement;  // (0.999, 0.999, 0.999), or (1, 1, 0.999) under ortho()
void main() {
  vec4 eyePos = modelview * vec4(position, 1.0);
  eyePos.xyz *= displacement;
  gl_Position = projection * eyePos;
}
