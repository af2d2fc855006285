// fig13_04_blinn.cpp - Blinn's model: a surface of tiny facets (chapter 13, figure 13.4).
//
// What it teaches
//   Blinn treats a rough surface as many tiny mirror facets. A facet sends light to the eye
//   only if its normal is the half vector H = (L + V) / |L + V| (eq. 13.2), halfway between the
//   direction L to the light and V to the eye. So the highlight is the share of facets whose
//   normal is tilted by the angle xi = angle(N, H) away from the surface normal N. Three
//   distributions of that tilt, side by side, under the same light:
//
//     left    BLINN_SPECULAR          cos^n(xi) = max(N.H, 0)^n        (n = shininess)
//     middle  BLINN_GAUSSIAN          exp(-(xi / m)^2)                 (m = roughness, radians)
//     right   BLINN_TROWBRIDGE_REITZ  (m^2 / (cos^2(xi) (m^2 - 1) + 1))^2   (ellipsoid facets)
//
//   A small m (or a large n) means smooth: the facets all point almost along N, and the
//   highlight is small and sharp. For small xi, cos^n(xi) ~ exp(-n xi^2 / 2), so n = 2 / m^2
//   makes the power law match the Gaussian ('a' sets that).
//
// Source: figure 13.4 ("ブリンのモデル", Blinn's model) of the chapter.
//
// Controls
//   mouse          moves the directional light (as ambient.pde)
//   UP / DOWN      roughness m x1.25 / /1.25 (middle and right spheres)
//   RIGHT / LEFT   shininess n x1.5 / /1.5 (left sphere)
//   a              matches the exponent to the roughness: n = 2 / m^2
//
// On screen: each sphere's model, formula and parameter (n or m), the shading method and the
// detail.
//
// What to look for
//   With n = 2/m^2 the left and middle highlights are almost the same: the power law is
//   Blinn's cheap stand-in for the Gaussian. The Trowbridge-Reitz highlight has a smaller
//   core and a long, soft skirt around it. Raise m (and press 'a'): every highlight spreads
//   out, but its peak stays 1. These distributions are not normalised, unlike the Beckmann
//   D of Cook-Torrance (fig13_05), whose peak falls as the same light spreads wider.
#include <cstdio>
#include "processing.h"

float m = 0.2f;  // roughness (BLINN_GAUSSIAN, BLINN_TROWBRIDGE_REITZ)
float n = 50;    // shininess (BLINN_SPECULAR); 2 / 0.2^2 = 50

void report() {
    char buf[160];
    std::snprintf(buf, sizeof buf, "left BLINN_SPECULAR n = %.1f | middle BLINN_GAUSSIAN m = %.3f | "
                  "right BLINN_TROWBRIDGE_REITZ m = %.3f | PHONG_SHADING", n, m, m);
    println(buf);
}

void setup() {
    size(600, 310, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == CODED && keyCode == UP) m = min(m * 1.25f, 2.0f);
    else if (key == CODED && keyCode == DOWN) m = max(m / 1.25f, 0.01f);
    else if (key == CODED && keyCode == RIGHT) n = min(n * 1.5f, 20000.0f);
    else if (key == CODED && keyCode == LEFT) n = max(n / 1.5f, 0.5f);
    else if (key == 'a') n = 2 / (m * m);
    else return;
    report();
}

// A long lens: the eye 4 times farther back with a 4 times narrower view. The plane z = 0
// still fills the window, but the outer spheres are no longer stretched by the perspective.
void longLens() {
    float eyeZ = 4 * (height / 2.0f) / tan(PI / 6);
    camera(width / 2.0f, height / 2.0f, eyeZ, width / 2.0f, height / 2.0f, 0, 0, 1, 0);
    perspective(2 * atan(tan(PI / 6) / 4), float(width) / height, eyeZ / 10, eyeZ * 10);
}

// The labels, in window pixels (the long lens maps the plane z = 0 as the default camera does).
void labels() {
    const char* names[3] = {"BLINN_SPECULAR", "BLINN_GAUSSIAN", "BLINN_TROWBRIDGE_REITZ"};
    const char* formulas[3] = {"cos^n ξ = (N·H)^n", "exp(-(ξ/m)²)", "(m² / (cos²ξ (m² - 1) + 1))²"};
    char buf[160];
    noLights();
    fill(230);
    textSize(14);
    textAlign(CENTER, TOP);
    text("Blinn's facet distributions of ξ = angle(N, H)   PHONG_SHADING   sphereDetail(40)", width / 2, 10);
    textAlign(CENTER, BASELINE);
    for (int i = 0; i < 3; i++) {
        float x = width * (i + 0.5f) / 3;
        if (i == 0) std::snprintf(buf, sizeof buf, "n = %.1f", n);
        else std::snprintf(buf, sizeof buf, "m = %.3f", m);
        textSize(13);
        fill(230);
        text(names[i], x, 250);
        text(buf, x, 266);
        textSize(12);
        fill(180);
        text(formulas[i], x, 282);
    }
    fill(150);
    textSize(12);
    text("mouse: light   UP/DOWN: m   RIGHT/LEFT: n   a: n = 2/m²", width / 2, height - 8);
}

void draw() {
    background(32);
    longLens();
    ambientLight(40, 40, 40);
    lightSpecular(255, 255, 255);  // must come before the light it applies to
    directionalLight(220, 220, 220, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    shadingMethod(PHONG_SHADING);  // lit per pixel, so only the distribution differs
    sphereDetail(40);
    fill(40, 90, 170);
    specular(200, 200, 200);
    shininess(n);
    roughness(m);
    int models[3] = {BLINN_SPECULAR, BLINN_GAUSSIAN, BLINN_TROWBRIDGE_REITZ};
    for (int i = 0; i < 3; i++) {
        specularModel(models[i]);
        pushMatrix();
        translate(width * (i + 0.5f) / 3, height / 2, 0);
        sphere(80);
        popMatrix();
    }
    labels();
}
