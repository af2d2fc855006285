// processing.h - the one header a sketch includes.
//
// A C++ port of Processing 4's API with P3D's semantics (see docs/porting-guide.md for every
// difference from Java Processing).
//
// A sketch is a .cpp file in sketches/ that defines free functions, exactly as in Processing:
//
//   #include "processing.h"
//   void setup() { size(400, 300, P3D); noStroke(); }
//   void draw()  { background(32); lights(); translate(width / 2, height / 2, 0); sphere(100); }
//
// draw() is required; setup(), keyPressed(), keyReleased(), keyTyped(), mousePressed(),
// mouseReleased(), mouseClicked(), mouseMoved(), mouseDragged() and mouseWheel() are optional.
// The runtime provides main().
//
// Everything here lives in the global namespace on purpose: sketches read like Processing.
// Nothing in this header pulls in GL, GLFW or OSMesa.
#pragma once

// What ports of Java sketches use: std::vector for arrays and ArrayList, std::string for
// String, std::map / std::unordered_map for HashMap, std::sort, std::swap, ...
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "processing/PVector.h"
#include "processing/color.h"

// ---------------------------------------------------------------------------------------------
// Sketch callbacks (defined by the sketch; all but draw() may be left out)
//
// mousePressed and keyPressed are both a variable and a callback, as in Java:
//   if (mousePressed) { ... }        reads the variable (true while a button is down)
//   void mousePressed() { ... }      defines the callback (called once per press)
// C++ cannot give a variable and a function one name, so the callbacks are really named
// p3d_mousePressed() and p3d_keyPressed(): the macros below rename them wherever the name is
// followed by "(", and leave every other use to the variable. frameRate works the same way:
// frameRate(30) sets the rate, frameRate reads it (frameRate() reads it too); so does
// pixelDensity.
// ---------------------------------------------------------------------------------------------
#define mousePressed(...) p3d_mousePressed(__VA_ARGS__)
#define keyPressed(...) p3d_keyPressed(__VA_ARGS__)
#define frameRate(...) p3d_frameRate(__VA_ARGS__)
#define pixelDensity(...) p3d_pixelDensity(__VA_ARGS__)

void setup();
void draw();
void keyPressed();
void keyReleased();
void keyTyped();
void mousePressed();
void mouseReleased();
void mouseMoved();
void mouseDragged();
// Also optional, and declared weak so that the runtime can tell whether the sketch has them:
class MouseEvent;
__attribute__((weak)) void mouseClicked();  // after mouseReleased(), when the mouse did not drag
__attribute__((weak)) void mouseWheel(MouseEvent event);  // see "Input"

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

// Renderer names accepted by size(). Every renderer here is P3D: size(w, h) and P2D draw 2D
// shapes on the z = 0 plane under the default camera, which shows them pixel for pixel.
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
constexpr int CENTER = 3;  // mouseButton CENTER; also textAlign(), rectMode(), ellipseMode()

// ---------------------------------------------------------------------------------------------
// Environment
// ---------------------------------------------------------------------------------------------
extern int width;       // sketch width in pixels (100 until size() is called)
extern int height;      // sketch height in pixels
extern int frameCount;  // 0 during setup(), 1 in the first draw()
extern float frameRate; // the measured frame rate (a moving average; 60 at the start)
extern bool focused;    // Processing: whether the window has the keyboard; always true here
extern int pixelDensity;              // always 1 here: a high-DPI window scales the picture
extern int pixelWidth, pixelHeight;   // width * pixelDensity, height * pixelDensity

void size(int w, int h);                // Processing's default (2D) renderer: drawn by P3D
void size(int w, int h, int renderer);  // P3D (or P2D, JAVA2D: drawn by P3D)
void p3d_frameRate(float fps);  // frameRate(fps): the target frame rate (default 60)
float p3d_frameRate();          // frameRate(): the same as the variable frameRate
void p3d_pixelDensity(int density);  // pixelDensity(d): 1 (or 2: drawn at 1, with one message)
int displayDensity();           // 1
int millis();               // ms since start; exactly frameCount * 1000 / fps when headless
void noLoop();
void loop();
void redraw();
void exit();  // ends the sketch after the current frame (exit code 0)
void smooth();            // Processing's default for P3D: 2x multisampling (here: 4x, see guide)
void smooth(int level);   // 1 (off), 2, 4 or 8 samples a pixel; in setup(), before drawing
void noSmooth();          // 1 sample a pixel
void saveFrame();                         // "screen-####.png"
void saveFrame(const std::string& name);  // #### is replaced by frameCount

