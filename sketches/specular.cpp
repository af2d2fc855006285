// specular.cpp - example 13.2 of the chapter: the specular reflection colour (specular.pde).
//
// The mouse's x sets the sphere detail from 3 to 200: watch the highlight change with the
// tessellation. Left sphere: white specular; right sphere: red specular.
//
// Ported line by line; int(...) is a C++ functional cast here, as it is a conversion there.
#include "processing.h"

void setup(){
    size(400, 300, P3D);
    noStroke();
    fill(192);
}

void draw(){
     sphereDetail(int(map(mouseX, 0, width, 3, 200)));
     background(32);
    lightSpecular(255, 255, 255);
    directionalLight(255, 255, 255, -.5, .5, -1);
     translate(100, 150, 0);
     specular(255, 255, 255);
     sphere(60);
     translate(200, 0, 0);
     specular(255, 0, 0);
     sphere(60);
}
