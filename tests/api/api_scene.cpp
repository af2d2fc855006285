// api_scene.cpp - the scenes of test_api_pixels.cpp: frame N draws case N of api_cases.h.
//
// 200x150, single-sampled (noSmooth()) so that a pixel is its centre's value. Every frame
// starts from Processing's defaults (colour mode, modes, hints), so the cases do not depend
// on each other. Pixel (i, j) has its centre at (i + 0.5, j + 0.5) on the z = 0 plane.
#include <string>

#include "api_cases.h"
#include "processing.h"

void setup() {
  size(200, 150, P3D);
  noSmooth();
}

// One white directional light towards (0.3, -0.4, -0.866) and an ambient 30: the light the
// tests compute by hand (test_api_pixels.cpp litLevel()).
static void testLight() {
  ambientLight(30, 30, 30);
  directionalLight(255, 255, 255, 0.3f, -0.4f, -0.866f);
}

static void defaults() {
  colorMode(RGB, 255);
  rectMode(CORNER);
  ellipseMode(CENTER);
  hint(ENABLE_DEPTH_TEST);
  hint(ENABLE_DEPTH_MASK);
  hint(DISABLE_DEPTH_SORT);
  noStroke();
  fill(200, 120, 80);
  background(32);
}

void draw() {
  defaults();
  const std::string c = apiCaseName(frameCount);
  if (c == "rect_unlit") {
    rect(40, 30, 120, 90);
  } else if (c == "rect_center") {
    rectMode(CENTER);
    rect(100, 75, 120, 90);
  } else if (c == "rect_corners") {
    rectMode(CORNERS);
    rect(160, 120, 40, 30);  // reversed corners: PGraphics swaps them
  } else if (c == "rect_radius") {
    rectMode(RADIUS);
    rect(100, 75, 60, 45);
  } else if (c == "rect_lit") {
    testLight();
    rect(40, 30, 120, 90);
  } else if (c == "square_stroke") {
    stroke(255, 0, 0);
    strokeWeight(1);
    square(60, 40, 70);
  } else if (c == "rect_rounded") {
    rect(40, 30, 120, 90, 30);
  } else if (c == "ellipse_unlit") {
    ellipse(100, 75, 100, 60);
  } else if (c == "ellipse_lit") {
    testLight();
    ellipse(100, 75, 100, 60);
  } else if (c == "circle_corner") {
    ellipseMode(CORNER);
    circle(50, 25, 100);
  } else if (c == "arc_pie") {
    arc(100, 75, 100, 100, 0, HALF_PI, PIE);
  } else if (c == "arc_negative") {  // -PI/2 .. 0: the upper right quarter
    arc(100, 75, 100, 100, -HALF_PI, 0, PIE);
  } else if (c == "triangle") {
    triangle(40, 120, 100, 30, 160, 120);
  } else if (c == "quad") {
    quad(40, 30, 160, 30, 160, 120, 40, 120);
  } else if (c == "hsb_fill") {
    colorMode(HSB, 360, 100, 100);
    fill(120, 100, 100);  // pure green
    rect(0, 0, 100, 150);
    fill(240, 50, 100);   // (127, 127, 255)
    rect(100, 0, 100, 150);
  } else if (c == "rgb1_fill") {
    colorMode(RGB, 1);
    fill(1, 0.5f, 0);
    rect(0, 0, 200, 150);
  } else if (c == "hex_background") {
    background(0xFF336699);
  } else if (c == "background_alpha") {
    background(200, 0);  // the alpha is ignored: opaque 200
  } else if (c == "hex_fill_alpha") {
    background(0);
    fill(0x80FF0000);  // red at alpha 128 over black: 128
    rect(0, 0, 200, 150);
  } else if (c == "depth_default") {
    fill(255, 0, 0);
    translate(0, 0, 50);
    rect(50, 40, 100, 70);  // near
    translate(0, 0, -100);
    fill(0, 0, 255);
    rect(30, 20, 140, 110);  // far, drawn later: hidden where the near one is
  } else if (c == "depth_disabled") {
    fill(255, 0, 0);
    translate(0, 0, 50);
    rect(50, 40, 100, 70);
    hint(DISABLE_DEPTH_TEST);
    translate(0, 0, -100);
    fill(0, 0, 255);
    rect(30, 20, 140, 110);  // drawn over everything
  } else if (c == "depth_mask") {
    hint(DISABLE_DEPTH_MASK);
    fill(255, 0, 0);
    translate(0, 0, 50);
    rect(50, 40, 100, 70);  // tested but not written
    hint(ENABLE_DEPTH_MASK);
    translate(0, 0, -100);
    fill(0, 0, 255);
    rect(30, 20, 140, 110);  // nothing in the depth buffer to hide it
  } else if (c == "pixels_gradient") {
    loadPixels();
    for (int y = 0; y < height; y++)
      for (int x = 0; x < width; x++) pixels[x + y * width] = color(x, y, 100);
    updatePixels();
    fill(255);
    rect(90, 65, 20, 20);  // drawn after updatePixels(): on top
  } else if (c == "pixels_set_get") {
    fill(255, 0, 0);
    rect(0, 0, 100, 150);
    color got = get(50, 75);  // red
    set(150, 75, got);        // one red pixel on the background
    set(-1, 5, color(255));   // outside: ignored
    if (get(150, 75) != got || red(get(10, 10)) != 255 || get(500, 5) != 0u) background(255, 0, 255);
  } else if (c == "depth_sort" || c == "depth_unsorted") {
    if (c == "depth_sort") hint(ENABLE_DEPTH_SORT);
    fill(255, 0, 0, 128);  // the near, see-through one first ...
    translate(0, 0, 20);
    rect(60, 45, 80, 60);
    translate(0, 0, -40);
    fill(0, 0, 255);  // ... then the far, opaque one
    rect(40, 30, 120, 90);
  } else if (c == "bezier_fill") {
    bezier(40, 30, 180, 30, 180, 120, 40, 120);
  }
}
