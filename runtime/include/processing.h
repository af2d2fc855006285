// processing.h - the one header a sketch includes.
//
// A C++ port of the part of Processing 4's API that the shading chapter uses, with P3D's
// semantics (see docs/porting-guide.md for every difference from Java Processing).
//
// A sketch is a .cpp file in sketches/ that defines free functions, exactly as in Processing:
//
//   #include "processing.h"
//   void setup() { size(400, 300, P3D); noStroke(); }
//   void draw()  { background(32); lights(); translate(width / 2, height / 2, 0); sphere(100); }
//
// draw() is required; setup(), keyPressed(), keyReleased(), keyTyped(), mousePressed(),
// mouseReleased(), mouseMoved() and mouseDragged() are optional. The runtime provides main().
//
// Everything here lives in the global namespace on purpose: sketches read like Processing.
// Nothing in this header pulls in GL, GLFW or OSMesa.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

// ---------------------------------------------------------------------------------------------
// Sketch callbacks (defined by the sketch; all but draw() may be left out)
// ---------------------------------------------------------------------------------------------
void setup();
void draw();
void keyPressed();
void keyReleased();
void keyTyped();
void mousePressed();
void mouseReleased();
void mouseMoved();
void mouseDragged();

// ---------------------------------------------------------------------------------------------
// Types and constants (PConstants)
// ---------------------------------------------------------------------------------------------
using boolean = bool;  // Processing's boolean

constexpr float PI = 3.14159265358979323846f;
constexpr float HALF_PI = PI / 2.0f;
constexpr float QUARTER_PI = PI / 4.0f;
constexpr float TWO_PI = PI * 2.0f;
constexpr float TAU = TWO_PI;
constexpr float DEG_TO_RAD = PI / 180.0f;
constexpr float RAD_TO_DEG = 180.0f / PI;

// Renderer names accepted by size(); every renderer here is P3D.
constexpr int JAVA2D = 0;
constexpr int P2D = 1;
constexpr int P3D = 2;

// key / keyCode values (java.awt codes, as Processing reports them)
constexpr int CODED = 0xFFFF;
constexpr int BACKSPACE = 8;
constexpr int TAB = 9;
constexpr int ENTER = 10;
constexpr int RETURN = 13;
constexpr int ESC = 27;
constexpr int DELETE = 127;
constexpr int SHIFT = 16;
constexpr int CONTROL = 17;
constexpr int ALT = 18;
constexpr int UP = 38;
constexpr int DOWN = 40;
constexpr int LEFT = 37;   // also mouseButton LEFT
constexpr int RIGHT = 39;  // also mouseButton RIGHT
constexpr int CENTER = 3;  // mouseButton CENTER

// ---------------------------------------------------------------------------------------------
// Environment
// ---------------------------------------------------------------------------------------------
extern int width;       // sketch width in pixels (100 until size() is called)
extern int height;      // sketch height in pixels
extern int frameCount;  // 0 during setup(), 1 in the first draw()

void size(int w, int h, int renderer = P3D);
void frameRate(float fps);  // sets the target frame rate
float frameRate();          // reads the measured rate (Processing's `frameRate` variable)
int millis();               // ms since start; exactly frameCount * 1000 / fps when headless
void noLoop();
void loop();
void redraw();
void exit();  // ends the sketch after the current frame (exit code 0)
void smooth(int level = 2);
void noSmooth();
void saveFrame();                         // "screen-####.png"
void saveFrame(const std::string& name);  // #### is replaced by frameCount

// ---------------------------------------------------------------------------------------------
// Colour (RGB, 0..255 only: colorMode() is not implemented)
// ---------------------------------------------------------------------------------------------
void background(float gray);
void background(float gray, float alpha);
void background(float r, float g, float b);
void background(float r, float g, float b, float a);
void fill(float gray);
void fill(float gray, float alpha);
void fill(float r, float g, float b);
void fill(float r, float g, float b, float a);
void noFill();
void stroke(float gray);
void stroke(float gray, float alpha);
void stroke(float r, float g, float b);
void stroke(float r, float g, float b, float a);
void noStroke();

// ---------------------------------------------------------------------------------------------
// Lights and materials (P3D semantics: lights reset every frame, at most 8)
// ---------------------------------------------------------------------------------------------
void lights();
void noLights();
void ambientLight(float r, float g, float b);
void ambientLight(float r, float g, float b, float x, float y, float z);
void directionalLight(float r, float g, float b, float nx, float ny, float nz);
void pointLight(float r, float g, float b, float x, float y, float z);
void spotLight(float r, float g, float b, float x, float y, float z, float nx, float ny, float nz,
               float angle, float concentration);
