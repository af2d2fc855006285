// shininess.cpp - example 13.3 of the chapter: shininess (shininess.pde).
//
// The mouse's x sets shininess from 1 (a broad sheen) to 500 (a tight highlight).
#include "processing.h"

void setup(){
    size(400, 300, P3D);
   noStroke();
    fill(0, 192, 192);
}

void draw(){
    sphereDetail(128);
    background(32);
    lightSpecular(255, 255, 255);
    directionalLight(255, 255, 255, -.5, .5, -1);
     specular(255, 255, 255);
     shininess(map(mouseX, 0, width, 1, 500));
     translate(width / 2, height / 2, 0);
    sphere(100);
}
