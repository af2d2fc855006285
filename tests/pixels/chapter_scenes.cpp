// chapter_scenes.cpp - see chapter_scenes.h. The sketches are in sketches/*.cpp;
// each builder quotes the draw() it re-expresses.
#include "chapter_scenes.h"

#include <utility>

namespace p3dpixels {

using p3dref::Scene;

SketchRun at(const std::string& sketch, int x, int y, int frames, Keys keys) {
  SketchRun r;
  r.sketch = sketch;
  r.mouseX = x;
  r.mouseY = y;
  r.frames = frames;
  r.keys = std::move(keys);
  return r;
}

// ambient.pde: background(32); directionalLight(255,255,255, map(mouseX,0,w,1,-1),
// map(mouseY,0,h,1,-1), -1); if(isAmbientLight) ambientLight(128,128,0);
// if(isAmbient) ambient(0,128,0); else fill(128); translate(w/2,h/2,0); sphere(100);
// Key 'l' falls through into 'a' (the textbook's missing break). fill starts at 255, and the
// ambient colour follows fill until ambient() has been called once (as in P3D).
Scene ambientScene(const SketchRun& r, bool ambientFollowsFillForever) {
  Scene s;
  bool isAmbientLight = true, isAmbient = true, setAmbient = false;
  p3dref::Material m;  // fill 255, ambient 255 (following fill), specular 125, shininess 1
  for (int frame = 1; frame <= r.frames; frame++) {
    for (const auto& [f, k] : r.keys) {
      if (f != frame) continue;
      if (k == "l") isAmbientLight = !isAmbientLight;
      if (k == "l" || k == "a") isAmbient = !isAmbient;
    }
    s.spheres.clear();
    p3dref::SphereDraw d;
    float dx = p3dref::mapf(float(r.mouseX), 0, float(s.width), 1, -1);
    float dy = p3dref::mapf(float(r.mouseY), 0, float(s.height), 1, -1);
    d.lights.push_back(p3dref::directionalLight(s, 255, 255, 255, {dx, dy, -1}));
    if (isAmbientLight) d.lights.push_back(p3dref::ambientLight(s, 128, 128, 0));
    if (isAmbient) {
      m.ambient = p3dref::rgb8(0, 128, 0);
      setAmbient = !ambientFollowsFillForever;
    } else {
      m.fill = p3dref::gray8(128);
      if (!setAmbient) m.ambient = m.fill;
    }
    d.material = m;
    d.translate = {s.width / 2.0, s.height / 2.0, 0};
    d.radius = 100;  // sphereDetail never called: lazily (30, 30)
    s.spheres.push_back(d);
  }
  return s;
}

// The directional light of specular/shininess/emissive, after lightSpecular(spec).
p3dref::Light chapterLight(const Scene& s, p3dref::Vec3 spec) {
  return p3dref::directionalLight(s, 255, 255, 255, {-.5, .5, -1}, spec);
}

// specular.pde: fill(192); sphereDetail(int(map(mouseX,0,w,3,200))); lightSpecular(255,255,255);
// directionalLight(255,255,255,-.5,.5,-1); translate(100,150,0); specular(255,255,255);
// sphere(60); translate(200,0,0); specular(255,0,0); sphere(60);
Scene specularScene(const SketchRun& r) {
  Scene s;
  int detail = int(p3dref::mapf(float(r.mouseX), 0, float(s.width), 3, 200));
  p3dref::SphereDraw d;
  d.detailU = d.detailV = detail;
  p3dref::clampDetail(d.detailU, d.detailV);
  d.lights = {chapterLight(s, {255, 255, 255})};
  d.material.fill = d.material.ambient = p3dref::gray8(192);  // ambient follows fill
  d.radius = 60;
  d.translate = {100, 150, 0};
  d.material.specular = p3dref::rgb8(255, 255, 255);
  s.spheres.push_back(d);
  d.translate = {300, 150, 0};
  d.material.specular = p3dref::rgb8(255, 0, 0);
  s.spheres.push_back(d);
  return s;
}

// shininess.pde: fill(0,192,192); sphereDetail(128); lightSpecular(255,255,255);
// directionalLight(255,255,255,-.5,.5,-1); specular(255,255,255);
// shininess(map(mouseX,0,w,1,500)); translate(w/2,h/2,0); sphere(100);
Scene shininessScene(const SketchRun& r) {
  Scene s;
  p3dref::SphereDraw d;
  d.detailU = d.detailV = 128;
  d.lights = {chapterLight(s, {255, 255, 255})};
  d.material.fill = d.material.ambient = p3dref::rgb8(0, 192, 192);
  d.material.specular = p3dref::rgb8(255, 255, 255);
  d.material.shininess = p3dref::mapf(float(r.mouseX), 0, float(s.width), 1, 500);
  d.translate = {s.width / 2.0, s.height / 2.0, 0};
  d.radius = 100;
  s.spheres.push_back(d);
  return s;
}

// emissive.pde: fill(255); directionalLight(255,255,255,-.5,.5,-1) (no lightSpecular, so no
// specular); if(isEmissive) emissive(0, map(mouseX,0,w,0,255), 0) else emissive(0,0,0);
// translate(w/2,h/2,0); sphere(100). Key 'e' toggles isEmissive.
Scene emissiveScene(const SketchRun& r) {
  Scene s;
  bool isEmissive = true;
  for (int frame = 1; frame <= r.frames; frame++)
    for (const auto& [f, k] : r.keys)
      if (f == frame && k == "e") isEmissive = !isEmissive;
  p3dref::SphereDraw d;
  d.lights = {chapterLight(s, {0, 0, 0})};
  d.material.fill = d.material.ambient = p3dref::gray8(255);
  float green = isEmissive ? p3dref::mapf(float(r.mouseX), 0, float(s.width), 0, 255) : 0;
  d.material.emissive = p3dref::rgb8(0, green, 0);  // colorCalc truncates: 127.5 -> 127
  d.translate = {s.width / 2.0, s.height / 2.0, 0};
  d.radius = 100;
  s.spheres.push_back(d);
  return s;
}

Scene sceneFor(const SketchRun& r) {
  if (r.sketch == "ambient") return ambientScene(r);
  if (r.sketch == "specular") return specularScene(r);
  if (r.sketch == "shininess") return shininessScene(r);
  return emissiveScene(r);
}

}  // namespace p3dpixels
