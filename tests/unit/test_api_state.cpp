// test_api_state.cpp - issue 18's API against a recording renderer (no GL): the Java names
// that are both variable and callback, the input callbacks, colour modes down to what a
// DrawCall carries, the 2D primitives' geometry, hints, styles, pixels[] and coordinates.
// Expected values are worked out by hand from Processing's definitions (the comments say how).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/depth_sort.h"
#include "core/event_record.h"
#include "core/events_file.h"
#include "processing.h"
#include "recording_renderer.h"

using namespace p3d;

// The optional callbacks that processing.h declares weak: this test program defines them, as a
// sketch would, and they log what they received.
namespace {
std::vector<std::string> gCalls;
}
void mouseClicked() { gCalls.push_back("clicked " + std::to_string(mouseX)); }
void mouseWheel(MouseEvent e) { gCalls.push_back("wheel " + std::to_string(e.getCount()) + " at " + std::to_string(e.getX())); }

namespace {

InputEvent mouseEvent(EventType t, int x, int y, int button = LEFT) {
  InputEvent e;
  e.type = t;
  e.x = x, e.y = y, e.button = button;
  return e;
}

int pressedCalls = 0;
void countPress() { pressedCalls++; }

const DrawCall& last(fake::RecordingRenderer* rec) { return rec->draws.back(); }

glm::vec3 vertexAt(const DrawCall& dc, size_t i) {
  const auto& p = dc.immediate->fill.positions;
  return {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
}

}  // namespace

TEST(ApiNames, MousePressedIsBothTheVariableAndTheCallback) {
  fake::freshSketch();
  pressedCalls = 0;
  ctx().callbacks.mousePressed = countPress;  // what the runner installs: the sketch's mousePressed()
  EXPECT_FALSE(mousePressed);
  deliver(mouseEvent(EventType::MousePress, 5, 6));
  EXPECT_TRUE(mousePressed);  // the variable, as `if (mousePressed)` reads it
  EXPECT_TRUE(mouseIsPressed);  // the p5.js name: the same variable
  EXPECT_EQ(&mouseIsPressed, &mousePressed);
  EXPECT_EQ(pressedCalls, 1);
  deliver(mouseEvent(EventType::MouseRelease, 5, 6));
  EXPECT_FALSE(mousePressed);
  // keyPressed likewise
  InputEvent k;
  k.type = EventType::KeyDown;
  ASSERT_TRUE(keyFromName("a", k.key, k.keyCode));
  deliver(k);
  EXPECT_TRUE(keyPressed);
  EXPECT_EQ(&keyIsPressed, &keyPressed);
  k.type = EventType::KeyUp;
  deliver(k);
  EXPECT_FALSE(keyPressed);
}

TEST(ApiNames, FrameRateIsTheVariableAndTheSetter) {
  fake::freshSketch();
  ctx().frameTimeAvg = 1.0 / 60;
  ctx().beginFrame();
  EXPECT_FLOAT_EQ(frameRate, 60.0f);  // PApplet's frameRate variable
  EXPECT_EQ(frameRate(), frameRate);  // the old getter still reads it
  frameRate(30);                      // the setter
  EXPECT_EQ(ctx().targetFps, 30.0f);
  ctx().frameTimeAvg = 1.0 / 30;
  ctx().beginFrame();
  EXPECT_FLOAT_EQ(frameRate, 30.0f);
}

TEST(ApiNames, PixelDensityIsTheVariableAndTheSetter) {
  fake::freshSketch(300, 200);
  EXPECT_EQ(pixelDensity, 1);
  EXPECT_EQ(pixelWidth, 300);
  EXPECT_EQ(pixelHeight, 200);
  pixelDensity(displayDensity());  // 1: silent
  EXPECT_EQ(warnCount("pixelDensity:value"), 0);
  pixelDensity(2);  // drawn at 1, said once
  EXPECT_EQ(pixelDensity, 1);
  EXPECT_EQ(warnCount("pixelDensity:value"), 1);
}

TEST(ApiNames, MouseClickedAfterAClickNotAfterADrag) {
  fake::freshSketch();
  gCalls.clear();
  deliver(mouseEvent(EventType::MousePress, 10, 10));
  deliver(mouseEvent(EventType::MouseRelease, 10, 10));
  deliver(mouseEvent(EventType::MousePress, 20, 10));
  deliver(mouseEvent(EventType::MouseMove, 30, 10));  // a drag
  deliver(mouseEvent(EventType::MouseRelease, 30, 10));
  ASSERT_EQ(gCalls.size(), 1u);
  EXPECT_EQ(gCalls[0], "clicked 10");
}

TEST(ApiNames, MouseWheelGetsTheNotches) {
  fake::freshSketch();
  gCalls.clear();
  deliver(mouseEvent(EventType::MouseMove, 42, 7));
  InputEvent w;
  w.type = EventType::MouseWheel;
  w.wheel = -3;  // three notches away from the user
  deliver(w);
  ASSERT_EQ(gCalls.size(), 1u);
  EXPECT_EQ(gCalls[0], "wheel -3 at 42");
  // the events file and --record know it
  std::vector<ScheduledEvent> ev;
  std::string err;
  ASSERT_TRUE(parseEvents("4 wheel 2\n", "ev.txt", ev, err)) << err;
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].frame, 4);
  EXPECT_EQ(ev[0].event.type, EventType::MouseWheel);
  EXPECT_EQ(ev[0].event.wheel, 2);
  EXPECT_EQ(EventRecorder::format(ev[0].event, 0, 0), "wheel 2");
  EXPECT_FALSE(parseEvents("4 wheel up\n", "ev.txt", ev, err));
  EXPECT_NE(err.find("wheel needs a whole number"), std::string::npos) << err;
}