// ---------------------------------------------------------------------------------------------
// Rendering hints (PConstants values; hint() as in P3D)
// ---------------------------------------------------------------------------------------------
constexpr int DISABLE_DEPTH_TEST = 2;   // later shapes are drawn over earlier ones, whatever z
constexpr int ENABLE_DEPTH_TEST = -2;   // (the default)
constexpr int ENABLE_DEPTH_SORT = 3;    // triangles sorted back to front (for see-through shapes)
constexpr int DISABLE_DEPTH_SORT = -3;
constexpr int DISABLE_DEPTH_MASK = 5;   // shapes are depth-tested but do not write depth
constexpr int ENABLE_DEPTH_MASK = -5;
constexpr int DISABLE_OPTIMIZED_STROKE = 6, ENABLE_OPTIMIZED_STROKE = -6;
constexpr int ENABLE_STROKE_PERSPECTIVE = 7, DISABLE_STROKE_PERSPECTIVE = -7;
constexpr int DISABLE_TEXTURE_MIPMAPS = 8, ENABLE_TEXTURE_MIPMAPS = -8;
constexpr int ENABLE_STROKE_PURE = 9;
constexpr int ENABLE_BUFFER_READING = 10, DISABLE_BUFFER_READING = -10;
constexpr int DISABLE_KEY_REPEAT = 11, ENABLE_KEY_REPEAT = -11;
constexpr int DISABLE_ASYNC_SAVEFRAME = 12, ENABLE_ASYNC_SAVEFRAME = -12;
void hint(int which);  // persists across frames, as in Processing

// ---------------------------------------------------------------------------------------------
// Colour: setting. Every colour is read in the current colorMode(): RGB 0..255 until changed.
// A single value is a grey level or a packed colour (a color, a hex literal): see GrayOrColor
// in processing/color.h. Material colours keep 8 bits a channel, as Processing stores them.
// ---------------------------------------------------------------------------------------------
constexpr int RGB = 1;  // colorMode() values (PConstants)
constexpr int HSB = 3;

void colorMode(int mode);  // RGB or HSB, keeping the maxima
void colorMode(int mode, float max);  // every channel (and alpha) 0..max: colorMode(RGB, 1)
void colorMode(int mode, float max1, float max2, float max3);  // alpha's maximum unchanged
void colorMode(int mode, float max1, float max2, float max3, float maxA);
void background(GrayOrColor grayOrColor);
void background(GrayOrColor grayOrColor, float alpha);  // the alpha is ignored, as in P3D
void background(float v1, float v2, float v3);
void background(float v1, float v2, float v3, float alpha);
void fill(GrayOrColor grayOrColor);
void fill(GrayOrColor grayOrColor, float alpha);
void fill(float v1, float v2, float v3);
void fill(float v1, float v2, float v3, float alpha);
void noFill();
void stroke(GrayOrColor grayOrColor);
void stroke(GrayOrColor grayOrColor, float alpha);
void stroke(float v1, float v2, float v3);
void stroke(float v1, float v2, float v3, float alpha);
void noStroke();

// ---------------------------------------------------------------------------------------------
// Colour: creating and reading (the color class is in processing/color.h)
// ---------------------------------------------------------------------------------------------
float red(color c);    // each in the current colorMode()'s range
float green(color c);
float blue(color c);
float alpha(color c);
float hue(color c);
float saturation(color c);
float brightness(color c);
color lerpColor(color c1, color c2, float amt);  // amt clamped to 0..1; in RGB or HSB

// ---------------------------------------------------------------------------------------------
// Lights and materials (P3D semantics: lights reset every frame, at most 8). Light colours
// (v1, v2, v3) are read in the current colorMode() and kept as floats; material colours as
// 8 bits a channel.
// ---------------------------------------------------------------------------------------------
void lights();
void noLights();
void ambientLight(float v1, float v2, float v3);
void ambientLight(float v1, float v2, float v3, float x, float y, float z);
void directionalLight(float v1, float v2, float v3, float nx, float ny, float nz);
void pointLight(float v1, float v2, float v3, float x, float y, float z);
void spotLight(float v1, float v2, float v3, float x, float y, float z, float nx, float ny, float nz,
               float angle, float concentration);
