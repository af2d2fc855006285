// cpu_frames.cpp - test sketch: frames that start on the CPU (render/cpu_raster.h) and must
// leave it, one kind per frame (frameCount 1..kCpuFrameKinds, see test_raycast.cpp). Run
// with --out 'dir/f-####.png' and compare P3D_FAST=cpu against P3D_FAST=0.
#include "processing.h"

void setup() {
  size(400, 300, P3D);
  noStroke();
  background(80);  // frame 0 ends on the CPU: background only
}

void litSphere(float x, float y, float r) {
  pushMatrix();
  translate(x, y, 0);
  sphere(r);
  popMatrix();
}

void draw() {
  const int kind = frameCount;
  if (kind == 1) {  // no background(): the setup frame's picture (the CPU's) under a GL frame
    directionalLight(255, 255, 255, 0, 0, -1);
    fill(200, 80, 40);
    translate(300, 150, 0);
    box(60);
    return;
  }
  background(32);
  directionalLight(255, 255, 255, -0.5, 0.5, -1);
  ambientLight(40, 40, 40);
  fill(180);
  sphereDetail(20);
  if (kind == 2) {  // a box after a sphere: the frame goes to GL, the sphere drawn again there
    litSphere(120, 150, 80);
    fill(40, 160, 220);
    translate(300, 150, 0);
    rotateY(0.5);
    box(80);
  } else if (kind == 3) {  // text after spheres
    litSphere(120, 150, 80);
    litSphere(300, 150, 60);
    fill(255);
    textSize(24);
    text("cpu frames", 140, 40);
  } else if (kind == 4) {  // two spheres overlapping on screen: the CPU has no depth test
    litSphere(170, 150, 80);
    litSphere(240, 150, 80);
  } else if (kind == 5) {  // ten details apart: more meshes than the frame may hold
    for (int i = 0; i < 10; i++) {
      sphereDetail(6 + 3 * i);
      litSphere(20 + 40 * i, 150, 16);
    }
  } else if (kind == 6) {  // a CPU frame...
    litSphere(120, 150, 80);
  } else if (kind == 7) {  // ...and Phong shading, which the CPU does not take, then a sphere
    shadingMethod(PHONG_SHADING);
    litSphere(120, 150, 80);
    shadingMethod(GOURAUD_SHADING);
    litSphere(300, 150, 60);
  } else if (kind == 8) {  // a sphere with a stroke, then one without
    stroke(255);
    litSphere(120, 150, 80);
    noStroke();
    litSphere(300, 150, 60);
  } else {  // many spheres apart, one mesh: all on the CPU
    for (int i = 0; i < 12; i++) litSphere(20 + 33 * i, 60 + 15 * (i % 3), 10);
  }
}