TEST(ApiColour, FillInEveryModeBecomesTheEightBitMaterial) {
  auto* rec = fake::freshSketch();
  colorMode(HSB, 360, 100, 100);
  fill(120, 100, 100);  // green
  box(10);
  EXPECT_EQ(last(rec).material.fill, glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(last(rec).material.ambient, glm::vec3(0, 1, 0));  // ambient follows the fill
  colorMode(RGB, 1);
  fill(0.5f);  // 0.5 -> (int)(127.5) = 127: 8 bits, truncated, as P3D keeps fillColor
  box(10);
  EXPECT_EQ(last(rec).material.fill.r, 127 / 255.0f);
  fill(1, 0.25f, 0, 0.5f);
  specular(1, 1, 1);
  emissive(0.2f);
  box(10);
  const Material& m = last(rec).material;
  EXPECT_EQ(m.fill, glm::vec4(1, 63 / 255.0f, 0, 127 / 255.0f));
  EXPECT_EQ(m.specular, glm::vec3(1));
  EXPECT_EQ(m.emissive, glm::vec3(51 / 255.0f));  // (int)(255 * 0.2f) = 51
  colorMode(RGB, 255);
  fill(0xFF336699);  // a hex literal: the colour as is
  box(10);
  EXPECT_EQ(last(rec).material.fill, glm::vec4(0x33 / 255.0f, 0x66 / 255.0f, 0x99 / 255.0f, 1));
  color c = color(10, 20, 30);
  stroke(c);
  box(10);
  EXPECT_EQ(last(rec).material.stroke, glm::vec4(10 / 255.0f, 20 / 255.0f, 30 / 255.0f, 1));
}

TEST(ApiColour, LightColoursKeepFloatsInTheColourMode) {
  fake::freshSketch();
  colorMode(RGB, 1);
  ambientLight(0.25f, 0.5f, 0.75f);  // floats, not 8 bits: 0.25 exactly
  pointLight(0.1f, 0.2f, 0.3f, 0, 0, 0);
  const LightSet& l = ctx().state.lights;
  EXPECT_EQ(l.light[0].ambient, glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(l.light[1].diffuse, glm::vec3(0.1f, 0.2f, 0.3f));
  // lights() is half of each maximum read in RGB, whatever the mode: always 0.5
  colorMode(HSB, 360, 100, 100);
  lights();
  EXPECT_EQ(ctx().state.lights.light[0].ambient, glm::vec3(0.5f));
  EXPECT_EQ(ctx().state.lights.light[1].diffuse, glm::vec3(0.5f));
  EXPECT_EQ(ctx().state.colorMode.mode, HSB);  // and the mode is back
  lightSpecular(0, 0, 100);  // HSB: white
  EXPECT_EQ(ctx().state.currentLightSpecular, glm::vec3(1));
}

TEST(ApiColour, BackgroundIsOpaqueAndUnquantised) {
  fake::freshSketch();
  colorMode(RGB, 1);
  background(0.5f, 0.25f);  // the alpha is ignored (the canvas is opaque)
  EXPECT_EQ(ctx().state.backgroundColor, glm::vec4(0.5f, 0.5f, 0.5f, 1));
}

TEST(ApiColour, BadColourInputGivesOneMessageEach) {
  fake::freshSketch();
  colorMode(RGB, 0);  // max 0: ignored
  colorMode(RGB, -5, 1, 1);
  colorMode(RGB, NAN);
  EXPECT_EQ(warnCount("colorMode:max"), 3);
  EXPECT_EQ(ctx().state.colorMode.x, 255.0f);  // unchanged
  colorMode(7, 255);
  EXPECT_EQ(warnCount("colorMode:mode"), 1);
  fill(NAN, 3, 4);
  EXPECT_EQ(ctx().state.material.fill.r, 0.0f);  // NaN counts as 0
  EXPECT_EQ(warnCount("fill:nan"), 1);
  fill(300);  // a packed colour with alpha 0: drawn invisible, as in Processing, and said once
  EXPECT_EQ(ctx().state.material.fill.a, 0.0f);
  EXPECT_EQ(warnCount("fill:packed"), 1);
  fill(color(0, 0, 100, 0));  // 0x00000064 read back as the grey level 100: said once
  EXPECT_EQ(ctx().state.material.fill, glm::vec4(100 / 255.0f, 100 / 255.0f, 100 / 255.0f, 1));
  EXPECT_EQ(warnCount("fill:grayColor"), 1);
}

TEST(ApiShapes, EllipseIsAFanOfP3DsPointCountWithThePerimeterStroked) {
  auto* rec = fake::freshSketch(400, 300);
  stroke(255);
  normal(0.6f, 0, 0.8f);  // primitives take the current normal
  ellipse(200, 150, 100, 60);
  const DrawCall& dc = last(rec);
  // box (150, 120)-(250, 180) on screen: |diagonal| = 116.6 -> (int)(2 pi 116.6 / 10) = 73
  const int n = 73;
  ASSERT_EQ(dc.immediate->fill.positions.size(), size_t(3 * (n + 2)));  // centre, n points, the first again
  EXPECT_EQ(vertexAt(dc, 0), glm::vec3(200, 150, 0));
  EXPECT_EQ(vertexAt(dc, 1), glm::vec3(250, 150, 0));  // angle 0: (x + w/2, y)
  EXPECT_EQ(dc.immediate->fill.triangles.size(), size_t(3 * n));
  for (size_t i = 0; i < dc.immediate->fill.normals.size(); i += 3)
    ASSERT_EQ(dc.immediate->fill.normals[i], 0.6f);
  EXPECT_EQ(dc.immediate->segmentCount(), n);  // the perimeter only, closed
  // a big one gets 200 points, a tiny one 20
  ellipse(200, 150, 1000, 1000);
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * 202));
  ellipse(200, 150, 2, 2);
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * 22));
}

