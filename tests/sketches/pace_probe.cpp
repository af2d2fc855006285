// pace_probe.cpp - tests/bench/latency.sh's sketch: shininess's scene (the mouse sets the
// shininess) at the frame rate the environment variable P3D_PROBE_FPS asks for (default
// 60), so pacing is measured at frameRate(60) and frameRate(30). The sphere detail is
// P3D_PROBE_DETAIL (default 30, Processing's default, as ambient and emissive draw it;
// shininess itself uses 128, which on llvmpipe on a small machine costs more than a 60 fps
// frame and then measures the renderer, not the pacing). The bench reads --frame-log.
#include <cstdlib>

#include "processing.h"

static int detail = 30;

void setup() {
  size(400, 300, P3D);
  const char* fps = std::getenv("P3D_PROBE_FPS");
  frameRate(fps ? float(std::atof(fps)) : 60);
  if (const char* d = std::getenv("P3D_PROBE_DETAIL")) detail = std::atoi(d);
  noStroke();
  fill(0, 192, 192);
}

void draw() {
  sphereDetail(detail);
  background(32);
  lightSpecular(255, 255, 255);
  directionalLight(255, 255, 255, -.5, .5, -1);
  specular(255, 255, 255);
  shininess(map(mouseX, 0, width, 1, 500));
  translate(width / 2, height / 2, 0);
  sphere(100);
}
