// sve_scenes.h - the scenes of build/bin/speed-vs-error: the four chapter sketches with the
// mouse at the centre (200, 150), described once as the numbers each sketch passes to
// Processing (raycast::SceneSpec), and drawn through the Processing API from that description.
#pragma once
#include <string>
#include <vector>

#include "raycast_reference.h"

namespace p3d::sve {

// "ambient", "specular", "shininess", "emissive" (sketches/*.cpp at mouse (200, 150)).
std::vector<raycast::SceneSpec> chapterScenes();

// The reflection models of the sweep: CSV name and processing.h constant.
struct ModelName {
  const char* name;
  int model;
};
const std::vector<ModelName>& models();  // processing, phong, blinn, cook-torrance
struct MethodName {
  const char* name;
  int method;
};
const std::vector<MethodName>& methods();  // flat, gouraud, phong

// One frame's draw() of the scene through the Processing API: every sphere with `model`
// under `method` at sphereDetail(detail), or sphereDetailAuto(autoTarget) when detail <= 0.
void drawScene(const raycast::SceneSpec& scene, int model, int method, int detail, float autoTarget);
// The same geometry unlit, white on black: which pixels the spheres cover.
void drawCoverage(const raycast::SceneSpec& scene, int method, int detail, float autoTarget);
// The scene with every sphere's model set (the reference's input).
raycast::SceneSpec withModel(raycast::SceneSpec scene, int model);

}  // namespace p3d::sve