TEST(ApiShapes, RectsAndTheirModes) {
  auto* rec = fake::freshSketch(400, 300);
  rect(10, 20, 30, 40);
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(10, 20, 0));
  EXPECT_EQ(vertexAt(last(rec), 2), glm::vec3(40, 60, 0));
  rectMode(CENTER);
  rect(10, 20, 30, 40);
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(-5, 0, 0));
  rectMode(RADIUS);
  rect(10, 20, 30, 40);
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(-20, -20, 0));
  rectMode(CORNERS);
  rect(40, 60, 10, 20);  // swapped so x1 <= x2
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(10, 20, 0));
  rectMode(CORNER);
  rect(0, 0, 100, 80, 10);  // four quadratic corners of bezierDetail 20: 4 x (1 + 20) points
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * 84));
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(90, 0, 0));  // starts at the top right (x2 - r, y1)
  rect(0, 0, 100, 80, 200);  // radii clamp to half the shorter side (40)
  EXPECT_EQ(vertexAt(last(rec), 0), glm::vec3(60, 0, 0));
  const size_t draws = rec->draws.size();
  rect(0, 0, NAN, 10);  // not drawn, one message
  rect(0, 0, 10, 10, -3);  // negative radius: drawn square-cornered, one message
  EXPECT_EQ(rec->draws.size(), draws + 1);
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * 4));
  EXPECT_EQ(warnCount("rect:nonfinite"), 1);
  EXPECT_EQ(warnCount("rect:radius"), 1);
  rectMode(12);
  EXPECT_EQ(warnCount("rectMode:mode"), 1);
}