void lightFalloff(float constant, float linear, float quadratic);
void lightSpecular(float gray);
void lightSpecular(float r, float g, float b);
void ambient(float gray);
void ambient(float r, float g, float b);
void specular(float gray);
void specular(float r, float g, float b);
void emissive(float gray);
void emissive(float r, float g, float b);
void shininess(float shine);

// ---------------------------------------------------------------------------------------------
// The chapter's shading models (extensions: not in Processing; see docs/shading/)
//
// Like shininess(), these are material state: they apply to the shapes drawn after the call
// and persist across frames. The defaults are Processing's own: PROCESSING_SPECULAR under
// GOURAUD_SHADING.
// ---------------------------------------------------------------------------------------------
// The specular models (PROCESSING_SPECULAR, PHONG_SPECULAR, BLINN_SPECULAR, BLINN_GAUSSIAN,
// BLINN_TROWBRIDGE_REITZ, COOK_TORRANCE) and shading methods (FLAT_SHADING, GOURAUD_SHADING,
// PHONG_SHADING), with what each computes:
#include "p3d_shading_ids.h"
// Metals for metal(): measured complex refractive index at 650/550/450 nm (R, G, B)
constexpr int IRON = 0, ALUMINIUM = 1, ALUMINUM = 1, GOLD = 2, SILVER = 3, COPPER = 4;

void specularModel(int model);
void shadingMethod(int method);
void roughness(float m);                  // m of the Gaussian, Trowbridge-Reitz, Beckmann terms
void refractiveIndex(float n);            // a dielectric (glass 1.5, water 1.33)
void refractiveIndex(float n, float k);   // a conductor, the same in every channel
void refractiveIndex(float nr, float ng, float nb, float kr, float kg, float kb);
void metal(int which);                    // IRON, ALUMINIUM, GOLD, SILVER, COPPER

// Automatic sphere detail (extension; docs/speed-vs-error.md): every later sphere() picks the
// smallest detail whose error inside the silhouette stays under maxError 8-bit levels RMSE
// (default 0.5) for its size on screen and the current shadingMethod(). sphereDetail() turns
// it off again; without either call Processing's 30 x 30 is used, as always.
void sphereDetailAuto();
void sphereDetailAuto(float maxError);

// ---------------------------------------------------------------------------------------------
// 3D shapes
// ---------------------------------------------------------------------------------------------
void sphere(float r);
void sphereDetail(int res);
void sphereDetail(int ures, int vres);
void box(float size);
void box(float w, float h, float d);

// ---------------------------------------------------------------------------------------------
// Transform, camera and projection
// ---------------------------------------------------------------------------------------------
void translate(float x, float y, float z = 0.0f);
void rotate(float angle);  // about z, as in Processing
void rotate(float angle, float x, float y, float z);
void rotateX(float angle);
void rotateY(float angle);
void rotateZ(float angle);
void scale(float s);
void scale(float x, float y, float z = 1.0f);
void pushMatrix();
void popMatrix();
void resetMatrix();
void camera();
void camera(float eyeX, float eyeY, float eyeZ, float centerX, float centerY, float centerZ,
            float upX, float upY, float upZ);
void perspective();
void perspective(float fovy, float aspect, float zNear, float zFar);
void ortho();
void ortho(float left, float right, float bottom, float top);
void ortho(float left, float right, float bottom, float top, float near, float far);

// ---------------------------------------------------------------------------------------------
// Input (variables are updated between frames, as Processing does)
// ---------------------------------------------------------------------------------------------
extern int mouseX, mouseY;    // in sketch pixels
extern int pmouseX, pmouseY;  // previous frame's (in draw) or previous event's (in handlers)
extern int mouseButton;       // LEFT, RIGHT, CENTER, or 0
extern bool mouseIsPressed;   // Processing's `mousePressed` variable (p5.js name)
extern int key;               // the character (UTF-16 unit), or CODED for arrows/modifiers
extern int keyCode;           // UP, DOWN, LEFT, RIGHT, SHIFT, ... when key == CODED
extern bool keyIsPressed;     // Processing's `keyPressed` variable (p5.js name)

// ---------------------------------------------------------------------------------------------
// Math (PApplet's helpers; std::abs, std::sqrt, std::sin, ... are usable unqualified)
// ---------------------------------------------------------------------------------------------
using std::abs;
using std::acos;
using std::asin;
using std::atan;
using std::atan2;
using std::ceil;
using std::cos;
using std::exp;
using std::floor;
using std::log;
using std::pow;
using std::sin;
using std::sqrt;
using std::tan;

