// fig13_09_gouraud_vs_phong.cpp - Gouraud vs Phong smooth shading (chapter 13, figure 13.9).
//
// What it teaches
//   Both methods make a polygon sphere look round, but they blend different things:
//     Gouraud shading  lights the vertices only and blends the resulting COLOURS across each
//                      polygon (eqs. 13.6-13.7): I_P = lerp(I_L, I_R, t).
//     Phong shading    blends the NORMALS, renormalises them (N_P = normalize(lerp(N_L, N_R, t)))
//                      and lights every pixel with its own normal (figure 13.8).
//   A tight highlight, (R.V)^n with a large n, is much smaller than a polygon. If it falls
//   inside a polygon, no vertex sees it and Gouraud loses it; if it falls on a vertex, Gouraud
//   smears it over all the polygons around that vertex as a star or diamond. Phong shading
//   keeps it round and in the right place, whatever the polygons are.
//   (Phong shading is not Phong's reflection model: one is where you light, the other how.)
//
// Source: figure 13.9 ("グローとフォンのスムーズシェーディング") of the chapter.
//   Left GOURAUD_SHADING, right PHONG_SHADING; the same sphere, material and light.
//
// Controls
//   mouse          moves the directional light: watch the Gouraud highlight jump from vertex
//                  to vertex, fade out between them, while the Phong one glides smoothly
//   UP / DOWN      sphereDetail +1 / -1 (3..100)
//   RIGHT / LEFT   shininess n x1.5 / /1.5
//   s              swap the sides: the same place on the screen (the same light and view
//                  direction) shaded the other way, to compare the two methods pixel for pixel
//
// On screen: each side's shading method at the top; the model, n and the detail under them.
//
// What to look for
//   In the screenshot the highlight lies between vertices: Gouraud shows only a dim, polygonal
//   patch, Phong a small, bright, round highlight. Raise the detail until the two agree: this
//   is how many polygons Gouraud needs for a highlight this tight.
#include <cstdio>
#include <utility>
#include "processing.h"

int detail = 10;
float n = 60;          // shininess of PHONG_SPECULAR (R.V)^n
bool swapped = false;  // 's': Phong shading on the left, Gouraud on the right

void report() {
    char buf[160];
    std::snprintf(buf, sizeof buf, "left %s | right %s | PHONG_SPECULAR shininess n = %.1f | sphereDetail(%d)",
                  swapped ? "PHONG_SHADING" : "GOURAUD_SHADING", swapped ? "GOURAUD_SHADING" : "PHONG_SHADING", n, detail);
    println(buf);
}

void setup() {
    size(600, 350, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == CODED && keyCode == UP) detail = min(detail + 1, 100);
    else if (key == CODED && keyCode == DOWN) detail = max(detail - 1, 3);
    else if (key == CODED && keyCode == RIGHT) n = min(n * 1.5f, 5000.0f);
    else if (key == CODED && keyCode == LEFT) n = max(n / 1.5f, 1.0f);
    else if (key == 's') swapped = !swapped;
    else return;
    report();
}

// A long lens: the eye 4 times farther back with a 4 times narrower view. The plane z = 0
// still fills the window, but the spheres are no longer stretched by the perspective.
void longLens() {
    float eyeZ = 4 * (height / 2.0f) / tan(PI / 6);
    camera(width / 2.0f, height / 2.0f, eyeZ, width / 2.0f, height / 2.0f, 0, 0, 1, 0);
    perspective(2 * atan(tan(PI / 6) / 4), float(width) / height, eyeZ / 10, eyeZ * 10);
}

// The labels, in window pixels (the long lens maps the plane z = 0 as the default camera does).
void labels() {
    char buf[160];
    noLights();
    fill(230);
    textSize(14);
    textAlign(CENTER, TOP);
    const char* gouraud = "GOURAUD_SHADING: colours blended";
    const char* phong = "PHONG_SHADING: normals blended";
    text(swapped ? phong : gouraud, width / 4, 10);
    text(swapped ? gouraud : phong, 3 * width / 4, 10);
    textAlign(CENTER, BASELINE);
    std::snprintf(buf, sizeof buf, "PHONG_SPECULAR (R·V)^n   n = %.1f   sphereDetail(%d)", n, detail);
    text(buf, width / 2, height - 26);
    fill(150);
    textSize(12);
    text("mouse: light   UP/DOWN: sphereDetail   RIGHT/LEFT: n   s: swap the sides", width / 2, height - 8);
}

void draw() {
    background(32);
    longLens();
    ambientLight(40, 40, 40);
    lightSpecular(255, 255, 255);  // must come before the light it applies to
    directionalLight(200, 200, 200, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    specularModel(PHONG_SPECULAR);
    sphereDetail(detail);
    fill(30, 110, 60);        // green plastic ...
    specular(255, 255, 255);  // ... with a white highlight
    shininess(n);
    int methods[2] = {GOURAUD_SHADING, PHONG_SHADING};
    if (swapped) std::swap(methods[0], methods[1]);
    for (int i = 0; i < 2; i++) {
        shadingMethod(methods[i]);
        pushMatrix();
        translate(width * (i + 0.5f) / 2, height / 2, 0);
        sphere(120);
        popMatrix();
    }
    labels();
}