TEST(ApiShapes, ArcModesAndAngles) {
  auto* rec = fake::freshSketch(400, 300);
  stroke(0);
  arc(200, 150, 100, 100, 0, HALF_PI, PIE);
  const DrawCall& pie = last(rec);
  // 100x100: |diagonal| 141.4 -> 88 points, a LUT step of 720 / 88 = 8 (int) entries; a
  // quarter is 180 entries: 0, 8, ..., 176, 180: 24 points after the centre
  EXPECT_EQ(pie.immediate->fill.positions.size(), size_t(3 * 25));
  EXPECT_EQ(vertexAt(pie, 0), glm::vec3(200, 150, 0));
  EXPECT_EQ(pie.immediate->segmentCount(), 25);  // centre -> arc, 23 along, arc -> centre
  arc(200, 150, 100, 100, 0, HALF_PI);  // the default: the outline is the arc alone
  EXPECT_EQ(last(rec).immediate->segmentCount(), 23);
  arc(200, 150, 100, 100, 0, HALF_PI, OPEN);  // OPEN: the centre moves to the chord's middle
  EXPECT_NEAR(vertexAt(last(rec), 0).x, 225, 1e-4);
  EXPECT_NEAR(vertexAt(last(rec), 0).y, 175, 1e-4);
  const size_t draws = rec->draws.size();
  arc(200, 150, 100, 100, 1, 1);  // empty: nothing
  arc(200, 150, 100, 100, 2, 1);  // reversed: nothing (PGraphics.arc)
  EXPECT_EQ(rec->draws.size(), draws);
  arc(200, 150, 100, 100, -1e30f, 0);  // far negative start: no endless loop
  EXPECT_EQ(rec->draws.size(), draws + 1);
}

TEST(ApiShapes, CurvesInBeginShape) {
  auto* rec = fake::freshSketch(400, 300);
  noStroke();
  bezierDetail(10);
  beginShape();
  vertex(0, 0);
  bezierVertex(50, 0, 50, 50, 0, 50);
  endShape();
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * 11));
  curveDetail(4);
  beginShape();
  curveVertex(0, 0);
  curveVertex(10, 0);
  curveVertex(10, 10);
  curveVertex(0, 10);
  curveVertex(0, 20);
  endShape();
  EXPECT_EQ(last(rec).immediate->fill.positions.size(), size_t(3 * (1 + 4 + 4)));
  const size_t draws = rec->draws.size();
  beginShape(TRIANGLES);
  vertex(0, 0);
  bezierVertex(1, 1, 2, 2, 3, 3);  // POLYGON only: ignored, one message
  endShape();
  beginShape();
  quadraticVertex(1, 1, 2, 2);  // needs a vertex first
  endShape();
  EXPECT_EQ(rec->draws.size(), draws);
  EXPECT_EQ(warnCount("bezierVertex:kind"), 1);
  EXPECT_EQ(warnCount("quadraticVertex:first"), 1);
  bezierDetail(0);  // would divide by zero: 1, one message
  EXPECT_EQ(ctx().state.bezierDetail, 1);
  EXPECT_EQ(warnCount("bezierDetail:range"), 1);
}

