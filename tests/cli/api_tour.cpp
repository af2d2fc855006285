// api_tour.cpp - a test sketch that calls every Processing name the runtime provides, so a
// missing or mis-declared one fails the build, and a crash or bad frame fails the test.
#include <cstdio>

#include "processing.h"

boolean spin = true;

void setup() {
  size(120, 90, P3D);
  frameRate(30);
  smooth(2);
  randomSeed(1);
}

void draw() {
  background(20, 30, 40);
  camera();
  perspective();
  if (frameCount == 2) perspective(PI / 3, float(width) / height, 1, 2000);
  if (frameCount == 3) ortho();
  if (frameCount == 4) ortho(-60, 60, -45, 45);
  if (frameCount == 5) ortho(-60, 60, -45, 45, -500, 500);
  if (frameCount == 6) camera(60, 45, 200, 60, 45, 0, 0, 1, 0);
  lights();
  noLights();
  lightFalloff(1, 0, 0);
  lightSpecular(255);
  lightSpecular(255, 255, 255);
  ambientLight(40, 40, 40);
  ambientLight(40, 40, 40, 60, 45, 0);
  directionalLight(200, 200, 200, 0, 0, -1);
  pointLight(100, 100, 100, 60, 0, 100);
  spotLight(255, 255, 255, 60, 45, 200, 0, 0, -1, HALF_PI, 2);
  fill(200);
  fill(200, 255);
  fill(200, 100, 50);
  fill(200, 100, 50, 255);
  stroke(0);
  stroke(0, 255);
  stroke(0, 0, 0);
  stroke(0, 0, 0, 255);
  ambient(100);
  ambient(100, 100, 100);
  specular(255);
  specular(255, 255, 255);
  emissive(0);
  emissive(0, 0, 10);
  shininess(10);
  pushMatrix();
  translate(width / 2, height / 2);
  translate(0, 0, 0);
  rotate(0.1f);
  rotate(0.1f, 0, 1, 0);
  rotateX(spin ? frameCount * 0.1f : 0);
  rotateY(radians(10));
  rotateZ(QUARTER_PI);
  scale(1);
  scale(1, 1);
  scale(1, 1, 1);
  sphereDetail(12);
  sphereDetail(12, 8);
  noStroke();
  sphere(20);
  sphereDetailAuto();  // extension: the detail follows the sphere's size on screen
  sphere(20);
  sphereDetailAuto(1.0f);
  sphere(20);
  sphereDetail(12, 8);
  stroke(0);
  noFill();
  box(30);
  fill(255);
  box(10, 20, 30);
  // --- vertex shapes, lines, points (runtime/api/vertex_shapes.cpp) ---
  pushStyle();
  strokeWeight(2);
  strokeCap(SQUARE);
  strokeCap(PROJECT);
  strokeCap(ROUND);
  for (int kind : {POINTS, LINES, TRIANGLES, TRIANGLE_FAN, TRIANGLE_STRIP, QUADS, QUAD_STRIP}) {
    beginShape(kind);
    for (int i = 0; i < 8; i++) {
      fill(30 * i, 100, 200);
      stroke(0, 30 * i, 0);
      normal(0, 0, 1);
      if (i % 2) vertex(i * 4.0f, (i % 3) * 5.0f);
      else vertex(i * 4.0f, (i % 3) * 5.0f, 2);
    }
    endShape();
  }
  beginShape();
  vertex(0, 0);
  vertex(20, 0);
  vertex(10, 5);
  vertex(10, 20);
  endShape(CLOSE);
  line(0, 0, 20, 20);
  line(0, 0, 0, 20, 20, 20);
  point(5, 5);
  point(5, 5, 5);
  applyMatrix(1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 1);
  popStyle();
  popMatrix();
  resetMatrix();
  // --- text ---
  textSize(14);
  textLeading(18);
  textAlign(LEFT);
  textAlign(CENTER, TOP);
  text(std::string("tour\nok"), 10, 20);
  text(std::string("z"), 10, 20, 1);
  text("tour", 10, 20);
  text("tour", 10, 20, 1);
  text('t', 10, 20);
  text('t', 10, 20, 1);
  text(7, 10, 20);
  text(7, 10, 20, 1);
  text(0.5f, 10, 20);
  text(0.5f, 10, 20, 1);
  if (!(textWidth(std::string("ab")) > textWidth("a") && textWidth('a') > 0 && textAscent() > 0 && textDescent() > 0))
    println("text metrics bad");
  float v = map(mouseX, 0, width, 0, 1) + constrain(5, 0, 3) + sq(2) + lerp(0, 1, 0.5f) + dist(0, 0, 3, 4) +
            dist(0, 0, 0, 1, 2, 2) + min(1, 2) + max(1.5f, 2) + min(1, 2, 3) + max(1, 2, 3) + abs(-1.0f) +
            sin(HALF_PI) + cos(0.0f) + tan(0.0f) + atan2(1.0f, 1.0f) + sqrt(4.0f) + pow(2.0f, 3.0f) +
            random(1) + random(1, 2) + degrees(TWO_PI) + norm(5, 0, 10) + mag(3, 4) + mag(1, 2, 2);
  if (frameCount == 7) {
    println(v > 0 ? "tour ok" : "tour bad");
    println(frameRate() > 0 ? 1 : 0);
    println(double(millis()));
    print(std::string(keyIsPressed || mouseIsPressed || key == CODED || keyCode == UP || mouseButton == LEFT ? "input?\n" : "no input\n"));
    saveFrame("tour-####.png");
    noLoop();
    loop();
    redraw();
    exit();
  }
}
