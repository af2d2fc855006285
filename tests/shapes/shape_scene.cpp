// shape_scene.cpp - one beginShape()/line()/point() scene per case, for test_shape_pixels.cpp.
//
// The case is the environment variable SHAPE_CASE (read in setup()); the sketch is 200x150,
// single-sampled (noSmooth()) so that each pixel is its centre's value, as the hand-computed
// expectations in the test assume. Processing coordinates: pixel (i, j) has its centre at
// (i + 0.5, j + 0.5) with the default camera, for points on the z = 0 plane.
#include <cmath>
#include <cstdlib>
#include <string>

#include "processing.h"

static std::string sceneCase;

void setup() {
  size(200, 150);
  noSmooth();
  const char* c = std::getenv("SHAPE_CASE");
  sceneCase = c ? c : "";
}

// A quad from (x0, y0) to (x1, y1), clockwise on screen (front-facing), auto normals (+z).
static void quad(float x0, float y0, float x1, float y1) {
  beginShape(QUADS);
  vertex(x0, y0);
  vertex(x1, y0);
  vertex(x1, y1);
  vertex(x0, y1);
  endShape();
}

// shadingMethod and specularModel from the case name's suffix "_<method>_<model>".
static void methodFromName() {
  size_t u = sceneCase.rfind('_');
  size_t u2 = sceneCase.rfind('_', u - 1);
  if (u == std::string::npos || u2 == std::string::npos) return;
  shadingMethod(std::atoi(sceneCase.substr(u2 + 1, u - u2 - 1).c_str()));
  specularModel(std::atoi(sceneCase.substr(u + 1).c_str()));
}

static bool starts(const char* prefix) { return sceneCase.rfind(prefix, 0) == 0; }

// Every bad call the shape API can meet, each frame: one message per cause in all.
static void badInput() {
  vertex(1, 2);                 // outside beginShape()
  endShape();                   // without beginShape()
  beginShape();
  beginShape(TRIANGLES);        // nested: the first one is dropped
  vertex(NAN, 0, 0);            // left out
  vertex(10, 10);
  vertex(20, 10);
  endShape();                   // TRIANGLES with 2 vertices: nothing drawn
  beginShape(12345);            // not a kind: POLYGON
  endShape();                   // POLYGON with 0 vertices
  normal(0, 0, 0);              // ignored
  normal(NAN, 1, 0);            // ignored (the same cause)
  strokeWeight(-1);             // ignored
  strokeWeight(NAN);            // ignored (the same cause)
  strokeWeight(1e9f);           // 1024
  strokeWeight(1);
  popStyle();                   // without pushStyle()
  applyMatrix(NAN, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);  // ignored
  line(0, 0, NAN, 10, 10, 0);   // not drawn
  point(INFINITY, 0);           // not drawn
}