TEST(ApiShapes, HintsTravelOnEveryDrawCall) {
  auto* rec = fake::freshSketch();
  rect(0, 0, 10, 10);
  EXPECT_TRUE(last(rec).depthTest);
  EXPECT_TRUE(last(rec).depthWrite);
  hint(DISABLE_DEPTH_TEST);
  sphere(10);
  EXPECT_FALSE(last(rec).depthTest);
  hint(DISABLE_DEPTH_MASK);
  line(0, 0, 10, 10);
  EXPECT_FALSE(last(rec).depthWrite);
  hint(ENABLE_DEPTH_TEST);
  hint(ENABLE_DEPTH_MASK);
  box(5);
  EXPECT_TRUE(last(rec).depthTest && last(rec).depthWrite);
  ctx().endFrame();
  hint(DISABLE_DEPTH_TEST);
  ctx().beginFrame();  // hints persist across frames, as Processing's hints[]
  box(5);
  EXPECT_FALSE(last(rec).depthTest);
  hint(12345);
  EXPECT_EQ(warnCount("hint:unknown"), 1);
}

TEST(ApiShapes, PushStyleKeepsModesAndColourMode) {
  fake::freshSketch();
  pushStyle();
  colorMode(HSB, 100);
  rectMode(CENTER);
  ellipseMode(CORNER);
  strokeJoin(BEVEL);
  popStyle();
  EXPECT_EQ(ctx().state.colorMode.mode, RGB);
  EXPECT_EQ(ctx().state.colorMode.x, 255.0f);
  EXPECT_EQ(ctx().state.rectMode, CORNER);
  EXPECT_EQ(ctx().state.ellipseMode, CENTER);
  EXPECT_EQ(ctx().state.strokeJoin, MITER);
}

TEST(ApiPixels, LoadUpdateGetSetThroughTheRenderer) {
  auto* rec = fake::freshSketch(4, 3);
  rec->picture.width = 4;
  rec->picture.height = 3;
  rec->picture.rgba.assign(4 * 3 * 4, 0);
  for (int i = 0; i < 12; i++) rec->picture.rgba[size_t(4 * i)] = uint8_t(i), rec->picture.rgba[size_t(4 * i + 3)] = 255;
  loadPixels();
  ASSERT_EQ(pixels.length, 12);
  EXPECT_EQ(uint32_t(pixels[5]), 0xFF050000u);  // red 5: row 1, column 1
  pixels[0] = color(0, 255, 0);
  updatePixels();
  EXPECT_EQ(rec->pixelWrites, 1);
  EXPECT_EQ(rec->picture.rgba[1], 255);
  EXPECT_EQ(get(1, 1).value, 0xFF050000u);
  set(3, 2, 0x00FFFFFF);  // stored opaque (the canvas's format is RGB)
  EXPECT_EQ(get(3, 2).value, 0xFFFFFFFFu);
  EXPECT_EQ(rec->pixelWrites, 1);  // not yet written ...
  box(1);                          // ... until the next drawing
  EXPECT_EQ(rec->pixelWrites, 2);
  EXPECT_EQ(get(-1, 0).value, 0u);  // outside: 0, silently
  EXPECT_EQ(uint32_t(pixels[12]), 0u);  // out of range: 0, one message
  pixels[-1] = color(255);
  EXPECT_EQ(warnCount("pixels:range"), 2);
}

TEST(ApiCoordinates, ScreenAndModelAsP3D) {
  fake::freshSketch(400, 300);
  // the default camera shows the z = 0 plane pixel for pixel
  EXPECT_NEAR(screenX(10, 20), 10, 1e-3);
  EXPECT_NEAR(screenY(10, 20), 20, 1e-3);
  EXPECT_NEAR(screenX(200, 150, 0), 200, 1e-3);
  // a point moved towards the eye by z: scaled about the centre by cz / (cz - z), where
  // cz = (300 / 2) / tan(30 degrees) = 259.81
  const double cz = 150 / std::tan(M_PI / 6);
  EXPECT_NEAR(screenX(300, 150, 100), 200 + 100 * cz / (cz - 100), 1e-2);
  EXPECT_NEAR(screenY(200, 50, -100), 150 - 100 * cz / (cz + 100), 1e-2);
  // screenZ: the depth of the z = 0 plane, (ndc + 1) / 2 with near cz / 10 and far 10 cz
  const double n = cz / 10, f = cz * 10, d = cz;
  const double ndc = ((f + n) / (f - n) * d - 2 * f * n / (f - n)) / d;
  EXPECT_NEAR(screenZ(0, 0, 0), (ndc + 1) / 2, 1e-6);
  // modelX/Y/Z undo the camera: the world position of the current origin
  translate(10, 20, 30);
  rotateY(HALF_PI);
  EXPECT_NEAR(modelX(0, 0, 0), 10, 1e-3);
  EXPECT_NEAR(modelY(0, 0, 0), 20, 1e-3);
  EXPECT_NEAR(modelZ(0, 0, 0), 30, 1e-3);
  EXPECT_NEAR(modelZ(5, 0, 0), 25, 1e-3);  // x turned onto -z
}