void lightFalloff(float constant, float linear, float quadratic);
void lightSpecular(float gray);  // (not in Processing: lightSpecular(gray, gray, gray))
void lightSpecular(float v1, float v2, float v3);
void ambient(GrayOrColor grayOrColor);
void ambient(float v1, float v2, float v3);
void specular(GrayOrColor grayOrColor);
void specular(float v1, float v2, float v3);
void emissive(GrayOrColor grayOrColor);
void emissive(float v1, float v2, float v3);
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
// 2D primitives, drawn in the current transform on its z = 0 plane and lit like any P3D shape
// (their normal is the current normal(): (0, 0, 1), towards the default camera). Tessellated
// as P3D does: ellipses and arcs with 20..200 points by their size on screen, rounded corners
// and curves with bezierDetail() points.
// ---------------------------------------------------------------------------------------------
constexpr int CORNER = 0;    // rectMode() / ellipseMode() values (PConstants)
constexpr int CORNERS = 1;
constexpr int RADIUS = 2;
// CENTER = 3 (above, with the mouse buttons); DIAMETER is the same mode:
constexpr int DIAMETER = 3;
constexpr int CHORD = 2;     // arc() modes; OPEN = 1 (below, with endShape's modes)
constexpr int PIE = 3;

void rectMode(int mode);     // CORNER (default), CORNERS, CENTER, RADIUS
void ellipseMode(int mode);  // CENTER (default), RADIUS, CORNER, CORNERS
void rect(float a, float b, float c, float d);
void rect(float a, float b, float c, float d, float r);  // rounded corners of radius r
void rect(float a, float b, float c, float d, float tl, float tr, float br, float bl);
void square(float x, float y, float extent);
void ellipse(float a, float b, float c, float d);
void circle(float x, float y, float extent);
void arc(float a, float b, float c, float d, float start, float stop);  // angles clockwise
void arc(float a, float b, float c, float d, float start, float stop, int mode);  // OPEN, CHORD, PIE
void triangle(float x1, float y1, float x2, float y2, float x3, float y3);
void quad(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4);

// Curves (PGraphics): Bezier and Catmull-Rom splines, as shapes or inside beginShape()
void bezier(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4);
void bezier(float x1, float y1, float z1, float x2, float y2, float z2, float x3, float y3, float z3,
            float x4, float y4, float z4);
void bezierDetail(int detail);  // segments per curve (default 20)
float bezierPoint(float a, float b, float c, float d, float t);
float bezierTangent(float a, float b, float c, float d, float t);
void curve(float x1, float y1, float x2, float y2, float x3, float y3, float x4, float y4);
void curve(float x1, float y1, float z1, float x2, float y2, float z2, float x3, float y3, float z3,
           float x4, float y4, float z4);
void curveDetail(int detail);   // segments per curve (default 20)
void curveTightness(float tightness);  // 0: Catmull-Rom (default); 1: straight lines
float curvePoint(float a, float b, float c, float d, float t);
float curveTangent(float a, float b, float c, float d, float t);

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
// Where a point in the current transform lands: screenX/Y in pixels, screenZ the depth 0..1;
// modelX/Y/Z the point in world coordinates (the camera undone), as P3D computes them.
float screenX(float x, float y);
float screenX(float x, float y, float z);
float screenY(float x, float y);
float screenY(float x, float y, float z);
float screenZ(float x, float y, float z);
float modelX(float x, float y, float z);
float modelY(float x, float y, float z);
float modelZ(float x, float y, float z);

// ---------------------------------------------------------------------------------------------
// Input (variables are updated between frames, as Processing does)
// ---------------------------------------------------------------------------------------------
extern int mouseX, mouseY;    // in sketch pixels
extern int pmouseX, pmouseY;  // previous frame's (in draw) or previous event's (in handlers)
extern int mouseButton;       // LEFT, RIGHT, CENTER, or 0
extern bool mousePressed;     // true while a mouse button is down (and see the callbacks above)
extern bool& mouseIsPressed;  // the same variable, by its p5.js name
extern int key;               // the character (UTF-16 unit), or CODED for arrows/modifiers
extern int keyCode;           // UP, DOWN, LEFT, RIGHT, SHIFT, ... when key == CODED
extern bool keyPressed;       // true while a key is down (and see the callbacks above)
extern bool& keyIsPressed;    // the same variable, by its p5.js name

