// p3d_text.frag - unlit text: the fill colour, its alpha times the glyph's coverage.
uniform sampler2D atlas;
uniform vec4 color;
in vec2 vertTexCoord;
out vec4 fragColor;
void main() {
  fragColor = vec4(color.rgb, color.a * texture(atlas, vertTexCoord).r);
}
