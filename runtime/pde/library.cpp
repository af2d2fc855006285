// library.cpp - the tables of library.h, written as Java declarations.
//
// Each line: "<effects> <Java declaration> [= <C++>]". Effects: p pure, r reads drawing or
// input state (the default of a value), w writes drawing state (the default of a void), R uses
// the random generator, O prints, V/W read/write the sketch's variables (lists), T may throw,
// ! in Processing but not in this runtime yet. Variables are "var <type> <name>", constants
// "const <type> <name>".
#include "library.h"

#include <map>

namespace pde2cpp {

std::vector<LibEntry> parseEntries(const std::vector<const char*>& lines, LibEntry::Kind function);

namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// "Map.Entry<K,V> x" -> type "Map.Entry<K,V>", name "x" (the last word).
void typeAndName(const std::string& s, std::string& type, std::string& name) {
  std::string t = trim(s);
  std::size_t sp = t.find_last_of(' ');
  type = trim(t.substr(0, sp));
  name = t.substr(sp + 1);
}

}  // namespace

std::vector<LibEntry> parseEntries(const std::vector<const char*>& lines, LibEntry::Kind function) {
  std::vector<LibEntry> out;
  for (const char* line : lines) {
    std::string s = line;
    LibEntry e;
    std::size_t eq = s.find(" = ");
    if (eq != std::string::npos) {
      e.cpp = trim(s.substr(eq + 3));
      s = s.substr(0, eq);
    }
    std::size_t sp = s.find(' ');
    std::string flags = s.substr(0, sp);
    s = trim(s.substr(sp + 1));
    bool isVar = flags == "var", isConst = flags == "const", isCtor = flags == "new";
    if (isVar || isConst) {
      e.kind = isVar ? LibEntry::Variable : LibEntry::Constant;
      if (function == LibEntry::StaticMethod) e.kind = LibEntry::StaticField;
      std::size_t colon = s.find(" : ");  // "var char key : int" (its C++ type)
      if (colon != std::string::npos) e.cppType = trim(s.substr(colon + 3)), s = s.substr(0, colon);
      typeAndName(s, e.ret, e.name);
      e.reads = isVar ? 8u : 0u;
      out.push_back(e);
      continue;
    }
    e.kind = isCtor ? LibEntry::Ctor : function;
    std::size_t open = s.find('('), close = s.rfind(')');
    std::string head = s.substr(0, open), args = s.substr(open + 1, close - open - 1);
    if (isCtor) e.name = "<init>";
    else typeAndName(head, e.ret, e.name);
    int depth = 0;
    std::string cur;
    for (char c : args + ",") {
      if (c == '<') depth++;
      if (c == '>') depth--;
      if (c == ',' && depth == 0) {
        if (!trim(cur).empty()) {
          std::string t, n;
          typeAndName(cur, t, n);
          e.params.push_back(t);
          e.paramNames.push_back(n);
        }
        cur.clear();
      } else {
        cur += c;
      }
    }
    bool isVoid = e.ret == "void" || isCtor;
    bool set = false;
    for (char f : flags) {
      switch (f) {
        case 'p': set = true; break;
        case 'r': e.reads |= 8; set = true; break;
        case 'w': e.writes |= 8; set = true; break;
        case 'R': e.reads |= 2, e.writes |= 2; set = true; break;
        case 'O': e.writes |= 4; set = true; break;
        case 'V': e.reads |= 1; set = true; break;
        case 'W': e.writes |= 1, e.reads |= 1; set = true; break;
        case 'T': e.throws = true; break;
        case '!': e.missing = true; break;
        case '-': break;
      }
    }
    if (!set) (isVoid ? e.writes : e.reads) |= 8;
    out.push_back(e);
  }
  return out;
}

