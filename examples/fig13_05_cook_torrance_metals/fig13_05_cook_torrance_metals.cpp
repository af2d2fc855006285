// fig13_05_cook_torrance_metals.cpp - Cook-Torrance's model on five metals (chapter 13, fig. 13.5).
//
// What it teaches
//   Cook and Torrance improved Blinn's facet model so that it suits metals (eq. 13.3):
//
//       rho_s = (F / pi) * D * G / ((N.L) (N.V))
//
//     D  Beckmann's facet distribution (eq. 13.5): exp(-(tan(xi) / m)^2) / (4 m^2 cos^4(xi)),
//        xi = angle(N, H), m = roughness(): small m = a smooth, mirror-like metal.
//     G  how much the V-shaped grooves between facets hide (mask) or shadow each other, 0..1.
//     F  Fresnel's reflectance (eq. 13.4): how much light the material reflects, from its
//        refractive index and the angle. A metal's index is complex, eta + ik, and differs per
//        wavelength, so F has a colour: gold reflects red and green but less blue.
//   metal(GOLD) etc. sets measured (eta, k) at 650/550/450 nm (R, G, B). The colour of a metal
//   is the colour of its highlight: metals have (almost) no diffuse reflection, so fill() is
//   near black here and the highlight colour comes from F alone (specular and light are white).
//
// Source: figure 13.5 ("Cook-Torrance のモデル": Fe, Al, Au, Ag, Cu) of the chapter.
//
// Controls
//   mouse        moves the directional light (as ambient.pde)
//   UP / DOWN    roughness m x1.25 / /1.25 (all five spheres)
//
// On screen: the model, the shading method, the roughness m and the detail at the top; under
// each sphere the metal and its head-on Fresnel reflectance F0 per channel (R, G, B), computed
// here from the same (eta, k) that metal() uses (runtime/shading/metals.h, brdf.h).
//
// What to look for
//   Iron is greyish and darker (it reflects only about half the light), aluminium and silver
//   are bright and neutral, gold is yellow and copper orange-pink: the same model and the
//   same white light, only the refractive index differs. Head-on, F is about 0.5 for Fe,
//   0.92 for Al, (0.94, 0.85, 0.39) for Au, 0.96 for Ag and (0.94, 0.63, 0.55) for Cu (R, G, B).
//   DOWN (smoother): the highlight gets smaller and brighter, since D keeps the same total.
#include <cstdio>

#include "../../runtime/shading/brdf.h"
#include "../../runtime/shading/metals.h"
#include "processing.h"

float m = 0.3f;  // Beckmann roughness
const int metals[5] = {IRON, ALUMINIUM, GOLD, SILVER, COPPER};

void report() {
    char buf[160];
    std::snprintf(buf, sizeof buf, "COOK_TORRANCE, PHONG_SHADING, roughness m = %.3f; "
                  "left to right: Fe Al Au Ag Cu", m);
    println(buf);
}

void setup() {
    size(720, 260, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == CODED && keyCode == UP) m = min(m * 1.25f, 1.0f);
    else if (key == CODED && keyCode == DOWN) m = max(m / 1.25f, 0.05f);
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
    std::snprintf(buf, sizeof buf, "COOK_TORRANCE   PHONG_SHADING   roughness m = %.3f   sphereDetail(48)", m);
    text(buf, width / 2, 10);
    textAlign(CENTER, BASELINE);
    for (int i = 0; i < 5; i++) {
        const p3d::brdf::MetalPreset& metal = p3d::brdf::kMetals[i];
        float x = width * (i + 0.5f) / 5;
        textSize(14);
        fill(230);
        text(std::string(metal.symbol) + "  " + metal.name, x, 214);
        double f0[3];
        for (int c = 0; c < 3; c++) f0[c] = p3d::brdf::fresnelConductor(1.0, metal.n[c], metal.k[c]);
        std::snprintf(buf, sizeof buf, "F0 = %.2f %.2f %.2f", f0[0], f0[1], f0[2]);
        textSize(12);
        fill(180);
        text(buf, x, 230);
    }
    fill(150);
    text("mouse: light   UP/DOWN: roughness m", width / 2, height - 8);
}

void draw() {
    background(32);
    longLens();
    ambientLight(20, 20, 20);
    lightSpecular(255, 255, 255);  // white: the colour of each highlight is the metal's own
    directionalLight(255, 255, 255, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    specularModel(COOK_TORRANCE);
    shadingMethod(PHONG_SHADING);
    sphereDetail(48);
    fill(8, 8, 8);              // almost no diffuse reflection (ambient follows fill)
    specular(110, 110, 110);    // ks: scales F D G / (N.V), whose peak is well above 1
    roughness(m);
    for (int i = 0; i < 5; i++) {
        metal(metals[i]);
        pushMatrix();
        translate(width * (i + 0.5f) / 5, height / 2, 0);
        sphere(62);
        popMatrix();
    }
    labels();
}
