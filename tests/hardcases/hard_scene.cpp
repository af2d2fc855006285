// hard_scene.cpp - one bad-input scene (or its fallback twin) per key, for test_hardcases.sh.
//
// The case is chosen by a key delivered with --events ("1 key a"): events at frame 1 arrive
// before the first draw(), so every frame draws the chosen case. No key: a normal lit sphere.
// Cases that must act in setup() (size()) are chosen by the environment variable HARD_SETUP,
// because setup() runs before any event is delivered.
#include <climits>
#include <cmath>
#include <cstdlib>
#include <string>

#include "processing.h"

static int sel = 0;  // the key of the case; 0 = default scene

void setup() {
  const char* s = std::getenv("HARD_SETUP");
  std::string setupCase = s ? s : "";
  if (setupCase == "size_twice") {
    size(200, 150);
    size(300, 300);  // ignored, one message
  } else if (setupCase == "size_zero") {
    size(0, 0);  // -> 100x100, one message
  } else if (setupCase == "size_huge") {
    size(7400, 7400);  // 7400^2 * 20 bytes > the 1 GB budget: single-sampled
  } else if (setupCase == "size_16k") {
    size(16384, 16384);  // the largest: 1 GB of RGBA to read back (run under ulimit -v)
  } else if (setupCase == "size_100") {
    size(100, 100);
  } else {
    size(200, 150);
  }
  noStroke();
}

void keyPressed() { sel = key; }

// The common start of every scene: background, no lights yet, origin at the centre.
static void begin() {
  background(32);
  translate(width / 2.0f, height / 2.0f, 0);
  fill(200, 120, 80);
  specular(0);
  shininess(1);
  specularModel(PROCESSING_SPECULAR);
  roughness(0.3f);
}

// Lit by one white point light with a specular component, for the highlight cases.
static void specularLights() {
  ambientLight(40, 40, 40);
  lightSpecular(255);
  pointLight(200, 200, 200, -60, -60, 120);
  specular(255);
}

static void defaultSphere() {
  lights();
  sphere(50);
}

