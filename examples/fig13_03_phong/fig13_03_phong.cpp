// fig13_03_phong.cpp - Phong's specular reflection model (chapter 13, figure 13.3).
//
// What it teaches
//   A glossy plastic reflects light most strongly in the mirror direction R (the light's
//   direction L reflected about the normal N: R = 2(N.L)N - L). Phong's model (eq. 13.1) lets
//   the highlight fall off with the angle gamma between R and the direction V to the eye:
//
//       I_specular = ks * I_light * cos^n(gamma) = ks * I_light * max(R.V, 0)^n
//
//   (the chapter's reflectance W(alpha) is the constant ks = specular() here; I_light is
//   lightSpecular()).
//   The exponent n is shininess(): a small n gives a broad, dull sheen, a large n a small,
//   sharp highlight, as on polished plastic. The four spheres use n, 4n, 16n and 64n; the
//   diffuse red (fill) is the same on all of them, only the highlight changes.
//
// Source: figure 13.3 ("フォンのモデル", Phong's model) of the chapter.
//
// Controls
//   mouse        moves the directional light (as ambient.pde: the highlight follows the mouse)
//   UP / DOWN    doubles / halves the shininess n of every sphere
//   b            toggles PHONG_SPECULAR <-> BLINN_SPECULAR, max(N.H, 0)^n (Blinn's half-vector
//                form: angle(N, H) is about half of angle(R, V), so for the same n its
//                highlight is about twice as wide; Blinn needs about 4n to match Phong's n)
//   g / p / f    GOURAUD_SHADING / PHONG_SHADING (default) / FLAT_SHADING
//
// On screen: the model and its formula, the shading method and the detail at the top, each
// sphere's exponent n under it.
//
// What to look for
//   The highlight shrinks and sharpens from left to right while the red body stays the same.
//   Press 'b': the same exponents give broader highlights under Blinn's model. Press 'g': on the
//   sharp spheres, per-vertex (Gouraud) lighting smears the highlight into the polygon pattern.
#include <cstdio>
#include "processing.h"

float n = 5;                    // shininess of the leftmost sphere; the others are 4n, 16n, 64n
int model = PHONG_SPECULAR;     // or BLINN_SPECULAR ('b')
int method = PHONG_SHADING;     // 'g', 'p', 'f'

const char* modelName(int m) { return m == PHONG_SPECULAR ? "PHONG_SPECULAR (R·V)^n" : "BLINN_SPECULAR (N·H)^n"; }
const char* methodName(int m) {
    return m == FLAT_SHADING ? "FLAT_SHADING" : m == GOURAUD_SHADING ? "GOURAUD_SHADING" : "PHONG_SHADING";
}

void report() {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s, %s, shininess n = %g, %g, %g, %g", modelName(model),
                  methodName(method), n, 4 * n, 16 * n, 64 * n);
    println(buf);
}

void setup() {
    size(640, 250, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == CODED && keyCode == UP) n = min(n * 2, 1000.0f);
    else if (key == CODED && keyCode == DOWN) n = max(n / 2, 0.25f);
    else if (key == 'b') model = model == PHONG_SPECULAR ? BLINN_SPECULAR : PHONG_SPECULAR;
    else if (key == 'g') method = GOURAUD_SHADING;
    else if (key == 'p') method = PHONG_SHADING;
    else if (key == 'f') method = FLAT_SHADING;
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
    char buf[160];
    noLights();
    fill(230);
    textSize(14);
    textAlign(CENTER, TOP);
    std::snprintf(buf, sizeof buf, "%s   %s   sphereDetail(40)", modelName(model), methodName(method));
    text(buf, width / 2, 10);
    textAlign(CENTER, BASELINE);
    for (int i = 0; i < 4; i++) {
        std::snprintf(buf, sizeof buf, "n = %g", n * pow(4.0f, float(i)));
        text(buf, width * (i + 0.5f) / 4, 208);
    }
    fill(150);
    textSize(12);
    text("mouse: light   UP/DOWN: n x2 / /2   b: Phong/Blinn   g p f: Gouraud / Phong / flat shading",
         width / 2, height - 8);
}

void draw() {
    background(32);
    longLens();
    ambientLight(40, 40, 40);
    lightSpecular(255, 255, 255);  // must come before the light it applies to
    directionalLight(220, 220, 220, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    specularModel(model);
    shadingMethod(method);
    sphereDetail(40);
    fill(200, 30, 30);             // red plastic: a coloured diffuse body ...
    specular(170, 170, 170);       // ... with a white highlight (plastic reflects the light's colour)
    for (int i = 0; i < 4; i++) {
        shininess(n * pow(4.0f, float(i)));
        pushMatrix();
        translate(width * (i + 0.5f) / 4, height / 2, 0);
        sphere(65);
        popMatrix();
    }
    labels();
}
