// model_sketch.cpp - the sketch of the model pixel tests (test_model_pixels.cpp): two spheres
// lit by one directional light and an ambient light, with every specular model of the chapter
// under every shading method, chosen by keys (delivered with --events), so that one executable
// covers all the combinations.
//
// Keys
//   '0'..'5'  specularModel(PROCESSING_SPECULAR .. COOK_TORRANCE)
//   f / g / p shadingMethod(FLAT_SHADING / GOURAUD_SHADING / PHONG_SHADING)
//   m         toggles metal(GOLD) against refractiveIndex(1.5) (Cook-Torrance's Fresnel)
//   b         toggles a light from behind the spheres (where the N.L > 0 mask matters)
//   s         toggles shininess 2 against 20
//
// Single-sampled (noSmooth()) so that each pixel is shaded once, at its centre, like the
// reference (tests/reference). sphereDetail(24) keeps the triangles large enough (15 x 7.5
// degrees) for flat, Gouraud and Phong shading to differ visibly; shininess 20 and roughness
// 0.3 give highlights of ~10-25 pixels, spread over several triangles. Test-only: it is not a
// chapter sketch and is not installed in bin/.
#include "processing.h"

int model = PROCESSING_SPECULAR;
int method = GOURAUD_SHADING;
bool gold = false, backLight = false, soft = false;

void setup() {
  noSmooth();
  size(400, 300, P3D);
  noStroke();
}

void keyPressed() {
  if (key >= '0' && key <= '5') model = key - '0';
  else if (key == 'f') method = FLAT_SHADING;
  else if (key == 'g') method = GOURAUD_SHADING;
  else if (key == 'p') method = PHONG_SHADING;
  else if (key == 'm') gold = !gold;
  else if (key == 'b') backLight = !backLight;
  else if (key == 's') soft = !soft;
}

void draw() {
  background(32);
  ambientLight(40, 40, 40);
  lightSpecular(255);  // before the light it applies to
  if (backLight) directionalLight(180, 180, 180, 0.35f, -0.1f, 1);  // toward the eye, 20 deg off
  else directionalLight(180, 180, 180, -0.5f, 0.5f, -1);
  fill(170, 120, 80);  // the ambient colour follows it (ambient() is never called)
  specular(255);
  shininess(soft ? 2 : 20);
  roughness(0.3f);
  if (gold) metal(GOLD);
  else refractiveIndex(1.5f);
  specularModel(model);
  shadingMethod(method);
  sphereDetail(24);
  translate(115, 150, 0);
  sphere(85);
  translate(170, 0, 0);
  sphere(85);
}
