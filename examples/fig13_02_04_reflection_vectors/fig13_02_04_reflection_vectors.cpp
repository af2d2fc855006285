// fig13_02_04_reflection_vectors.cpp - the vectors of specular reflection at one surface
// point, live in 3D (chapter 13, figures 13.2 and 13.4).
//
// What it teaches
//   Every reflection model of the chapter is a function of a few unit vectors at the point P:
//     N  the surface normal
//     L  toward the light            alpha = angle(N, L), the angle of incidence
//     V  toward the eye
//     R  the mirror direction of L:  R = 2 (N.L) N - L          (fig. 13.2)
//     H  the half vector:            H = (L + V) / |L + V|      (eq. 13.2, fig. 13.4)
//   and the angles between them:
//     gamma = angle(R, V)   Phong (13.1):   I = W(alpha) I_i cos^n gamma = W I_i (R.V)^n
//     xi    = angle(N, H)   Blinn, Cook-Torrance: the facet distribution D(xi)
//   Cook-Torrance (13.3): rho_s = (F / pi) D G / ((N.L)(N.V)), with the Fresnel reflectance
//   F of the angle between V and H, Beckmann's D(xi) (13.5) and the masking/shadowing G.
//   Move the light and the eye and watch the numbers: when V lies on R, gamma = 0 and Phong's
//   term is 1; at the same moment H = N, xi = 0, and Blinn's term is 1 too.
//   (The values are computed by the same functions the runtime and build/bin/brdf use:
//   runtime/shading/brdf.h.)
//
// Source: figures 13.2 ("鏡面反射") and 13.4 ("ブリンのモデル") of the chapter.
//
// Controls
//   mouse          moves the light L (x: around the normal, y: from overhead to grazing)
//   e / l          the mouse moves the eye V / the light L
//   UP / DOWN      shininess n x2 / /2 (Phong, Blinn)
//   RIGHT / LEFT   roughness m +0.05 / -0.05 (Cook-Torrance's Beckmann D)
#include <cstdio>
#include <string>

#include <glm/glm.hpp>

#include "../../runtime/shading/brdf.h"
#include "processing.h"

using glm::vec3;

float n = 20;           // shininess of (R.V)^n and (N.H)^n
float m = 0.3f;         // Beckmann roughness
const float eta = 1.5f; // refractive index for F (glass-like plastic)
bool mouseMovesEye = false;
float lightTheta = radians(40), lightPhi = radians(200);  // angle from N, azimuth
float eyeTheta = radians(45), eyePhi = radians(-10);
const float tilt = -0.42f, spin = 0.55f;  // how we look at the scene

// A unit vector theta away from N = up (-y, as y points down on screen), at azimuth phi.
vec3 fromAngles(float theta, float phi) {
    return vec3(sin(theta) * cos(phi), -cos(theta), sin(theta) * sin(phi));
}

