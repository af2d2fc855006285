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
  // --- issue 18: colour modes, the color class, 2D primitives, curves, hints, pixels ---
  pushStyle();
  colorMode(HSB, 360, 100, 100);
  colorMode(HSB, 360, 100, 100, 100);
  colorMode(RGB);
  colorMode(RGB, 255);
  color c = color(255, 0, 0);
  color c2 = color(0x80FF0000);
  color c3 = color(100);
  color c4 = color(100.5, 50);
  color c5 = color(10, 20, 30, 40);
  fill(c);
  fill(c2, 128);
  fill(0xFF336699);
  stroke(c3);
  background(c4);
  background(0xFF202830);
  ambient(c5);
  specular(c);
  emissive(color(0));
  float channels = red(c) + green(c) + blue(c) + alpha(c) + hue(c) + saturation(c) + brightness(c);
  fill(lerpColor(c, c3, 0.5f));
  rectMode(CENTER);
  rect(30, 30, 20, 10);
  rect(30, 30, 20, 10, 3);
  rect(30, 30, 20, 10, 1, 2, 3, 4);
  rectMode(CORNER);
  square(5, 5, 10);
  ellipseMode(RADIUS);
  ellipse(60, 45, 10, 8);
  ellipseMode(CENTER);
  circle(60, 45, 10);
  arc(60, 45, 30, 30, 0, PI);
  arc(60, 45, 30, 30, 0, PI, CHORD);
  triangle(0, 0, 10, 0, 5, 8);
  quad(0, 0, 10, 0, 10, 10, 0, 10);
  strokeJoin(ROUND);
  bezierDetail(10);
  bezier(0, 0, 10, 0, 10, 10, 0, 10);
  bezier(0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0);
  curveDetail(10);
  curveTightness(0.2f);
  curve(0, 0, 10, 0, 10, 10, 0, 10);
  curve(0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0);
  beginShape();
  vertex(0, 0);
  bezierVertex(10, 0, 10, 10, 0, 10);
  quadraticVertex(-5, 5, 0, 0);
  endShape(CLOSE);
  beginShape();
  for (int i = 0; i < 6; i++) curveVertex(i * 5.0f, (i % 2) * 5.0f);
  endShape();
  channels += bezierPoint(0, 1, 2, 3, 0.5f) + bezierTangent(0, 1, 2, 3, 0.5f) + curvePoint(0, 1, 2, 3, 0.5f) +
              curveTangent(0, 1, 2, 3, 0.5f);
  hint(DISABLE_DEPTH_TEST);
  hint(ENABLE_DEPTH_TEST);
  hint(DISABLE_DEPTH_MASK);
  hint(ENABLE_DEPTH_MASK);
  channels += screenX(1, 2) + screenY(1, 2) + screenX(1, 2, 3) + screenY(1, 2, 3) + screenZ(1, 2, 3) +
              modelX(1, 2, 3) + modelY(1, 2, 3) + modelZ(1, 2, 3);
  loadPixels();
  pixels[0] = get(1, 1);
  updatePixels();
  set(2, 2, color(255));
  channels += pixels.length;
  PVector p(1, 2, 3);
  p.add(PVector::random2D()).mult(2).normalize();
  channels += p.mag() + PVector::angleBetween(p, PVector::random3D()) + noise(0.5f) + noise(1, 2) + noise(1, 2, 3) +
              randomGaussian() + round(2.5f) + float(second() + minute() + hour() + day() + month() + year() > 0);
  noiseDetail(4);
  noiseDetail(4, 0.5f);
  noiseSeed(3);
  popStyle();
  if (frameCount == 7 && !(channels > 0)) println("issue 18 tour bad");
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
    println(frameRate > 0, str(1.5f), nf(3.14159f, 0, 2), nfs(2, 3), nfp(1.5f, 0, 1), nfc(1234), nfc(1.5f, 2), nf(2.0f));
    println(double(millis()));
    print(std::string(keyIsPressed || mouseIsPressed || keyPressed || mousePressed || key == CODED || keyCode == UP || mouseButton == LEFT ? "input?\n" : "no input\n"));
    print(1, 2.5f);
    println();
    saveFrame("tour-####.png");
    noLoop();
    loop();
    redraw();
    exit();
  }
}
