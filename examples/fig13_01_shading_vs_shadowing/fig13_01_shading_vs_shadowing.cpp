// fig13_01_shading_vs_shadowing.cpp - shading versus shadowing, local versus global
// illumination (chapter 13, figure 13.1).
//
// What it teaches
//   Shading (陰付け, fig. 13.1a): how bright each point of the sphere is depends on the angle
//   between its normal and the light (here P3D's diffuse term max(N.L, 0)); the side turned
//   away from the light is dark. Every shape in this runtime is shaded.
//   Shadowing (影付け, fig. 13.1b): the floor behind the sphere, seen from the light, gets no
//   direct light at all. Shading alone never produces it: each point is lit by its own normal
//   and the light, and nothing tells it that the sphere stands in the way. Press s.
//
//   The shadow is drawn by planar projection: the sphere squashed onto the floor plane along
//   the rays from the point light (the matrix M = l p^T - (p.l) I for the floor plane p and the
//   light l, given to applyMatrix(); the textbook's (p.l) I - l p^T is the same projection
//   times -1, see draw()), and drawn in the colour the floor has where the light
//   does not reach: ambient light only. That is exact for a point light and a flat floor; a
//   shadow map (render the depth seen from the light, then test each pixel against it) does
//   the same for any receiver.
//
//   Local illumination (局所照明, what P3D and this runtime compute) uses only the light that
//   comes straight from the light sources: the direct light. Global illumination (大域照明)
//   adds the indirect light: light that reached the point after bouncing off other surfaces.
//   It would add, here: the floor lit from below by the sphere and the sphere's dark side
//   lit by the bright floor (so it is not black), colour bleeding (the orange floor tinting
//   the sphere's underside), a soft shadow edge from a light of finite size, and the sphere
//   reflected in a glossy floor. Ray tracing, radiosity and path tracing compute these; the
//   constant ambient term is local illumination's stand-in for all of them.
//
// Source: figure 13.1 ("シェーディングとシャドウイング") and section 13.1 of the chapter.
//
// Controls
//   mouse          moves the point light over the scene (x: left/right, y: front/back)
//   s              shadow on/off (shadowing)
//   a              ambient light on/off: with it off, both the dark side and the shadow are
//                  black: what is left there in a real room is exactly global illumination
#include <string>

#include "processing.h"

bool showShadow = true;
bool ambientOn = true;
const float floorY = 120;     // the floor plane y = floorY (y points down, as on screen)
const float radius = 70;
const float sphereY = floorY - radius - 40;  // the sphere floats 40 above the floor

void setup() {
    size(640, 400, P3D);
}

void keyPressed() {
    if (key == 's') showShadow = !showShadow;
    if (key == 'a') ambientOn = !ambientOn;
}

// The floor as a grid of quads: P3D lights per vertex, so a single big quad could not show
// the pool of light under a point light.
void drawFloor() {
    fill(230, 150, 90);
    const float x0 = -420, x1 = 420, z0 = -420, z1 = 260, step = 20;
    for (float z = z0; z < z1; z += step) {
        beginShape(QUAD_STRIP);
        normal(0, -1, 0);  // facing up (y points down)
        for (float x = x0; x <= x1; x += step) {
            // this order winds clockwise on screen seen from above: P3D's front face
            // (a back face would be lit with -N, from below)
            vertex(x, floorY, z + step);
            vertex(x, floorY, z);
        }
        endShape();
    }
}

void draw() {
    background(20);
    camera(0, -150, 520, 0, 20, 0, 0, 1, 0);
    // the light: above the scene, moved by the mouse
    float lx = map(mouseX, 0, width, -260, 260);
    float lz = map(mouseY, 0, height, -220, 220);
    float ly = -230;
    noStroke();
    if (ambientOn) ambientLight(60, 60, 60);
    pointLight(255, 255, 255, lx, ly, lz);

    drawFloor();

    pushMatrix();  // the sphere: shading
    translate(0, sphereY, 0);
    fill(90, 140, 220);
    sphere(radius);
    popMatrix();

    if (showShadow) {
        // Planar projected shadow: M = l p^T - (p.l) I with the floor plane p = (0, 1, 0, -y)
        // (lifted 0.5 toward the light so it wins the depth test) and the light l = (lx, ly, lz, 1).
        // A point x goes to M x = l (p.x) - x (p.l): on the line through l and x, and on the
        // plane. (The textbook sign, (p.l) I - l p^T, is the same projection with w < 0, which
        // the clipper would throw away.)
        float p[4] = {0, 1, 0, -(floorY - 0.5f)};
        float l[4] = {lx, ly, lz, 1};
        float pl = p[0] * l[0] + p[1] * l[1] + p[2] * l[2] + p[3] * l[3];
        float m[4][4];
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) m[i][j] = l[i] * p[j] - (i == j ? pl : 0);
        // In the shadow only the ambient term remains: the floor's colour times the ambient
        // light, 60/255 (or 0 with the ambient light off). Drawn unlit, as that colour.
        noLights();
        float k = ambientOn ? 60 / 255.0f : 0;
        fill(230 * k, 150 * k, 90 * k);
        pushMatrix();
        applyMatrix(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1], m[1][2], m[1][3],
                    m[2][0], m[2][1], m[2][2], m[2][3], m[3][0], m[3][1], m[3][2], m[3][3]);
        translate(0, sphereY, 0);
        sphere(radius);
        popMatrix();
    }

    // the light itself, as a small unlit dot
    noLights();
    pushMatrix();
    translate(lx, ly, lz);
    fill(255, 255, 200);
    sphere(6);
    popMatrix();

    camera();  // text in window pixels
    fill(230);
    textSize(15);
    text(std::string("shading: the sphere's dark side") + (showShadow ? "      shadowing: its shadow on the floor" : ""), 14, 24);
    fill(160);
    textSize(13);
    text(std::string("mouse: move the light    s: shadow ") + (showShadow ? "on" : "off") +
         "    a: ambient light " + (ambientOn ? "on" : "off") + "    (local illumination)", 14, 44);
}