// void mouseWheel(MouseEvent event) { float e = event.getCount(); ... }: the wheel turned by
// getCount() notches, positive towards the user (down), negative away (up), as in Processing.
class MouseEvent {
 public:
  MouseEvent(int count, int x, int y, int button) : count_(count), x_(x), y_(y), button_(button) {}
  int getCount() const { return count_; }
  int getX() const { return x_; }
  int getY() const { return y_; }
  int getButton() const { return button_; }
 private:
  int count_, x_, y_, button_;
};

// The other MouseEvent / KeyEvent forms of Processing's callbacks are not available: a sketch
// that defines one fails to build here, on the line below that says what to write instead.
// KeyEvent is complete (and cannot be made) so that clang accepts the deleted definitions below:
// a deleted function is a definition, and a definition needs its parameter types complete.
class KeyEvent {
 public:
  KeyEvent() = delete;
};
void p3d_mousePressed(MouseEvent) = delete;  // write void mousePressed() { ... }: read mouseX, mouseY, mouseButton
void mouseReleased(MouseEvent) = delete;     // write void mouseReleased() { ... }: read mouseX, mouseY, mouseButton
void mouseClicked(MouseEvent) = delete;      // write void mouseClicked() { ... }: read mouseX, mouseY, mouseButton
void mouseMoved(MouseEvent) = delete;        // write void mouseMoved() { ... }: read mouseX, mouseY
void mouseDragged(MouseEvent) = delete;      // write void mouseDragged() { ... }: read mouseX, mouseY
void p3d_keyPressed(KeyEvent) = delete;      // write void keyPressed() { ... }: read key and keyCode
void keyReleased(KeyEvent) = delete;         // write void keyReleased() { ... }: read key and keyCode
void keyTyped(KeyEvent) = delete;            // write void keyTyped() { ... }: read key

// Time and date, from the computer's clock (local time); not virtual when headless.
int second();  // 0..59
int minute();  // 0..59
int hour();    // 0..23
int day();     // 1..31
int month();   // 1..12
int year();    // e.g. 2025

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
// min(3, 2.5f) is 2.5f. (Plain overloads would make that call ambiguous in C++.) The
// comparisons are PApplet's, so a NaN argument gives the same answer as there.
template <class A, class B>
constexpr auto min(A a, B b) { return (a < b) ? a : b; }
template <class A, class B, class C>
constexpr auto min(A a, B b, C c) { return (a < b) ? ((a < c) ? a : c) : ((b < c) ? b : c); }
template <class A, class B>
constexpr auto max(A a, B b) { return (a > b) ? a : b; }
template <class A, class B, class C>
constexpr auto max(A a, B b, C c) { return (a > b) ? ((a > c) ? a : c) : ((b > c) ? b : c); }
template <class A, class B, class C>
constexpr auto constrain(A amt, B low, C high) { return amt < low ? low : (amt > high ? high : amt); }
int round(float n);  // Java's Math.round: the nearest int, halves up (round(-2.5f) is -2)

// random(): java.util.Random's sequence, as Processing's. Without randomSeed() the seed is a
// fixed one (so runs repeat; Processing seeds from the clock): randomSeed(42); random(1) is
// 0.7275637 in both.
float random(float high);               // 0 <= r < high
float random(float low, float high);    // low <= r < high
float randomGaussian();                 // mean 0, standard deviation 1
void randomSeed(long seed);
// noise(): Processing's Perlin noise, the same values after the same noiseSeed() (and a
// fixed seed without one). 0..1 (about 0.5 on average); smooth in x, y and z.
float noise(float x);
float noise(float x, float y);
float noise(float x, float y, float z);
void noiseDetail(int octaves);                  // default 4
void noiseDetail(int octaves, float falloff);   // default 0.5 per octave
void noiseSeed(long seed);

