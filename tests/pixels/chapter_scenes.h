// chapter_scenes.h - the four chapter sketches re-expressed as reference scenes.
//
// Each builder simulates its sketch frame by frame (key handler, persistent material state)
// from the same inputs the executable gets (--mouse, --frames, --events 'F key C'), and
// returns the scene of the last frame. Only sketch-side logic lives here; all of Processing's
// semantics (lights, materials, mesh, raster) are in tests/reference.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "p3d_reference.h"

namespace p3dpixels {

using Keys = std::vector<std::pair<int, std::string>>;  // (frame, key): '1 key l' etc.

struct SketchRun {
  std::string sketch;
  int mouseX = 0, mouseY = 0;
  int frames = 1;
  Keys keys;
  std::string extraArgs;  // more command-line options (" --samples 2")
};

SketchRun at(const std::string& sketch, int x, int y, int frames = 1, Keys keys = {});

// `ambientFollowsFillForever` = a deliberately wrong model of P3D's ambient-follows-fill rule (must-fail test).
p3dref::Scene ambientScene(const SketchRun& r, bool ambientFollowsFillForever = false);
p3dref::Scene specularScene(const SketchRun& r);
p3dref::Scene shininessScene(const SketchRun& r);
p3dref::Scene emissiveScene(const SketchRun& r);
p3dref::Scene sceneFor(const SketchRun& r);  // by r.sketch

}  // namespace p3dpixels