TEST(ApiDepthSort, TrianglesBackToFront) {
  // Two overlapping triangles on screen, the near one (z = -100 in eye space) first: sorted, the
  // far one (z = -300) comes first. Perspective of the default 400x300 sketch.
  fake::freshSketch(400, 300);
  const glm::mat4 P = ctx().state.projection;
  Mesh m;
  m.positions = {-50, -50, -100, 50, -50, -100, 0, 50, -100,    // near
                 -80, -80, -300, 80, -80, -300, 0, 80, -300};   // far
  m.triangles = {0, 1, 2, 3, 4, 5};
  depthSortTriangles(m, P);
  EXPECT_EQ(m.triangles, (std::vector<uint32_t>{3, 4, 5, 0, 1, 2}));
  // Apart on screen, they stay in farthest-first order of their nearest points.
  Mesh apart;
  apart.positions = {100, 0, -300, 120, 0, -300, 110, 20, -300,  -120, 0, -100, -100, 0, -100, -110, 20, -100};
  apart.triangles = {3, 4, 5, 0, 1, 2};
  depthSortTriangles(apart, P);
  EXPECT_EQ(apart.triangles, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
  // Three triangles that overlap each other in a cycle (each over the next) end, in some order.
  Mesh cycle;
  cycle.positions = {-60, -10, -190, 60, -10, -210, 60, 10, -210,
                     -10, -60, -210, -10, 60, -190, 10, 60, -190,
                     60, 60, -200, -60, -60, -195, -50, -60, -205};
  cycle.triangles = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  depthSortTriangles(cycle, P);
  EXPECT_EQ(cycle.triangles.size(), 9u);
}

TEST(ApiDepthSort, ShapesAreHeldAndDrawnAsOneSortedBatch) {
  auto* rec = fake::freshSketch(400, 300);
  hint(ENABLE_DEPTH_SORT);
  fill(255, 0, 0, 128);
  translate(0, 0, 20);
  rect(150, 100, 100, 100);  // near
  translate(0, 0, -40);
  fill(0, 0, 255);
  rect(130, 80, 140, 140);   // far
  box(10);                   // a mesh shape joins the batch too
  EXPECT_TRUE(rec->draws.empty());  // held until a flush
  ctx().endFrame();
  ASSERT_EQ(rec->draws.size(), 1u);
  const DrawCall& dc = rec->draws[0];
  EXPECT_EQ(dc.modelview, glm::mat4(1));  // the batch is in eye space
  // the far rect's triangles come before the near one's: its vertices are blue
  const auto& t = dc.immediate->fill.triangles;
  ASSERT_EQ(t.size(), size_t(3 * (2 + 2 + 12)));
  EXPECT_EQ(dc.immediate->colors[4 * t[0] + 2], 1.0f);  // the first triangle drawn is blue (rect or box)
  EXPECT_EQ(dc.immediate->colors[4 * t[t.size() - 1] + 0], 1.0f);  // the last is the near red
  // hint(DISABLE_DEPTH_SORT) draws what is held and goes back to drawing at once
  ctx().beginFrame();
  hint(ENABLE_DEPTH_SORT);
  rect(0, 0, 10, 10);
  hint(DISABLE_DEPTH_SORT);
  EXPECT_EQ(rec->draws.size(), 2u);
  rect(0, 0, 10, 10);
  EXPECT_EQ(rec->draws.size(), 3u);
  // another material closes the batch
  hint(ENABLE_DEPTH_SORT);
  rect(0, 0, 10, 10);
  shininess(20);
  rect(0, 0, 10, 10);
  EXPECT_EQ(rec->draws.size(), 4u);
  background(0);  // anything else drawn flushes it
  EXPECT_EQ(rec->draws.size(), 5u);
  hint(DISABLE_DEPTH_SORT);
}