void draw() {
  begin();
  switch (sel) {
    // sphereDetail below the minimum clamps silently to (3, 2)
    case 'a': lights(); sphereDetail(0); sphere(50); break;
    case 'b': lights(); sphereDetail(1); sphere(50); break;
    case 'c': lights(); sphereDetail(2); sphere(50); break;
    case 'd': lights(); sphereDetail(-7); sphere(50); break;
    case 'e': lights(); sphereDetail(3, 2); sphere(50); break;
    // sphereDetail above 720 -> 720, one message (small sphere: 720x720 is ~1M triangles)
    case 'f': lights(); sphereDetail(10000); sphere(10); break;
    case 'g': lights(); sphereDetail(INT_MAX); sphere(10); break;
    case 'h': lights(); sphereDetail(720); sphere(10); break;
    // radius 0 / NaN -> nothing drawn
    case 'i': lights(); sphere(0); break;
    case 'j': lights(); sphere(NAN); break;
    case 'z': lights(); break;  // background only
    // negative radius -> the same picture as the positive radius
    case 'k': lights(); sphere(-50); break;
    // scale(0) -> nothing; scale(1,1,0) -> a flat disc
    case 'l': lights(); scale(0); sphere(50); break;
    case 'm': lights(); scale(1, 1, 0); sphere(50); break;
    // a directional light without direction adds no diffuse/specular
    case 'n': lights(); directionalLight(255, 0, 0, 0, 0, 0); sphere(50); break;
    // a 9th light is ignored
    case 'p':
    case 'q':
      for (int i = 0; i < 8; i++)
        pointLight(30, 30, 30, -100 + 25 * i, -60, 100);
      if (sel == 'p') pointLight(255, 0, 0, 100, 0, 100);
      sphere(50);
      break;
    // lightFalloff(0, 0, 0) -> (1, 0, 0)
    case 'r':
    case 's':
      ambientLight(30, 30, 30);
      if (sel == 'r') lightFalloff(0, 0, 0); else lightFalloff(1, 0, 0);
      pointLight(255, 255, 255, -60, -60, 120);
      sphere(50);
      break;
    // fill out of range clamps, NaN -> 0
    // (float levels: clamped silently. Whole numbers follow colorCalc(int)'s rule: cases _ and :.)
    case 't': lights(); fill(-50.0f); sphere(50); break;
    case 'u': lights(); fill(0); sphere(50); break;
    case 'v': lights(); fill(300.0f); sphere(50); break;
    case 'w': lights(); fill(255); sphere(50); break;
    case 'x': lights(); fill(NAN); sphere(50); break;
    case '_': lights(); fill(300); sphere(50); break;  // 0x0000012C: alpha 0, nothing drawn
    case ':': lights(); fill(-50); sphere(50); break;  // 0xFFFFFFCE: opaque, near white
    // shininess 0 (pow(0,0) = 1), 1, negative, negative from map(mouseX)
    case 'y': specularLights(); shininess(0); sphere(50); break;
    case 'A': specularLights(); shininess(1); sphere(50); break;
    case 'B': specularLights(); shininess(-5); sphere(50); break;
    case 'C': specularLights(); shininess(map(mouseX, 0, width, 0, 50)); sphere(50); break;
    // popMatrix() without pushMatrix(): ignored
    case 'D': popMatrix(); defaultSphere(); break;
    // unknown specular model: the current one stays
    case 'E': specularLights(); shininess(20); specularModel(PHONG_SPECULAR); specularModel(99); sphere(50); break;
    case 'F': specularLights(); shininess(20); specularModel(PHONG_SPECULAR); sphere(50); break;
    // roughness 0 / NaN -> 0.3
    case 'G': specularLights(); specularModel(COOK_TORRANCE); roughness(0); sphere(50); break;
    case 'H': specularLights(); specularModel(COOK_TORRANCE); roughness(0.3f); sphere(50); break;
    case 'I': specularLights(); specularModel(COOK_TORRANCE); roughness(NAN); sphere(50); break;
    // controls: the fallback comparisons above are not vacuous (each knob changes the picture)
    case 'o': lights(); directionalLight(255, 0, 0, 0, 0, -1); sphere(50); break;
    case 'J': specularLights(); specularModel(COOK_TORRANCE); roughness(0.05f); sphere(50); break;
    case 'K': specularLights(); shininess(20); sphere(50); break;
    // huge radius: the eye is inside, the far wall lies past the far plane (cameraZ * 10)
    case 'L': lights(); sphere(1e30f); break;
    case 'T': lights(); sphere(3.4e38f); break;
    case 'M': lights(); sphere(1e6f); break;
    // the eye inside a sphere whose inside is in view: every pixel is the lit inside
    case 'P': lights(); sphere(1000); break;
    case 'U': lights(); translate(0, 0, 259.8f - 150); sphere(200); break;
    // far from the origin: off screen, past the far plane, and far but in view (a small dot)
    case 'N': lights(); translate(1e7f, 0, 0); sphere(50); break;
    case 'O': lights(); translate(0, 0, -1e6f); sphere(50); break;
    case 'Q': lights(); translate(0, 0, -800); sphere(50); break;
    // behind the camera (eye at z = 259.8 looking toward -z)
    case 'R': lights(); translate(0, 0, 400); sphere(50); break;
    // negative scale: mirrored (odd) and point-reflected (even number of flips)
    case 'S': lights(); scale(-1, 1, 1); sphere(50); break;
    case 'V': lights(); scale(-1, -1, 1); sphere(50); break;
    case 'W': lights(); scale(-1); sphere(50); break;
    case 'X': lights(); rotateZ(PI); sphere(50); break;
    // NaN / Inf in a transform, degenerate cameras and projections: the call is ignored
    case 'Y': translate(NAN, 0, 0); defaultSphere(); break;
    case 'Z': scale(INFINITY); defaultSphere(); break;
    case '6': rotate(NAN); defaultSphere(); break;
    case '1': camera(0, 0, 0, 0, 0, 0, 0, 1, 0); defaultSphere(); break;
    case '2': camera(100, 75, 200, 100, 75, 0, 0, 0, 1); defaultSphere(); break;
    case '3': perspective(0, 4 / 3.0f, 10, 1000); defaultSphere(); break;
    case '4': perspective(PI / 3, 4 / 3.0f, 10, 5); defaultSphere(); break;
    case '5': ortho(0, 0, 0, 0); defaultSphere(); break;
    // A concave polygon of 5,000 vertices (it was filled as a fan past 4,096): a star of
    // 2,500 points, radii 60 and 20, white on black, unlit.
    case '7':
      background(0);
      noLights();
      fill(255);
      beginShape();
      for (int i = 0; i < 5000; i++) {
        float a = i * PI / 2500, r = i % 2 ? 20 : 60;
        vertex(r * std::cos(a), r * std::sin(a));
      }
      endShape(CLOSE);
      break;
    // Lights at a NaN or infinite place or colour are ignored with a message (a NaN point
    // light used to poison the shading; a NaN ambient light to light nothing silently).
    case '8': lights(); pointLight(255, 255, 255, NAN, 0, 100); spotLight(255, 0, 0, 0, 0, 100, 0, 0, -1, INFINITY, 2); sphere(50); break;
    case '9': ambientLight(NAN, 100, 100); directionalLight(200, 200, 200, 0, 0, -1); sphere(50); break;
    case '0': directionalLight(200, 200, 200, 0, 0, -1); sphere(50); break;
    // A translation that overflows is ignored with a message: the third one brings it back.
    case '!': translate(3e38f, 0, 0); translate(3e38f, 0, 0); translate(-3e38f, 0, 0); defaultSphere(); break;
    // beginShape() never ended: one message over the whole run, the rest drawn.
    case '@': beginShape(); vertex(0, 0); vertex(50, 0); vertex(0, 50); defaultSphere(); break;
    // issue 18's calls (2D primitives, colorMode, noise): one message each, the sketch goes on
    case '.': colorMode(RGB, 0); defaultSphere(); break;             // ignored: as the default
    case ',': ellipse(0, 0, -80, -60); break;                        // == ellipse(0, 0, 80, 60)
    case '/': ellipse(0, 0, 80, 60); break;
    case '~': rect(NAN, 0, 50, 50); break;                           // not drawn
    case '%': rect(-40, -30, 80, 60, -10); break;                    // == square corners
    case '&': rect(-40, -30, 80, 60); break;
    case '(': arc(0, 0, 100, 100, -1e30f, 0); break;                 // no endless loop
    case ')': noiseDetail(1 << 30); rect(-40, -30, 80, 60 * noise(frameCount)); break;
    case '+': bezierDetail(-5); bezier(-60, -40, 60, -40, 60, 40, -60, 40); break;  // detail 1
    case '=': bezierDetail(1); bezier(-60, -40, 60, -40, 60, 40, -60, 40); break;
    default: defaultSphere(); break;
  }
}
