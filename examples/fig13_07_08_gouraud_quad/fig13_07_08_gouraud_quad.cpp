// fig13_07_08_gouraud_quad.cpp - Gouraud's bilinear interpolation on one quad, and the same
// quad with its normals interpolated instead (chapter 13, figures 13.7 and 13.8).
//
// What it teaches
//   A polygon A, B, C, D approximates a piece of a curved surface. Each vertex has the normal
//   of that surface, and so its own intensity I_A, I_B, I_C, I_D.
//   Gouraud shading (left, fig. 13.7) interpolates INTENSITIES, one scanline y_s at a time:
//     down the edges   I_L = (y_s - y_B)/(y_A - y_B) I_A + (y_A - y_s)/(y_A - y_B) I_B   (13.7)
//                      I_R = (y_s - y_C)/(y_D - y_C) I_D + (y_D - y_s)/(y_D - y_C) I_C
//     along the line   I_P = (x_R - x_P)/(x_R - x_L) I_L + (x_P - x_L)/(x_R - x_L) I_R   (13.6)
//   Phong shading (right, fig. 13.8) interpolates the NORMALS the same way, renormalises
//   N_P = normalize(...), and lights every point with its own normal.
//   The light here makes a highlight at the middle of the quad, where no vertex is: Gouraud
//   cannot show it (every I_P lies between the four corner values), Phong shading can.
//
//   Both quads are drawn by this sketch's own code, scanline by scanline, exactly as the
//   equations say: each scanline is a line() from x_L to x_R whose two ends have the stroke
//   colours I_L and I_R (a line blends its end colours linearly: that is eq. 13.6), and on the
//   right short segments whose ends are lit with the interpolated normal.
//   Intensity model (grey, 0..255): I = 255 (ka + kd max(N.L, 0) + ks max(R.V, 0)^n).
//
// Source: figures 13.7 ("グローシェーディング") and 13.8 ("フォンのスムーズシェーディング").
//
// Controls
//   mouse          the scanline y_s (mouseY) and the point P on it (mouseX), on either quad
//   UP / DOWN      shininess n x2 / /2
//   LEFT / RIGHT   turn the light left / right (about the vertical axis), 5 degrees a press
//   u / d          turn the light up / down (about the horizontal axis), 5 degrees a press
//
// What to look for
//   At the centre of the quad Phong shading shows a highlight of almost 255; Gouraud's I_P
//   there is the mean of the corners, far lower. The corner normals are tilted 37.9 degrees
//   from the view direction, so the highlight (where the normal is the half vector H) reaches
//   corner A only when H is tilted that far, i.e. the light about 76 degrees from the view
//   direction, up and to the left: press LEFT 14 times and u 7 times (70 degrees left, 46 up).
//   Now Gouraud shows the highlight too (I_A is about 250), but smeared over the whole quad,
//   while Phong shading keeps it in the corner.
#include <cstdio>
#include <string>

#include "processing.h"

float n = 32;            // shininess
// The light's direction: turned lightYaw to the right about the vertical axis and lightPitch
// up about the horizontal one (degrees). The start is the direction (0, -0.2, 1).
float lightYaw = 0, lightPitch = degrees(atan(0.2f));
const float ka = 0.10f, kd = 0.45f, ks = 0.55f;

// The quad, relative to its centre: A top left, B bottom left, C bottom right, D top right.
// A and D share a y, as do B and C, so every scanline crosses the edges AB and DC.
float ax = -95, ay = -120, bx = -140, by = 120, cx = 105, cy = 120, dx = 130, dy = -120;
// The normals of the curved surface the quad stands for: a bulge facing the viewer.
float nA[3], nB[3], nC[3], nD[3];

void setNormal(float* nrm, float x, float y, float z) {
    float len = sqrt(x * x + y * y + z * z);
    nrm[0] = x / len; nrm[1] = y / len; nrm[2] = z / len;
}

float L[3];  // toward the light, unit; set once a frame by aimLight()

void aimLight() {
    float yaw = radians(lightYaw), pitch = radians(lightPitch);
    L[0] = sin(yaw) * cos(pitch); L[1] = -sin(pitch); L[2] = cos(yaw) * cos(pitch);  // y is down
}

