// sve_scenes.cpp - see sve_scenes.h. Each builder quotes the draw() it describes
// (sketches/*.cpp); map() is Processing's, in float, as the sketch computes it.
#include "sve_scenes.h"

#include "processing.h"

namespace p3d::sve {

using raycast::LightSpec;
using raycast::SceneSpec;
using raycast::SphereSpec;

namespace {

constexpr float kMouseX = 200, kMouseY = 150;  // the centre of the 400 x 300 sketches

// directionalLight(255, 255, 255, -.5, .5, -1) after lightSpecular(spec).
LightSpec chapterLight(double spec) {
  LightSpec l;
  l.kind = LightSpec::Directional;
  l.xyz = {-.5, .5, -1};
  l.specular = {spec, spec, spec};
  return l;
}

// ambient.cpp: directionalLight(255,255,255, map(mouseX,0,w,1,-1), map(mouseY,0,h,1,-1), -1);
// ambientLight(128,128,0); ambient(0,128,0) (fill stays 255); translate(w/2,h/2,0); sphere(100).
SceneSpec ambientScene() {
  SceneSpec s;
  s.name = "ambient";
  LightSpec d;
  d.kind = LightSpec::Directional;
  d.xyz = {::map(kMouseX, 0, 400, 1, -1), ::map(kMouseY, 0, 300, 1, -1), -1};
  LightSpec a;
  a.kind = LightSpec::Ambient;
  a.color = {128, 128, 0};
  a.xyz = {0, 0, 0};
  s.lights = {d, a};
  SphereSpec sp;
  sp.ambient = {0, 128, 0};
  s.spheres = {sp};
  return s;
}

// specular.cpp: fill(192); lightSpecular(255); directionalLight(255,255,255,-.5,.5,-1);
// translate(100,150,0); specular(255,255,255); sphere(60); translate(200,0,0);
// specular(255,0,0); sphere(60). (Its sphereDetail(map(mouseX...)) is what the sweep varies.)
SceneSpec specularScene() {
  SceneSpec s;
  s.name = "specular";
  s.lights = {chapterLight(255)};
  SphereSpec sp;
  sp.fill = sp.ambient = {192, 192, 192};  // ambient follows fill
  sp.radius = 60;
  sp.centre = {100, 150, 0};
  sp.specular = {255, 255, 255};
  s.spheres.push_back(sp);
  sp.centre = {300, 150, 0};
  sp.specular = {255, 0, 0};
  s.spheres.push_back(sp);
  return s;
}

// shininess.cpp: fill(0,192,192); lightSpecular(255); directionalLight(255,255,255,-.5,.5,-1);
// specular(255); shininess(map(mouseX,0,w,1,500)) = 250.5; translate(w/2,h/2,0); sphere(100).
SceneSpec shininessScene() {
  SceneSpec s;
  s.name = "shininess";
  s.lights = {chapterLight(255)};
  SphereSpec sp;
  sp.fill = sp.ambient = {0, 192, 192};
  sp.specular = {255, 255, 255};
  sp.shininess = ::map(kMouseX, 0, 400, 1, 500);
  s.spheres = {sp};
  return s;
}

// emissive.cpp: fill(255); directionalLight(255,255,255,-.5,.5,-1) (no lightSpecular: no
// highlight); emissive(0, map(mouseX,0,w,0,255), 0) = 127.5 -> byte 127; sphere(100).
SceneSpec emissiveScene() {
  SceneSpec s;
  s.name = "emissive";
  s.lights = {chapterLight(0)};
  SphereSpec sp;
  sp.emissive = {0, ::map(kMouseX, 0, 400, 0, 255), 0};
  s.spheres = {sp};
  return s;
}

void issueLights(const SceneSpec& s) {
  for (const LightSpec& l : s.lights) {
    lightFalloff(float(l.falloff[0]), float(l.falloff[1]), float(l.falloff[2]));
    lightSpecular(float(l.specular[0]), float(l.specular[1]), float(l.specular[2]));
    const float r = float(l.color[0]), g = float(l.color[1]), b = float(l.color[2]);
    const float x = float(l.xyz[0]), y = float(l.xyz[1]), z = float(l.xyz[2]);
    switch (l.kind) {
      case LightSpec::Ambient: ambientLight(r, g, b, x, y, z); break;
      case LightSpec::Directional: directionalLight(r, g, b, x, y, z); break;
      case LightSpec::Point: pointLight(r, g, b, x, y, z); break;
      case LightSpec::Spot:
        spotLight(r, g, b, x, y, z, float(l.spotDirection[0]), float(l.spotDirection[1]),
                  float(l.spotDirection[2]), float(l.spotAngle), float(l.spotConcentration));
        break;
    }
  }
}

void setDetail(int detail, float autoTarget) {
  if (detail > 0) sphereDetail(detail);
  else sphereDetailAuto(autoTarget);
}

}  // namespace

std::vector<SceneSpec> chapterScenes() { return {ambientScene(), specularScene(), shininessScene(), emissiveScene()}; }

const std::vector<ModelName>& models() {
  static const std::vector<ModelName> m = {{"processing", PROCESSING_SPECULAR},
                                           {"phong", PHONG_SPECULAR},
                                           {"blinn", BLINN_SPECULAR},
                                           {"cook-torrance", COOK_TORRANCE}};
  return m;
}

const std::vector<MethodName>& methods() {
  static const std::vector<MethodName> m = {{"flat", FLAT_SHADING}, {"gouraud", GOURAUD_SHADING}, {"phong", PHONG_SHADING}};
  return m;
}

SceneSpec withModel(SceneSpec scene, int model) {
  for (SphereSpec& s : scene.spheres) s.model = model;
  return scene;
}

void drawScene(const SceneSpec& s, int model, int method, int detail, float autoTarget) {
  background(float(s.background));
  noStroke();  // setup() of every chapter sketch
  issueLights(s);
  for (const SphereSpec& sp : s.spheres) {
    pushMatrix();
    translate(float(sp.centre[0]), float(sp.centre[1]), float(sp.centre[2]));
    fill(float(sp.fill[0]), float(sp.fill[1]), float(sp.fill[2]));
    ambient(float(sp.ambient[0]), float(sp.ambient[1]), float(sp.ambient[2]));
    specular(float(sp.specular[0]), float(sp.specular[1]), float(sp.specular[2]));
    emissive(float(sp.emissive[0]), float(sp.emissive[1]), float(sp.emissive[2]));
    shininess(float(sp.shininess));
    specularModel(model);
    shadingMethod(method);
    roughness(float(sp.roughness));
    refractiveIndex(float(sp.iorN[0]), float(sp.iorN[1]), float(sp.iorN[2]), float(sp.iorK[0]),
                    float(sp.iorK[1]), float(sp.iorK[2]));
    setDetail(detail, autoTarget);
    sphere(float(sp.radius));
    popMatrix();
  }
}

void drawCoverage(const SceneSpec& s, int method, int detail, float autoTarget) {
  background(0);
  noStroke();
  noLights();
  for (const SphereSpec& sp : s.spheres) {
    pushMatrix();
    translate(float(sp.centre[0]), float(sp.centre[1]), float(sp.centre[2]));
    fill(255);
    shadingMethod(method);
    setDetail(detail, autoTarget);
    sphere(float(sp.radius));
    popMatrix();
  }
}

}  // namespace p3d::sve
