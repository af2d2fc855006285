// fig13_06_constant_vs_smooth.cpp - constant (flat) vs smooth shading (chapter 13, fig. 13.6).
//
// What it teaches
//   A sphere is drawn as polygons. Constant shading computes the brightness once per polygon
//   (at its centre, with the polygon's own normal) and paints the whole polygon with it:
//
//       I_polygon = kd * I_light * max(N_face . L, 0)      (one value for every pixel)
//
//   so the brightness jumps at every border. Our eyes exaggerate a jump in brightness (the
//   Mach band effect): just beside each border the lighter polygon looks lighter still and the
//   darker one darker, so the facets stand out even more than the numbers say.
//   Smooth shading computes the brightness at the vertices, with normals of the true sphere,
//   and blends it across each polygon (Gouraud, eqs. 13.6-13.7): no jumps, a round look from
//   the very same polygons.
//   The material is matte (diffuse only, no highlight) so that only the shading method differs.
//
// Source: figure 13.6 ("コンスタントシェーディングとスムーズシェーディング") of the chapter:
//   (a) left, FLAT_SHADING; (b) right, GOURAUD_SHADING. Same sphere, same light.
//
// Controls
//   mouse        moves the directional light (as ambient.pde)
//   UP / DOWN    sphereDetail +1 / -1 (3..60): the number of segments around the sphere
//
// On screen: each sphere's shading method at the top; the detail and the material under them.
//
// What to look for
//   Left: bright and dark stripes along each polygon border, strongest where the brightness
//   changes fastest (towards the shadow). Right: the same 12 x 12 polygons look round, except
//   for the outline, which stays polygonal (smooth shading changes the colours, not the shape).
//   Look closely at the right sphere at low detail: the brightness is continuous but its slope
//   changes at each border, and faint ridges (weaker Mach bands) remain.
#include "processing.h"

int detail = 12;

void report() {
    println("left FLAT_SHADING | right GOURAUD_SHADING | sphereDetail(" + std::to_string(detail) +
            ") | diffuse only");
}

void setup() {
    size(600, 350, P3D);
    noStroke();
    report();
}

void keyPressed() {
    if (key == CODED && keyCode == UP) detail = min(detail + 1, 60);
    else if (key == CODED && keyCode == DOWN) detail = max(detail - 1, 3);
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
    noLights();
    fill(230);
    textSize(14);
    textAlign(CENTER, TOP);
    text("(a) FLAT_SHADING", width / 4, 8);
    text("(b) GOURAUD_SHADING", 3 * width / 4, 8);
    fill(180);
    textSize(12);
    text("constant: one colour per polygon", width / 4, 26);
    text("smooth: vertex colours blended", 3 * width / 4, 26);
    fill(230);
    textSize(14);
    textAlign(CENTER, BASELINE);
    text("sphereDetail(" + std::to_string(detail) + ")   diffuse only (no highlight)", width / 2, height - 26);
    fill(150);
    textSize(12);
    text("mouse: light   UP/DOWN: sphereDetail +1 / -1", width / 2, height - 8);
}

void draw() {
    background(32);
    longLens();
    ambientLight(30, 30, 30);
    directionalLight(230, 230, 230, map(mouseX, 0, width, 1, -1), map(mouseY, 0, height, 1, -1), -1);

    sphereDetail(detail);
    fill(210, 200, 180);   // a matte, slightly warm clay
    specular(0);           // diffuse only: no highlight to distract (and no lightSpecular)
    int methods[2] = {FLAT_SHADING, GOURAUD_SHADING};
    for (int i = 0; i < 2; i++) {
        shadingMethod(methods[i]);
        pushMatrix();
        translate(width * (i + 0.5f) / 2, height / 2, 0);
        rotateX(0.35f);    // tilt the pole towards us: the facets are easier to read
        sphere(120);
        popMatrix();
    }
    labels();
}