// The chapter's intensity for a normal, with the light L and the viewer V = (0, 0, 1).
float intensity(const float* N) {
    float NdotL = N[0] * L[0] + N[1] * L[1] + N[2] * L[2];
    float R[3];  // R = 2 (N.L) N - L, the mirror direction of L
    for (int i = 0; i < 3; i++) R[i] = 2 * NdotL * N[i] - L[i];
    float RdotV = R[2];
    float spec = (NdotL > 0 && RdotV > 0) ? pow(RdotV, n) : 0;
    return constrain(255 * (ka + kd * max(NdotL, 0.0f) + ks * spec), 0, 255);
}

void lerpNormal(const float* a, const float* b, float t, float* out) {
    for (int i = 0; i < 3; i++) out[i] = a[i] * (1 - t) + b[i] * t;
}

// One scanline y_s: where it crosses the left and right edges, and the weights of eq. 13.7.
struct Scan { float xL, xR, wA, wD; };  // I_L = wA I_A + (1 - wA) I_B, I_R = wD I_D + (1 - wD) I_C
Scan scanline(float ys) {
    Scan s;
    s.wA = (ys - by) / (ay - by);
    s.wD = (ys - cy) / (dy - cy);
    s.xL = s.wA * ax + (1 - s.wA) * bx;
    s.xR = s.wD * dx + (1 - s.wD) * cx;
    return s;
}