std::string fmt(const char* f, float v) {
    char buf[128];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

float angleDeg(vec3 a, vec3 b) { return degrees(acos(constrain(glm::dot(a, b), -1.0f, 1.0f))); }

void setup() {
    size(760, 460, P3D);
}

void keyPressed() {
    if (key == 'e') mouseMovesEye = true;
    if (key == 'l') mouseMovesEye = false;
    if (key == CODED && keyCode == UP) n = min(n * 2, 2048.0f);
    if (key == CODED && keyCode == DOWN) n = max(n / 2, 1.0f);
    if (key == CODED && keyCode == RIGHT) m = min(m + 0.05f, 1.0f);
    if (key == CODED && keyCode == LEFT) m = max(m - 0.05f, 0.05f);
}

// A label that faces the screen at a point of the tilted scene (undo the scene's rotation).
void label(const std::string& s, vec3 p) {
    pushMatrix();
    translate(p.x, p.y, p.z);
    rotateY(-spin);
    rotateX(-tilt);
    text(s, 0, 0);
    popMatrix();
}

void arrow(vec3 d, float len, const std::string& name) {
    vec3 tip = d * len;
    line(0, 0, 0, tip.x, tip.y, tip.z);
    // two barbs in the plane of d and a direction across it
    vec3 side = glm::cross(d, vec3(0, 0, 1));
    if (glm::length(side) < 1e-3f) side = glm::cross(d, vec3(1, 0, 0));
    side = glm::normalize(side);
    for (float s : {-1.0f, 1.0f}) {
        vec3 b = tip - d * 14.0f + side * (6.0f * s);
        line(tip.x, tip.y, tip.z, b.x, b.y, b.z);
    }
    label(name, tip * 1.08f);
}

// The arc between unit vectors a and b at radius r, with its name at the middle.
void arc3(vec3 a, vec3 b, float r, const std::string& name) {
    vec3 prev = a * r;
    for (int i = 1; i <= 24; i++) {
        vec3 v = glm::normalize(glm::mix(a, b, i / 24.0f)) * r;
        line(prev.x, prev.y, prev.z, v.x, v.y, v.z);
        prev = v;
    }
    vec3 mid = glm::mix(a, b, 0.5f);
    if (glm::length(mid) > 1e-3f) label(name, glm::normalize(mid) * (r + 14));
}

void draw() {
    if (mouseMovesEye) {
        eyePhi = map(mouseX, 0, width, -PI, PI);
        eyeTheta = radians(constrain(map(mouseY, 0, height, 0, 88), 0, 88));
    } else {
        lightPhi = map(mouseX, 0, width, -PI, PI);
        lightTheta = radians(constrain(map(mouseY, 0, height, 0, 88), 0, 88));
    }
    vec3 N(0, -1, 0);
    vec3 L = fromAngles(lightTheta, lightPhi);
    vec3 V = fromAngles(eyeTheta, eyePhi);
    vec3 R = p3d::brdf::reflect(L, N);          // 2 (N.L) N - L
    vec3 H;
    bool hasH = p3d::brdf::halfVector(L, V, H);  // (L + V) / |L + V|
    float NdotL = glm::dot(N, L), NdotV = glm::dot(N, V), RdotV = glm::dot(R, V);
    float NdotH = glm::dot(N, H), VdotH = glm::dot(V, H);

    background(28);
    noLights();
    pushMatrix();
    translate(width * 0.33f, height * 0.62f, 0);
    rotateX(tilt);
    rotateY(spin);
    // the surface: a grid on the plane y = 0, and the point P
    stroke(90);
    strokeWeight(1);
    for (float x = -160; x <= 160; x += 40) line(x, 0, -160, x, 0, 160);
    for (float z = -160; z <= 160; z += 40) line(-160, 0, z, 160, 0, z);
    strokeWeight(3);
    textSize(20);
    textAlign(CENTER, CENTER);
    stroke(255);           fill(255);           arrow(N, 170, "N");
    stroke(255, 210, 60);  fill(255, 210, 60);  arrow(L, 170, "L");
    stroke(90, 220, 255);  fill(90, 220, 255);  arrow(R, 170, "R");
    stroke(120, 255, 120); fill(120, 255, 120); arrow(V, 170, "V");
    if (hasH) { stroke(255, 110, 220); fill(255, 110, 220); arrow(H, 125, "H"); }
    strokeWeight(1.5f);
    textSize(18);
    stroke(255, 210, 60);  fill(255, 210, 60);  arc3(N, L, 60, "α");
    stroke(90, 220, 255);  fill(90, 220, 255);  arc3(R, V, 100, "γ");
    if (hasH) { stroke(255, 110, 220); fill(255, 110, 220); arc3(N, H, 80, "ξ"); }
    strokeWeight(8);
    stroke(255);
    point(0, 0, 0);
    popMatrix();

    // the numbers, in window pixels
    float phongTerm = NdotL > 0 ? p3d::brdf::phong(RdotV, n) : 0;
    float blinnTerm = NdotL > 0 ? p3d::brdf::blinnPhong(NdotH, n) : 0;
    float F = hasH ? p3d::brdf::fresnelDielectric(VdotH, eta) : 0;
    float D = hasH ? p3d::brdf::beckmann(NdotH, m) : 0;
    float G = hasH ? p3d::brdf::geometry(NdotH, NdotV, NdotL, VdotH) : 0;
    float rho = p3d::brdf::cookTorrance(N, L, V, m, eta, 0.0f);
    float x = width * 0.6f, y = 36;
    textAlign(LEFT, BASELINE);
    textSize(15);
    fill(255, 210, 60);   text(fmt("α = %5.1f°   incidence, angle(N, L)", angleDeg(N, L)), x, y);
    fill(90, 220, 255);   text(fmt("γ = %5.1f°   angle(R, V)", angleDeg(R, V)), x, y + 22);
    fill(255, 110, 220);  text(hasH ? fmt("ξ = %5.1f°   angle(N, H)", angleDeg(N, H)) : "ξ: H undefined (L = -V)", x, y + 44);
    fill(230);
    text(fmt("N·L = %.3f", NdotL) + fmt("    N·V = %.3f", NdotV), x, y + 74);
    text(fmt("Phong  (R·V)^n = %.4f", phongTerm), x, y + 110);
    text(fmt("Blinn  (N·H)^n = %.4f", blinnTerm), x, y + 132);
    fill(170);
    text(fmt("n = %.0f", n) + "   (0 where N·L ≤ 0)", x, y + 154);
    fill(230);
    text("Cook-Torrance", x, y + 190);
    text("ρs = F/π · D G / ((N·L)(N·V))", x, y + 212);
    text(fmt("   = %.4f", rho), x, y + 234);
    fill(170);
    text(fmt("F(V·H) = %.4f", F) + fmt("   (η = %.2f)", eta), x, y + 256);
    text(fmt("D(ξ) = %.4f", D) + fmt("   (Beckmann, m = %.2f)", m), x, y + 278);
    text(fmt("G = %.4f", G), x, y + 300);
    fill(150);
    textSize(13);
    text(std::string("mouse moves ") + (mouseMovesEye ? "the eye V" : "the light L") +
         "    e / l: eye / light    UP/DOWN: n    LEFT/RIGHT: m", 14, height - 12);
}