// ---------------------------------------------------------------------------------------------
// Strings and output. C++ has no `"x = " + x` for numbers ("x = " + 3 is pointer arithmetic):
// write "x = " + str(x). str() prints numbers as Java does: str(1.0f) is "1.0".
// ---------------------------------------------------------------------------------------------
std::string str(int v);
std::string str(long v);
std::string str(long long v);
std::string str(unsigned v);
std::string str(unsigned long v);
std::string str(unsigned long long v);
std::string str(float v);   // Java's Float.toString: 1.0, 0.1, 1.0E-5, NaN, Infinity
std::string str(double v);  // Java's Double.toString
std::string str(bool v);    // "true", "false"
std::string str(char c);
std::string str(const char* s);
std::string str(const std::string& s);
std::string str(const PVector& v);  // "[ 1.0, 2.0, 0.0 ]"
std::string str(color c);           // the number, as Java prints an int
// nf(): digits left and right of the point, as PApplet (NumberFormat, HALF_EVEN rounding)
std::string nf(float num);                    // without ".0" when num is whole
std::string nf(int num, int digits);          // nf(7, 3): "007"
std::string nf(float num, int left, int right);  // nf(3.14159f, 0, 2): "3.14"
std::string nfs(int num, int digits);         // a space where the minus sign would be
std::string nfs(float num, int left, int right);
std::string nfp(int num, int digits);         // a plus sign for numbers >= 0
std::string nfp(float num, int left, int right);
std::string nfc(int num);                     // commas: nfc(1234567) is "1,234,567"
std::string nfc(float num, int right);

void print(const std::string& s);
void println();
void println(const std::string& s);
// print(x) / println(x) take anything str() takes; println(a, b, c) prints "a b c".
template <class T>
void print(const T& v) { print(str(v)); }
template <class T>
void println(const T& v) { println(str(v)); }
template <class A, class B, class... More>
void print(const A& a, const B& b, const More&... more) {
  std::string s = str(a) + " " + str(b);
  ((s += " " + str(more)), ...);
  print(s);
}
template <class A, class B, class... More>
void println(const A& a, const B& b, const More&... more) {
  print(a, b, more...);
  println();
}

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
// Curved outlines in beginShape() (POLYGON only), after a first vertex(), as in Processing
void bezierVertex(float x2, float y2, float x3, float y3, float x4, float y4);
void bezierVertex(float x2, float y2, float z2, float x3, float y3, float z3, float x4, float y4, float z4);
void quadraticVertex(float cx, float cy, float x3, float y3);
void quadraticVertex(float cx, float cy, float cz, float x3, float y3, float z3);
void curveVertex(float x, float y);  // a Catmull-Rom spline through the 2nd .. next-to-last
void curveVertex(float x, float y, float z);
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
constexpr int MITER = 8;    // strokeJoin() values (PConstants)
constexpr int BEVEL = 32;
void strokeJoin(int join);  // MITER (default), BEVEL, ROUND: P3D ignores it (and so does this)
// Multiplies the modelview by this matrix, given row by row as Processing's n00 ... n33.
void applyMatrix(float n00, float n01, float n02, float n03, float n10, float n11, float n12, float n13,
                 float n20, float n21, float n22, float n23, float n30, float n31, float n32, float n33);
void pushStyle();  // saves the colours, colorMode, strokeWeight/Cap/Join, rectMode, ellipseMode, the material
void popStyle();

// ---------------------------------------------------------------------------------------------
// Pixels of the canvas (PImage / PGraphics "Pixels")
//
//   loadPixels();                          // the picture so far into pixels[]
//   pixels[x + y * width] = color(255, 0, 0);
//   updatePixels();                        // pixels[] back onto the canvas
//
// pixels[i] is a color; pixels.length is width * height, as in Java. An index out of range
// reads 0 and writes nothing, with one message (Java throws). get()/set() need no loadPixels().
// ---------------------------------------------------------------------------------------------
class PixelArray {
 public:
  color& operator[](int i) { return (i >= 0 && i < length) ? data_[i] : outside(i); }
  int length = 0;  // width * height after loadPixels(); 0 before
  color* data() { return data_; }
  // (the runtime's; a sketch never calls these)
  void attach(color* data, int n) { data_ = data, length = n; }
  color& outside(int i);
 private:
  color* data_ = nullptr;
  color spare_;
};
extern PixelArray pixels;

void loadPixels();
void updatePixels();
color get(int x, int y);          // 0 outside the canvas
void set(int x, int y, color c);  // ignored outside the canvas
