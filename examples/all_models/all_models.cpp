// all_models.cpp - every specular reflection model of the chapter side by side.
//
// What it teaches
//   The same plastic sphere, the same light, the same shading method; only the formula of the
//   highlight changes (L to the light, V to the eye, N the normal, R = 2(N.L)N - L the mirror
//   direction, H = (L + V)/|L + V| the half vector, xi = angle(N, H)):
//
//     top row     PROCESSING_SPECULAR     max(N.H, 0)^n, also where N.L < 0 (Processing's P3D)
//                 PHONG_SPECULAR          max(R.V, 0)^n                          (eq. 13.1)
//                 BLINN_SPECULAR          max(N.H, 0)^n, only where N.L > 0
//     bottom row  BLINN_GAUSSIAN          exp(-(xi / m)^2)                       (Blinn 1977)
//                 BLINN_TROWBRIDGE_REITZ  (m^2 / (cos^2(xi) (m^2 - 1) + 1))^2    (Blinn 1977)
//                 COOK_TORRANCE           pi rho_s (N.L) = F D G / (N.V): rho_s of eq. 13.3
//                                         (Beckmann D, Fresnel F) turned into the light it
//                                         reflects, in the units of Processing's diffuse term
//
//   Here n = 50 and m = 0.2 (the Gaussian matches cos^n(xi) when n = 2/m^2). Cook-Torrance
//   uses a dielectric, refractiveIndex(1.5) (eta = 1.5) like plastic or glass: Fresnel says such a surface
//   reflects only 4 % of the light head-on, so its highlight is dim unless the light grazes.
//
// Source: section 13.2 of the chapter (figures 13.3, 13.4 and 13.5 in one picture).
//
// Controls
//   mouse        moves the directional light (as ambient.pde)
//   f / g / p    FLAT_SHADING / GOURAUD_SHADING / PHONG_SHADING (default) for all six
//
// On screen: each sphere's model, its formula and parameter; the shading method and the detail
// at the top.
//
// What to look for
//   Phong's (R.V)^n highlight is half as wide as Blinn's (N.H)^n for the same n: the angle
//   between R and V is about twice xi, so Blinn needs about 4n to match. PROCESSING_SPECULAR
//   and BLINN_SPECULAR look the same: it is the same (N.H)^n, and Processing's missing
//   N.L > 0 test matters only for a light behind the surface (this mouse light always comes
//   from the viewer's side). The Blinn power and Gaussian spheres look alike (n = 2/m^2);
//   Trowbridge-Reitz has a smaller core and a wider, softer skirt. Cook-Torrance's highlight
//   is dim: 4 % Fresnel reflectance head-on. Press 'g': the sharp Phong highlight suffers
//   most from per-vertex lighting.
#include "processing.h"

int method = PHONG_SHADING;
const int models[6] = {PROCESSING_SPECULAR, PHONG_SPECULAR, BLINN_SPECULAR,
                       BLINN_GAUSSIAN, BLINN_TROWBRIDGE_REITZ, COOK_TORRANCE};

const char* methodName(int m) {
    return m == FLAT_SHADING ? "FLAT_SHADING" : m == GOURAUD_SHADING ? "GOURAUD_SHADING" : "PHONG_SHADING";
}

void report() {
    println(std::string("top: PROCESSING_SPECULAR, PHONG_SPECULAR, BLINN_SPECULAR (n = 50) | "
                        "bottom: BLINN_GAUSSIAN, BLINN_TROWBRIDGE_REITZ (m = 0.2), "
                        "COOK_TORRANCE (m = 0.2, eta = 1.5) | ") + methodName(method));
}

void setup() {
    size(720, 530, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == 'f') method = FLAT_SHADING;
    else if (key == 'g') method = GOURAUD_SHADING;
    else if (key == 'p') method = PHONG_SHADING;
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
    const char* names[6] = {"PROCESSING_SPECULAR", "PHONG_SPECULAR", "BLINN_SPECULAR",
                            "BLINN_GAUSSIAN", "BLINN_TROWBRIDGE_REITZ", "COOK_TORRANCE"};
    const char* terms[6] = {"(N·H)^n, also where N·L < 0   n = 50", "(R·V)^n   n = 50", "(N·H)^n where N·L > 0   n = 50",
                            "exp(-(ξ/m)²)   m = 0.2", "ellipsoid facets   m = 0.2", "F D G / (N·V)   m = 0.2, η = 1.5"};
    noLights();
    fill(230);
    textSize(14);
    textAlign(CENTER, TOP);
    text(std::string(methodName(method)) + " (f g p)   sphereDetail(40)   one plastic, one light, six models", width / 2, 8);
    textAlign(CENTER, BASELINE);
    for (int i = 0; i < 6; i++) {
        float x = width * (i % 3 + 0.5f) / 3, y = height * (i / 3 + 1.0f) / 2 - 22;
        textSize(13);
        fill(230);
        text(names[i], x, y);
        textSize(12);
        fill(180);
        text(terms[i], x, y + 15);
    }
}

void draw() {
    background(32);
    longLens();
    ambientLight(40, 40, 40);
    lightSpecular(255, 255, 255);  // must come before the light it applies to
    directionalLight(220, 220, 220, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    shadingMethod(method);
    sphereDetail(40);
    fill(160, 100, 30);            // an orange plastic ...
    specular(200, 200, 200);       // ... with a white highlight
    shininess(50);
    roughness(0.2f);
    refractiveIndex(1.5f);
    for (int i = 0; i < 6; i++) {
        specularModel(models[i]);
        pushMatrix();
        translate(width * (i % 3 + 0.5f) / 3, height * (i / 3 + 0.5f) / 2, 0);
        sphere(95);
        popMatrix();
    }
    labels();
}
