// ambient.cpp - example 13.1 of the chapter: the ambient reflection coefficient (ambient.pde).
//
// Keys: 'l' toggles the ambient light, 'a' toggles ambient(0, 128, 0) against fill(128).
// The mouse turns the directional light.
//
// Ported line by line. The textbook's switch has no `break` after case 'l', so pressing 'l'
// also falls through to case 'a' and toggles isAmbient too. That is kept on purpose: it is
// what the original does (press 'a' once more to get back).
#include "processing.h"

boolean isAmbientLight = true, isAmbient = true;
void setup(){
    size(400, 300, P3D);
    noStroke();
}

void keyPressed(){
    switch(key){
        case 'l':
            isAmbientLight = !isAmbientLight;
            [[fallthrough]];  // the original's missing break, kept (see the header comment)
        case 'a':
            isAmbient = !isAmbient;
            break;
    }
}

void draw(){
    background(32);
    directionalLight(255, 255, 255, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height,
         1, -1), -1);
    if(isAmbientLight) ambientLight(128, 128, 0);
    if(isAmbient) ambient(0, 128, 0);
    else fill(128);
    translate(width / 2, height / 2, 0);
    sphere(100);
}