float map(float value, float start1, float stop1, float start2, float stop2);
float radians(float degrees);
float degrees(float radians);
float sq(float n);
float lerp(float start, float stop, float amt);
float norm(float value, float start, float stop);
float mag(float a, float b);
float mag(float a, float b, float c);
float dist(float x1, float y1, float x2, float y2);
float dist(float x1, float y1, float z1, float x2, float y2, float z2);
// min/max/constrain accept any mix of int and float, as Java's numeric promotion does:
// min(3, 2.5f) is 2.5f. (Plain overloads would make that call ambiguous in C++.)
template <class A, class B>
constexpr auto min(A a, B b) { return b < a ? b : a; }
template <class A, class B, class C>
constexpr auto min(A a, B b, C c) { return min(min(a, b), c); }
template <class A, class B>
constexpr auto max(A a, B b) { return a < b ? b : a; }
template <class A, class B, class C>
constexpr auto max(A a, B b, C c) { return max(max(a, b), c); }
template <class A, class B, class C>
constexpr auto constrain(A amt, B low, C high) { return amt < low ? low : (amt > high ? high : amt); }
float random(float high);
float random(float low, float high);
void randomSeed(long seed);

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------
void println(const std::string& s);
void println(const char* s);
void println(double v);
void println(int v);
void print(const std::string& s);

// ---------------------------------------------------------------------------------------------
// Text (Processing's text(), drawn with FreeType and DejaVu Sans; see docs/porting-guide.md)
//
// Colour is the current fill() (noFill(): nothing drawn). Unlike P3D, text is drawn unlit and
// on top of everything drawn before it in the frame (no depth test).
// ---------------------------------------------------------------------------------------------
constexpr int TOP = 101;
constexpr int BOTTOM = 102;
constexpr int BASELINE = 0;

void text(const std::string& str, float x, float y);
void text(const std::string& str, float x, float y, float z);
void text(const char* str, float x, float y);
void text(const char* str, float x, float y, float z);
void text(char c, float x, float y);
void text(char c, float x, float y, float z);
void text(int num, float x, float y);  // as String.valueOf(num)
void text(int num, float x, float y, float z);
void text(float num, float x, float y);  // as Processing: nfs(num, 0, 3), e.g. " 3.142"
void text(float num, float x, float y, float z);
void textSize(float size);        // pixels at the default camera; default 12
void textLeading(float leading);  // line spacing; textSize() resets it to 1.275 x (ascent + descent)
void textAlign(int alignX);       // LEFT, CENTER, RIGHT (and BASELINE vertically)
void textAlign(int alignX, int alignY);  // and TOP, BOTTOM, CENTER, BASELINE
float textWidth(const std::string& str);
float textWidth(const char* str);
float textWidth(char c);
float textAscent();
float textDescent();

// ---------------------------------------------------------------------------------------------
// Vertex shapes, lines and points (P3D semantics: strokes and points are never lit)
// ---------------------------------------------------------------------------------------------
// beginShape() kinds and endShape() modes (PConstants values)
constexpr int POINTS = 3;
constexpr int LINES = 5;
constexpr int TRIANGLES = 9;
constexpr int TRIANGLE_STRIP = 10;
constexpr int TRIANGLE_FAN = 11;
constexpr int QUADS = 17;
constexpr int QUAD_STRIP = 18;
constexpr int POLYGON = 20;
constexpr int OPEN = 1;
constexpr int CLOSE = 2;

void beginShape();          // POLYGON (concave ones too)
void beginShape(int kind);
void vertex(float x, float y);
void vertex(float x, float y, float z);
void normal(float nx, float ny, float nz);  // the normal for the vertices that follow
void endShape();
void endShape(int mode);    // CLOSE joins the last vertex to the first (the outline)
void line(float x1, float y1, float x2, float y2);
void line(float x1, float y1, float z1, float x2, float y2, float z2);
void point(float x, float y);
void point(float x, float y, float z);
void strokeWeight(float weight);  // in pixels, default 1
constexpr int SQUARE = 1;   // strokeCap() values (PConstants)
constexpr int ROUND = 2;
constexpr int PROJECT = 4;
void strokeCap(int cap);    // P3D: ROUND (default) draws round points, SQUARE and PROJECT square ones
// Multiplies the modelview by this matrix, given row by row as Processing's n00 ... n33.
void applyMatrix(float n00, float n01, float n02, float n03, float n10, float n11, float n12, float n13,
                 float n20, float n21, float n22, float n23, float n30, float n31, float n32, float n33);
void pushStyle();  // saves fill, stroke, strokeWeight and the material (see porting guide)
void popStyle();
