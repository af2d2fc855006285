// renderer_scenes.cpp - test sketch: frame 2c+1 draws config c's sphere as coverage only
// (unlit white on black: each pixel's value is 255 * covered samples / samples), frame 2c+2
// the same sphere lit and shaded (see scene_configs.h). Run with --out 'dir/f-####.png'.
#include "processing.h"
#include "scene_configs.h"

void setup() {
  size(400, 300, P3D);
  noStroke();
}

void draw() {
  const int n = frameCount - 1;
  const scenes::Config k = scenes::config((n / 2) % scenes::kConfigCount);
  if (k.ortho) ortho();
  sphereDetail(k.ures, k.vres);
  if (n % 2 == 0) {
    background(0);
    noLights();
    fill(255);
  } else {
    background(32);
    specularModel(k.model);
    shadingMethod(k.method == 0 ? FLAT_SHADING : k.method == 1 ? GOURAUD_SHADING : PHONG_SHADING);
    roughness(0.25);
    refractiveIndex(1.5);
    lightSpecular(255, 255, 255);
    directionalLight(255, 255, 255, map(k.mouseX, 0, width, 1, -1), map(k.mouseY, 0, height, 1, -1), -1);
    ambientLight(60, 40, 20);
    pointLight(0, 80, 160, 400, 0, 200);
    ambient(80, 80, 80);
    fill(0, 192, 192);
    specular(255, 200, 150);
    shininess(map(k.mouseX, 0, width, 1, 200));
  }
  translate(k.x, k.y, 0);
  sphere(k.radius);
}