// The PApplet API (Processing 4's reference), with this runtime's spellings.
const std::vector<LibEntry>& sketchApi() {
  static const std::vector<LibEntry> api = parseEntries(
      {
          // environment
          "var int width", "var int height", "var int frameCount",
          "var float frameRate = frameRate()",
          "w void size(int width, int height)", "w void size(int width, int height, String renderer)",
          "w void frameRate(float fps)", "r int millis()", "w void noLoop()", "w void loop()", "w void redraw()",
          "w void exit()", "w void smooth()", "w void smooth(int level)", "w void noSmooth()",
          "w void saveFrame()", "w void saveFrame(String filename)",
          "const String JAVA2D", "const String P2D", "const String P3D",
          // colour
          "w void background(float gray)", "w void background(float gray, float alpha)",
          "w void background(float v1, float v2, float v3)", "w void background(float v1, float v2, float v3, float alpha)",
          "w void fill(float gray)", "w void fill(float gray, float alpha)", "w void fill(float v1, float v2, float v3)",
          "w void fill(float v1, float v2, float v3, float alpha)", "w void noFill()",
          "w void stroke(float gray)", "w void stroke(float gray, float alpha)", "w void stroke(float v1, float v2, float v3)",
          "w void stroke(float v1, float v2, float v3, float alpha)", "w void noStroke()",
          // lights and materials
          "w void lights()", "w void noLights()", "w void ambientLight(float v1, float v2, float v3)",
          "w void ambientLight(float v1, float v2, float v3, float x, float y, float z)",
          "w void directionalLight(float v1, float v2, float v3, float nx, float ny, float nz)",
          "w void pointLight(float v1, float v2, float v3, float x, float y, float z)",
          "w void spotLight(float v1, float v2, float v3, float x, float y, float z, float nx, float ny, float nz, float angle, float concentration)",
          "w void lightFalloff(float constant, float linear, float quadratic)",
          "w void lightSpecular(float gray)", "w void lightSpecular(float v1, float v2, float v3)",
          "w void ambient(float gray)", "w void ambient(float v1, float v2, float v3)",
          "w void specular(float gray)", "w void specular(float v1, float v2, float v3)",
          "w void emissive(float gray)", "w void emissive(float v1, float v2, float v3)",
          "w void shininess(float shine)",
          // the chapter's shading models (extensions of this runtime)
          "w void specularModel(int model)", "w void shadingMethod(int method)", "w void roughness(float m)",
          "w void refractiveIndex(float n)", "w void refractiveIndex(float n, float k)",
          "w void refractiveIndex(float nr, float ng, float nb, float kr, float kg, float kb)", "w void metal(int which)",
          "w void sphereDetailAuto()", "w void sphereDetailAuto(float maxError)",
          "const int PROCESSING_SPECULAR", "const int PHONG_SPECULAR", "const int BLINN_SPECULAR", "const int BLINN_GAUSSIAN",
          "const int BLINN_TROWBRIDGE_REITZ", "const int COOK_TORRANCE", "const int FLAT_SHADING", "const int GOURAUD_SHADING",
          "const int PHONG_SHADING", "const int IRON", "const int ALUMINIUM", "const int ALUMINUM", "const int GOLD",
          "const int SILVER", "const int COPPER",
          // 3D shapes
          "w void sphere(float r)", "w void sphereDetail(int res)", "w void sphereDetail(int ures, int vres)",
          "w void box(float size)", "w void box(float w, float h, float d)",
          // transform, camera, projection
          "w void translate(float x, float y)", "w void translate(float x, float y, float z)",
          "w void rotate(float angle)", "w void rotate(float angle, float x, float y, float z)",
          "w void rotateX(float angle)", "w void rotateY(float angle)", "w void rotateZ(float angle)",
          "w void scale(float s)", "w void scale(float x, float y)", "w void scale(float x, float y, float z)",
          "w void pushMatrix()", "w void popMatrix()", "w void resetMatrix()", "w void camera()",
          "w void camera(float eyeX, float eyeY, float eyeZ, float centerX, float centerY, float centerZ, float upX, float upY, float upZ)",
          "w void perspective()", "w void perspective(float fovy, float aspect, float zNear, float zFar)",
          "w void ortho()", "w void ortho(float left, float right, float bottom, float top)",
          "w void ortho(float left, float right, float bottom, float top, float near, float far)",
          "w void applyMatrix(float n00, float n01, float n02, float n03, float n10, float n11, float n12, float n13, float n20, float n21, float n22, float n23, float n30, float n31, float n32, float n33)",
          // input
          "var int mouseX", "var int mouseY", "var int pmouseX", "var int pmouseY", "var int mouseButton",
          "var boolean mousePressed = mouseIsPressed", "var char key : int", "var int keyCode",
          "var boolean keyPressed = keyIsPressed",
          "const int CODED", "const int BACKSPACE", "const int TAB", "const int ENTER", "const int RETURN", "const int ESC",
          "const int DELETE", "const int SHIFT", "const int CONTROL", "const int ALT", "const int UP", "const int DOWN",
          "const int LEFT", "const int RIGHT", "const int CENTER",
          // math (Processing's own: float in, float out)
          "const float PI", "const float HALF_PI", "const float QUARTER_PI", "const float TWO_PI", "const float TAU",
          "const float DEG_TO_RAD", "const float RAD_TO_DEG",
          "p float map(float value, float start1, float stop1, float start2, float stop2)",
          "p float radians(float degrees)", "p float degrees(float radians)", "p float sq(float n)",
          "p float lerp(float start, float stop, float amt)", "p float norm(float value, float start, float stop)",
          "p float mag(float a, float b)", "p float mag(float a, float b, float c)",
          "p float dist(float x1, float y1, float x2, float y2)", "p float dist(float x1, float y1, float z1, float x2, float y2, float z2)",
          "p int min(int a, int b)", "p float min(float a, float b)", "p int min(int a, int b, int c)", "p float min(float a, float b, float c)",
          "p int max(int a, int b)", "p float max(float a, float b)", "p int max(int a, int b, int c)", "p float max(float a, float b, float c)",
          "pT int min(int[] list) = pde::min($0)", "pT float min(float[] list) = pde::min($0)",
          "pT int max(int[] list) = pde::max($0)", "pT float max(float[] list) = pde::max($0)",
          "p int constrain(int amt, int low, int high)", "p float constrain(float amt, float low, float high)",
          "p int abs(int n)", "p float abs(float n)", "p float sqrt(float n)", "p float pow(float n, float e)",
          "p float exp(float n)", "p float log(float n)", "p float sin(float angle)", "p float cos(float angle)",
          "p float tan(float angle)", "p float asin(float value)", "p float acos(float value)", "p float atan(float value)",
          "p float atan2(float y, float x)",
          "p int floor(float n) = pde::toInt(floor($0))", "p int ceil(float n) = pde::toInt(ceil($0))",
          "p int round(float n) = pde::mathRound($0)",
          "R float random(float high)", "R float random(float low, float high)", "R void randomSeed(long seed)",
          // output (println and print are translated by their argument's type)
          "O void println()", "O void println(String what)", "O void print(String what)",
          "O void printArray(Object what)",
          // text
          "w void text(String str, float x, float y)", "w void text(String str, float x, float y, float z)",
          "w void text(char c, float x, float y)", "w void text(char c, float x, float y, float z)",
          "w void text(int num, float x, float y)", "w void text(int num, float x, float y, float z)",
          "w void text(float num, float x, float y)", "w void text(float num, float x, float y, float z)",
          "w void textSize(float size)", "w void textLeading(float leading)", "w void textAlign(int alignX)",
          "w void textAlign(int alignX, int alignY)", "r float textWidth(String str)", "r float textWidth(char c)",
          "r float textAscent()", "r float textDescent()", "const int TOP", "const int BOTTOM", "const int BASELINE",
          // vertex shapes
          "const int POINTS", "const int LINES", "const int TRIANGLES", "const int TRIANGLE_STRIP", "const int TRIANGLE_FAN",
          "const int QUADS", "const int QUAD_STRIP", "const int CLOSE", "const int SQUARE", "const int ROUND", "const int PROJECT",
          "w void beginShape()", "w void beginShape(int kind)", "w void vertex(float x, float y)",
          "w void vertex(float x, float y, float z)", "w void normal(float nx, float ny, float nz)",
          "w void endShape()", "w void endShape(int mode)", "w void line(float x1, float y1, float x2, float y2)",
          "w void line(float x1, float y1, float z1, float x2, float y2, float z2)", "w void point(float x, float y)",
          "w void point(float x, float y, float z)", "w void strokeWeight(float weight)", "w void strokeCap(int cap)",
          "w void pushStyle()", "w void popStyle()",
          // strings and arrays (PApplet; in pde/java.h)
          "p String str(boolean x)", "p String str(char x)", "p String str(int x)", "p String str(float x)",
          "p String str(String x)", "p String str(long x)", "p String str(double x)",
          "p String join(String[] list, String separator) = pde::join($0, $1)",
          "p String join(String[] list, char separator) = pde::join($0, str($1))",
          "p String[] split(String value, char delim) = pde::split($0, $1)",
          "p String[] split(String value, String delim) = pde::split($0, $1)",
          "p String[] splitTokens(String value) = pde::splitTokens($0)",
          "p String[] splitTokens(String value, String delim) = pde::splitTokens($0, $1)",
          "p String trim(String str) = pde::trim($0)",
          "p String hex(int value) = pde::hex($0)", "p String hex(int value, int digits) = pde::hex($0, $1)",
          "p String binary(int value) = pde::binary($0)", "p String binary(int value, int digits) = pde::binary($0, $1)",
          "p int unhex(String value) = pde::unhex($0)", "p int unbinary(String value) = pde::unbinary($0)",
          "p int[] sort(int[] list) = pde::sort($0)", "p float[] sort(float[] list) = pde::sort($0)",
          "p String[] sort(String[] list) = pde::sort($0)",
      },
      LibEntry::Function);
  return api;
}

}  // namespace pde2cpp
