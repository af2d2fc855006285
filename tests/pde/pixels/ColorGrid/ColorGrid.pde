/**
 * Color Grid.
 *
 * color variables and #RRGGBB literals, colorMode(HSB), lerpColor(),
 * red() and blue(), and an array of colours. A color is an int in
 * Processing: fill(c) tells a packed colour from a grey level.
 */

color[] palette = {#E63946, #F1FAEE, #A8DADC, #457B9D, #1D3557};
color warm = #FF8800;
color cool;

void setup() {
  size(200, 200, P3D);
  noStroke();
  cool = color(0, 128, 255);
}

void draw() {
  background(#202020);
  for (int i = 0; i < palette.length; i++) {
    fill(palette[i]);
    rect(10 + i * 36, 10, 32, 32);
  }
  for (int i = 0; i < 5; i++) {
    fill(lerpColor(warm, cool, i / 4.0));
    rect(10 + i * 36, 50, 32, 32);
  }
  colorMode(HSB, 360, 100, 100);
  for (int i = 0; i < 5; i++) {
    fill(i * 72, 80, 90);
    rect(10 + i * 36, 90, 32, 32);
  }
  colorMode(RGB, 255);
  fill(red(warm), 0, blue(cool));
  rect(10, 130, 180, 20);
  fill(128);
  rect(10, 160, 50, 30);
  int packed = 0xFF00FF00;
  fill(packed);
  rect(70, 160, 50, 30);
}