std::string fmt(const char* f, float v) {
    char buf[160];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

void setup() {
    size(800, 440, P3D);
    setNormal(nA, -0.55f, -0.55f, 1);
    setNormal(nB, -0.6f, 0.6f, 1);
    setNormal(nC, 0.55f, 0.6f, 1);
    setNormal(nD, 0.6f, -0.55f, 1);
}

void keyPressed() {
    if (key == CODED && keyCode == UP) n = min(n * 2, 1024.0f);
    if (key == CODED && keyCode == DOWN) n = max(n / 2, 1.0f);
    if (key == CODED && keyCode == LEFT) lightYaw = max(lightYaw - 5, -85.0f);
    if (key == CODED && keyCode == RIGHT) lightYaw = min(lightYaw + 5, 85.0f);
    if (key == 'u') lightPitch = min(lightPitch + 5, 85.0f);
    if (key == 'd') lightPitch = max(lightPitch - 5, -85.0f);
}

// The Phong-shaded intensity at a point of the quad: interpolate the normals down the edges
// (the weights of eq. 13.7), then along the scanline (eq. 13.6), renormalise, light it.
float phongIntensity(const Scan& s, float x) {
    float NL[3], NR[3], NP[3];
    lerpNormal(nB, nA, s.wA, NL);
    lerpNormal(nC, nD, s.wD, NR);
    lerpNormal(NL, NR, (x - s.xL) / (s.xR - s.xL), NP);
    float len = sqrt(NP[0] * NP[0] + NP[1] * NP[1] + NP[2] * NP[2]);
    for (int i = 0; i < 3; i++) NP[i] /= len;
    return intensity(NP);
}

// Draws one quad scanline by scanline; phong = interpolate normals instead of intensities.
void drawQuad(bool phong) {
    float IA = intensity(nA), IB = intensity(nB), IC = intensity(nC), ID = intensity(nD);
    if (!phong) {
        strokeWeight(1);
        for (float ys = ay + 0.5f; ys < by; ys += 1) {  // one line per pixel row
            Scan s = scanline(ys);
            float IL = s.wA * IA + (1 - s.wA) * IB;  // eq. 13.7
            float IR = s.wD * ID + (1 - s.wD) * IC;
            beginShape(LINES);  // eq. 13.6: a line blends its end colours I_L -> I_R
            stroke(IL); vertex(s.xL, ys);
            stroke(IR); vertex(s.xR, ys);
            endShape();
        }
        return;
    }
    // Phong: a strip of small quads every 2 rows, 48 across, each corner lit with its own
    // interpolated normal (fine enough that the blend between corners is invisible).
    noStroke();
    const int across = 48;
    for (float y0 = ay; y0 < by; y0 += 2) {
        float y1 = min(y0 + 2, by);
        Scan s0 = scanline(y0), s1 = scanline(y1);
        beginShape(QUAD_STRIP);
        for (int k = 0; k <= across; k++) {
            float u = float(k) / across;
            float x0 = lerp(s0.xL, s0.xR, u), x1 = lerp(s1.xL, s1.xR, u);
            fill(phongIntensity(s0, x0)); vertex(x0, y0);
            fill(phongIntensity(s1, x1)); vertex(x1, y1);
        }
        endShape();
    }
}

void draw() {
    aimLight();
    background(32);
    noLights();
    float px = width / 4.0f, py = height / 2.0f - 20;
    float ys = constrain(mouseY - py, ay + 0.5f, by - 0.5f);
    int side = mouseX < width / 2 ? 0 : 1;
    float xP = mouseX - (side == 0 ? px : 3 * px);
    Scan s = scanline(ys);
    xP = constrain(xP, s.xL, s.xR);
    float t = (xP - s.xL) / (s.xR - s.xL);

    float IA = intensity(nA), IB = intensity(nB), IC = intensity(nC), ID = intensity(nD);
    float IL = s.wA * IA + (1 - s.wA) * IB, IR = s.wD * ID + (1 - s.wD) * IC;
    float IPgouraud = (1 - t) * IL + t * IR;  // eq. 13.6
    float IPphong = phongIntensity(s, xP);

    for (int q = 0; q < 2; q++) {
        pushMatrix();
        translate(q == 0 ? px : 3 * px, py);
        drawQuad(q == 1);
        // the vertex normals, seen from the front (their x and y)
        stroke(120, 200, 255);
        strokeWeight(2);
        float vx[4] = {ax, bx, cx, dx}, vy[4] = {ay, by, cy, dy};
        float* vn[4] = {nA, nB, nC, nD};
        for (int i = 0; i < 4; i++) line(vx[i], vy[i], vx[i] + 40 * vn[i][0], vy[i] + 40 * vn[i][1]);
        // the scanline y_s, x_L, x_R and P, a little in front of the quad (z = 1, 2) so that
        // they are not hidden by the quad's own lines at z = 0
        stroke(255, 210, 0);
        strokeWeight(1);
        line(-185, ys, 1, 185, ys, 1);
        strokeWeight(7);
        point(s.xL, ys, 2);
        point(s.xR, ys, 2);
        stroke(255, 60, 60);
        point(xP, ys, 2);
        // labels: the corners with their intensities, x_L, x_R and P on the scanline
        fill(255);
        textSize(14);
        const char* names[4] = {"A", "B", "C", "D"};
        float I[4] = {IA, IB, IC, ID};
        for (int i = 0; i < 4; i++) {
            textAlign(CENTER, vy[i] < 0 ? BOTTOM : TOP);
            text(std::string(names[i]) + "   I_" + names[i] + fmt(" = %.0f", I[i]), vx[i], vy[i] + (vy[i] < 0 ? -8 : 8));
        }
        textAlign(RIGHT, CENTER);
        text("x_L", s.xL - 10, ys);
        textAlign(LEFT, CENTER);
        text("x_R", s.xR + 10, ys);
        textAlign(CENTER, BOTTOM);
        text("P", xP, ys - 6);
        // the values at P, under the quad
        textAlign(CENTER, TOP);
        textSize(15);
        if (q == 0) {
            text(fmt("I_L = %.1f", IL) + fmt("    I_R = %.1f", IR), 0, by + 34);
            fill(255, 120, 120);
            text(fmt("I_P = %.1f   (between I_L and I_R, always)", IPgouraud), 0, by + 56);
        } else {
            text("N_P = normalize(lerp(N_L, N_R, t))", 0, by + 34);
            fill(255, 120, 120);
            text(fmt("I_P = %.1f   (lit with its own normal)", IPphong), 0, by + 56);
        }
        popMatrix();
    }
    fill(230);
    textSize(15);
    textAlign(CENTER, TOP);
    text("Gouraud: interpolate intensities (13.6, 13.7)", px, 12);
    text("Phong: interpolate normals, light each point", 3 * px, 12);
    textAlign(LEFT, BOTTOM);
    textSize(13);
    fill(180);
    text(fmt("mouse: scanline and P    UP/DOWN: shininess n = %.0f", n) +
         fmt("    LEFT/RIGHT, u/d: turn the light (now %.0f°", abs(lightYaw)) + (lightYaw < 0 ? " left, " : " right, ") +
         fmt("%.0f°", abs(lightPitch)) + (lightPitch < 0 ? " down)" : " up)"),
         12, height - 8);
}
