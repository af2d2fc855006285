// text_probe.cpp - a test sketch for test_text_sketches.cpp: red text over a lit sphere and a
// box that are both nearer the camera than the text (text at z = 0, the sphere's front at
// z = 100, the box's at z = 140). Key 't' hides the text (the same scene without it).
#include "processing.h"

boolean showText = true;

void setup(){
    size(400, 300, P3D);
    noStroke();
}

void keyPressed(){
    if(key == 't') showText = !showText;
}

void draw(){
    background(32);
    // Not lights(): its lights would light a red fill facing the camera to exactly 255 red,
    // and the test could not tell lit text from unlit text.
    ambientLight(40, 40, 40);
    directionalLight(255, 255, 255, 1, 0.5, -0.5);
    fill(200);
    pushMatrix();
    translate(200, 150, 0);
    sphere(100);
    popMatrix();
    fill(0, 0, 255);
    pushMatrix();
    translate(220, 160, 120);
    box(40);
    popMatrix();
    if(showText){
        fill(255, 0, 0);
        textSize(64);
        text("Hg", 150, 180);
    }
}