void draw() {
  background(32);
  noStroke();
  strokeWeight(1);
  strokeCap(ROUND);
  fill(200, 120, 80);
  if (sceneCase == "unlit_quad") {
    quad(40, 30, 160, 120);
  } else if (starts("lit_quad")) {  // lit_quad_<method>_<model>: one directional + ambient light
    methodFromName();
    ambientLight(30, 30, 30);
    directionalLight(255, 255, 255, 0.3f, -0.4f, -0.866f);
    quad(40, 30, 160, 120);
  } else if (starts("ccw_quad")) {  // the same quad wound counter-clockwise: a back face
    methodFromName();
    ambientLight(30, 30, 30);
    directionalLight(255, 255, 255, 0.3f, -0.4f, -0.866f);
    beginShape(QUADS);
    vertex(40, 30);
    vertex(40, 120);
    vertex(160, 120);
    vertex(160, 30);
    endShape();
  } else if (sceneCase == "lights_polygon") {  // lights(): a face toward the camera shows k_d
    lights();
    beginShape();  // a concave L
    vertex(40, 30);
    vertex(160, 30);
    vertex(160, 60);
    vertex(80, 60);
    vertex(80, 120);
    vertex(40, 120);
    endShape(CLOSE);
  } else if (sceneCase == "rgb_unlit" || sceneCase == "rgb_lit") {  // Gouraud: the centroid is the mean
    if (sceneCase == "rgb_lit") lights();
    beginShape(TRIANGLES);
    fill(255, 0, 0);
    vertex(60.5f, 40.5f);
    fill(0, 255, 0);
    vertex(140.5f, 60.5f);
    fill(0, 0, 255);
    vertex(100.5f, 140.5f);
    endShape();
  } else if (starts("line_")) {  // line_<w>: horizontal, lit scene (strokes stay unlit)
    int w = std::atoi(sceneCase.substr(5).c_str());
    lights();
    stroke(255, 0, 0);
    strokeWeight(float(w));
    float y = 75 + (w % 2 ? 0.5f : 0.0f);  // the line's edges fall between pixel centres
    line(30, y, 170, y);
    line(100, 10, 0, 100, 40, 0);  // a vertical one, 3D form
    line(20, 100, 60, 140);        // a diagonal one (45 degrees)
  } else if (sceneCase == "points" || sceneCase == "points_square") {
    lights();
    if (sceneCase == "points_square") strokeCap(SQUARE);
    stroke(0, 255, 0);
    point(50.5f, 40.5f);        // weight 1: one pixel
    strokeWeight(10);
    point(120, 80, 0);          // a disc of diameter 10 (strokeCap ROUND)
  } else if (sceneCase == "outline") {  // POLYGON edges, CLOSE closes the outline
    stroke(255);
    strokeWeight(2);
    noFill();
    beginShape();
    vertex(40, 30);
    vertex(160, 30);
    vertex(160, 120);
    endShape(CLOSE);
  } else if (sceneCase == "outline_open") {
    stroke(255);
    strokeWeight(2);
    noFill();
    beginShape();
    vertex(40, 30);
    vertex(160, 30);
    vertex(160, 120);
    endShape();
  } else if (sceneCase == "projective" || sceneCase == "projective_ref") {
    // applyMatrix() with a bottom row (0, 0, 0, 2): the homogeneous point (x, y, z, 2) is
    // (x, y, z) / 2, the same as scale(0.5); drawn on the GPU (not batched, see gl_immediate.h).
    translate(100, 75, 0);
    if (sceneCase == "projective") applyMatrix(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2);
    else scale(0.5f);
    quad(-100, -80, 100, 80);
  } else if (starts("rot_")) {  // rot_ref / rot_apply / rot_none: a lit, turned quad
    lights();
    if (sceneCase == "rot_ref") {
      translate(100, 75, 0);
      rotateY(0.7f);
      rotateZ(0.3f);
    } else if (sceneCase == "rot_apply") {
      float cy = std::cos(0.7f), sy = std::sin(0.7f), cz = std::cos(0.3f), sz = std::sin(0.3f);
      // translate(100, 75, 0) * rotateY(0.7) * rotateZ(0.3), written out row by row
      applyMatrix(cy * cz, -cy * sz, sy, 100,
                  sz, cz, 0, 75,
                  -sy * cz, sy * sz, cy, 0,
                  0, 0, 0, 1);
    } else {
      translate(100, 75, 0);
    }
    quad(-50, -40, 50, 40);
  } else if (starts("vanish")) {  // vanish_<method>_0: normals +z on the left, -z on the right
    methodFromName();
    fill(200);
    ambientLight(50, 50, 50);
    directionalLight(255, 255, 255, 0, 0, -1);
    beginShape(QUADS);
    normal(0, 0, 1);
    vertex(40.5f, 30);
    normal(0, 0, -1);
    vertex(160.5f, 30);
    vertex(160.5f, 120);
    normal(0, 0, 1);
    vertex(40.5f, 120);
    endShape();
    beginShape(TRIANGLES);  // a triangle whose normals (+z, -z, 0-length sum) cancel at its centre
    normal(0, 0, 1);
    vertex(20, 125);
    normal(0, 0, -1);
    vertex(60, 125);
    normal(0, 0, 1);
    vertex(40, 145);
    endShape();
  } else if (starts("flatnormal")) {  // flatnormal_<method>_0: every normal flattened to zero
    methodFromName();
    fill(200);
    ambientLight(50, 50, 50);
    directionalLight(255, 255, 255, 0, 0, -1);
    scale(1, 1, 0);     // the normal matrix is diag(0, 0, 1): (1, 0, 0) becomes (0, 0, 0)
    beginShape(QUADS);  // (a normal() before beginShape() would leave auto normals on)
    normal(1, 0, 0);    // a valid normal() call
    vertex(40, 30);
    vertex(160, 30);
    vertex(160, 120);
    vertex(40, 120);
    endShape();
  } else if (starts("degenerate")) {  // degenerate_<method>_0: nothing may be drawn
    methodFromName();
    lights();
    fill(255);
    beginShape(TRIANGLES);
    vertex(50, 50); vertex(100, 50); vertex(150, 50);      // collinear
    vertex(80, 80); vertex(80, 80); vertex(80, 80);        // one point three times
    vertex(20, 20, 5); vertex(40, 40, 10); vertex(60, 60, 15);  // collinear in depth
    endShape();
    beginShape(TRIANGLE_STRIP);
    vertex(10, 10); vertex(10, 10); vertex(30, 30); vertex(50, 50);
    endShape();
    beginShape();  // a polygon with no area
    vertex(10, 140); vertex(100, 140); vertex(190, 140); vertex(100, 140);
    endShape(CLOSE);
  } else if (starts("batch_")) {  // batch_joined / batch_split: overlapping outlined quads
    lights();
    stroke(255);
    strokeWeight(3);
    for (int i = 0; i < 3; i++) {
      // batch_split changes shininess between shapes: no light has a specular colour, so the
      // picture is the same, but each shape then needs its own draw (different uniforms).
      if (sceneCase == "batch_split") shininess(float(1 + i));
      pushMatrix();
      translate(30.0f * i, 20.0f * i, 0);
      rotateZ(0.2f * i);
      fill(80 * i, 200 - 60 * i, 120);
      quad(40, 20, 120, 90);
      popMatrix();
    }
  } else if (sceneCase == "bad_input") {
    badInput();
    quad(40, 30, 160, 120);  // the sketch goes on: this one is drawn
  }
}
