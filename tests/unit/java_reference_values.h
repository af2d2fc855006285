// java_reference_values.h - reference values printed by Processing 4 itself (no code of this
// runtime involved), for test_java_reference.cpp.
//
// How they were made: Processing 4's core classes were compiled from processing/processing4
// (commit 0d8bde55f, core/src/processing/{core,data,event,awt}; two empty stand-ins for the
// OpenGL types PGL and PShader, which these calls never reach) with OpenJDK 17.0.15, and the
// Java program below was run against them (javac -cp core Ref.java && java -cp core:. Ref).
// Its output is pasted below unchanged; floats are printed with Float.toHexString, so each
// reads back bit for bit. It is not part of the build: re-run it by hand to regenerate.
/*
import processing.core.*;
import java.util.*;

// Prints reference values from Processing 4's own core classes (PApplet, PGraphics, PVector),
// compiled from processing/processing4's core/src, as C++ initialisers.
public class Ref {
  static String f(float v) {  // a float as a C++ literal that reads back exactly
    if (Float.isNaN(v)) return "NAN";
    return Float.toHexString(v).replace("0x", "0x") + "f";
  }
  static String q(String s) { return "\"" + s.replace("\\", "\\\\").replace("\"", "\\\"") + "\""; }
  static String hx(int c) { return String.format("0x%08Xu", c); }

  // Records the vertices PGraphics's curve code produces.
  static class Rec extends PGraphics {
    List<float[]> pts = new ArrayList<>();
    Rec() { shape = POLYGON; }
    public void vertex(float x, float y) { pts.add(new float[] {x, y}); vertexCount++; vertices[vertexCount-1][X] = x; vertices[vertexCount-1][Y] = y; }
    public void beginShape(int k) { shape = k; vertexCount = 0; curveVertexCount = 0; pts.clear(); }
  }

  public static void main(String[] a) {
    PApplet p = new PApplet();
    System.out.println("// random");
    p.randomSeed(42);
    StringBuilder sb = new StringBuilder("seed42_random1 = {");
    for (int i = 0; i < 6; i++) sb.append(f(p.random(1))).append(", ");
    System.out.println(sb + "};");
    sb = new StringBuilder("seed42_then_range = {");
    for (int i = 0; i < 4; i++) sb.append(f(p.random(10, 20))).append(", ");
    System.out.println(sb + "};");
    sb = new StringBuilder("seed42_then_gauss = {");
    for (int i = 0; i < 5; i++) sb.append(f(p.randomGaussian())).append(", ");
    System.out.println(sb + "};");
    p.randomSeed(0);
    sb = new StringBuilder("seed0_random100 = {");
    for (int i = 0; i < 4; i++) sb.append(f(p.random(100))).append(", ");
    System.out.println(sb + "};");
    p.randomSeed(-7);
    sb = new StringBuilder("seedm7_random_m5_5 = {");
    for (int i = 0; i < 4; i++) sb.append(f(p.random(-5, 5))).append(", ");
    System.out.println(sb + "};");

    System.out.println("// noise");
    float[][] pts = {{0,0,0},{0.5f,0.25f,2.5f},{1.3f,7.7f,0.01f},{-3.25f,100.5f,17.125f},{123.456f,0,0},{0.01f,0.02f,0.03f},{4000.5f,2.5f,1e-3f}};
    p.noiseSeed(42);
    sb = new StringBuilder("noise_seed42 = {");
    for (float[] q : pts) sb.append(f(p.noise(q[0], q[1], q[2]))).append(", ");
    System.out.println(sb + "};");
    p.noiseDetail(8, 0.65f);
    sb = new StringBuilder("noise_seed42_detail8_065 = {");
    for (float[] q : pts) sb.append(f(p.noise(q[0], q[1], q[2]))).append(", ");
    System.out.println(sb + "};");
    p.noiseDetail(4, 0.5f);
    p.noiseSeed(0);
    sb = new StringBuilder("noise_seed0_1d = {");
    for (int i = 0; i < 6; i++) sb.append(f(p.noise(i * 0.37f))).append(", ");
    System.out.println(sb + "};");

    System.out.println("// colours: {mode, max1, max2, max3, maxA} then color(...) results");
    PGraphics g = new PGraphics();
    int[] ints = {0, 100, 200, 255, 256, 300, 0xFF00FF00, 0x00FF0000, -5, 0x80FF8040};
    float[] floats = {0f, 0.5f, 1f, 2f, 127.5f, 200f, 255f, 300f, -3f};
    float[][] modes = {{PConstants.RGB,255,255,255,255},{PConstants.RGB,1,1,1,1},{PConstants.HSB,360,100,100,100},{PConstants.HSB,100,100,100,100},{PConstants.RGB,255,255,255,100},{PConstants.RGB,100,200,300,400}};
    float[][] triples = {{0,0,0},{1,0,0},{0.5f,0.25f,1},{255,0,0},{127.5f,64,32},{120,50,80},{359.9f,100,100},{0,0,50},{30,100,100},{300,300,300},{60,100,50}};
    for (float[] m : modes) {
      g.colorMode((int) m[0], m[1], m[2], m[3], m[4]);
      sb = new StringBuilder("{{" + (int) m[0] + ", " + m[1] + "f, " + m[2] + "f, " + m[3] + "f, " + m[4] + "f}, {");
      for (int v : ints) sb.append(hx(g.color(v))).append(", ");
      sb.append("}, {");
      for (float v : floats) sb.append(hx(g.color(v))).append(", ");
      sb.append("}, {");
      for (float[] t : triples) sb.append(hx(g.color(t[0], t[1], t[2]))).append(", ");
      sb.append("}, {");
      for (float[] t : triples) sb.append(hx(g.color(t[0], t[1], t[2], m[4] * 0.5f))).append(", ");
      sb.append("}, {");
      for (int v : ints) sb.append(hx(g.color(v, m[4] * 0.25f))).append(", ");
      sb.append("}, {");
      int[] probe = {0xFF336699, 0x80FF0000, 0xFF00FF80, 0x00000000, 0xFFFFFFFF, 0xC0123456};
      for (int c : probe) sb.append("{").append(f(g.red(c))).append(", ").append(f(g.green(c))).append(", ").append(f(g.blue(c))).append(", ").append(f(g.alpha(c))).append(", ").append(f(g.hue(c))).append(", ").append(f(g.saturation(c))).append(", ").append(f(g.brightness(c))).append("}, ");
      sb.append("}, {");
      float[] amts = {-0.5f, 0f, 0.25f, 0.5f, 0.8f, 1f, 2f};
      for (float t : amts) sb.append(hx(g.lerpColor(0xFF336699, 0x80FF0000, t))).append(", ");
      for (float t : amts) sb.append(hx(g.lerpColor(0xFF00FF00, 0xFF0000FF, t))).append(", ");
      sb.append("}},");
      System.out.println(sb);
    }
    System.out.println("// the same colours through calcR..calcA (what lights keep)");
    g.colorMode(PConstants.HSB, 360, 100, 100, 100);

    System.out.println("// strings");
    float[] fl = {0f, 1f, -1f, 0.1f, 1.5f, 3.14159f, 100f, 1234567f, 1.0E7f, 12345678f, 0.001f, 0.0001f, 1.0E-5f, 123.456f, -0.0f, 2.5E-3f, 1.0E10f, 3.4028235E38f, 1.17549435E-38f, 0.3f, 2f/3f, 16777216f, 9.999999E-4f, 7.0E-45f};
    sb = new StringBuilder("str_float = {");
    for (float v : fl) sb.append("{").append(f(v)).append(", ").append(q(String.valueOf(v))).append("}, ");
    System.out.println(sb + "};");
    double[] dl = {0.0, 1.0, 0.1, 1.0/3, 1e7, 1e-3, 1e-4, 123456789.125, 2e23, 5e-324};
    sb = new StringBuilder("str_double = {");
    for (double v : dl) sb.append("{").append(Double.toString(v).contains("E") || true ? String.valueOf(v) : "").append(", ").append(q(String.valueOf(v))).append("}, ");
    System.out.println(sb + "};");
    Object[][] nfs = {};
    float[] nv = {0f, 3.14159f, -3.14159f, 0.125f, 0.375f, 2.5f, -0.001f, 1234.5678f, 1.005f, 99.995f, 1e-3f, 1234567.9f};
    int[][] lr = {{0,0},{0,2},{3,1},{1,3},{5,0},{0,1},{2,4}};
    sb = new StringBuilder("nf_float = {");
    for (float v : nv) for (int[] k : lr) sb.append("{").append(f(v)).append(", ").append(k[0]).append(", ").append(k[1]).append(", ").append(q(PApplet.nf(v, k[0], k[1]))).append(", ").append(q(PApplet.nfs(v, k[0], k[1]))).append(", ").append(q(PApplet.nfp(v, k[0], k[1]))).append("}, ");
    System.out.println(sb + "};");
    sb = new StringBuilder("nfc_float = {");
    for (float v : nv) for (int r : new int[] {0, 2}) sb.append("{").append(f(v)).append(", ").append(r).append(", ").append(q(PApplet.nfc(v, r))).append("}, ");
    System.out.println(sb + "};");
    int[] iv = {0, 7, -7, 42, 12345, -1234567, 2147483647};
    sb = new StringBuilder("nf_int = {");
    for (int v : iv) for (int d : new int[] {0, 1, 3, 8}) sb.append("{").append(v).append(", ").append(d).append(", ").append(q(PApplet.nf(v, d))).append(", ").append(q(PApplet.nfs(v, d))).append(", ").append(q(PApplet.nfp(v, d))).append("}, ");
    System.out.println(sb + "};");
    sb = new StringBuilder("nfc_int = {");
    for (int v : iv) sb.append("{").append(v).append(", ").append(q(PApplet.nfc(v))).append("}, ");
    System.out.println(sb + "};");
    sb = new StringBuilder("nf1 = {");
    for (float v : new float[] {3f, 3.5f, -2f, 1e10f, 0.25f}) sb.append("{").append(f(v)).append(", ").append(q(PApplet.nf(v))).append("}, ");
    System.out.println(sb + "};");
    sb = new StringBuilder("round = {");
    for (float v : new float[] {2.5f, -2.5f, 0.49999997f, -0.5f, 1.5f, 3.7f, -3.7f, 1e10f, -1e10f}) sb.append("{").append(f(v)).append(", ").append(PApplet.round(v)).append("}, ");
    System.out.println(sb + "};");

    System.out.println("// PVector");
    PVector v1 = new PVector(3, 4, 12), v2 = new PVector(-1.5f, 2, 0.25f);
    System.out.println("mag " + f(v1.mag()) + " magSq " + f(v1.magSq()) + " dist " + f(v1.dist(v2)) + " dot " + f(v1.dot(v2)));
    PVector c = v1.cross(v2); System.out.println("cross " + f(c.x) + " " + f(c.y) + " " + f(c.z));
    PVector n = v1.copy().normalize(); System.out.println("normalize " + f(n.x) + " " + f(n.y) + " " + f(n.z));
    PVector l = v1.copy().limit(5); System.out.println("limit5 " + f(l.x) + " " + f(l.y) + " " + f(l.z));
    PVector sm = v2.copy().setMag(10); System.out.println("setMag10 " + f(sm.x) + " " + f(sm.y) + " " + f(sm.z));
    System.out.println("heading " + f(v2.heading()) + " angleBetween " + f(PVector.angleBetween(v1, v2)) + " angle_same " + f(PVector.angleBetween(v1, v1)) + " angle_opp " + f(PVector.angleBetween(v1, PVector.mult(v1, -1))));
    PVector r = v2.copy().rotate(1.25f); System.out.println("rotate " + f(r.x) + " " + f(r.y) + " " + f(r.z));
    PVector lp = PVector.lerp(v1, v2, 0.3f); System.out.println("lerp " + f(lp.x) + " " + f(lp.y) + " " + f(lp.z));
    PVector fa = PVector.fromAngle(2.0f); System.out.println("fromAngle " + f(fa.x) + " " + f(fa.y) + " " + f(fa.z));
    PVector sh = v2.copy().setHeading(-0.75f); System.out.println("setHeading " + f(sh.x) + " " + f(sh.y) + " " + f(sh.z));
    PVector dv = PVector.div(v1, 3); System.out.println("div " + f(dv.x) + " " + f(dv.y) + " " + f(dv.z));
    System.out.println("toString " + q(v2.toString()));
    p.randomSeed(42);
    PVector r2 = PVector.random2D(p); PVector r3 = PVector.random3D(p);
    System.out.println("random2D " + f(r2.x) + " " + f(r2.y) + " " + f(r2.z) + " random3D " + f(r3.x) + " " + f(r3.y) + " " + f(r3.z));

    System.out.println("// curves");
    PGraphics cg = new PGraphics();
    sb = new StringBuilder("points = {");
    for (float t : new float[] {0f, 0.25f, 0.5f, 0.9f, 1f}) sb.append("{").append(f(cg.bezierPoint(10, 80, 30, 95, t))).append(", ").append(f(cg.bezierTangent(10, 80, 30, 95, t))).append(", ").append(f(cg.curvePoint(5, 10, 80, 30, t))).append(", ").append(f(cg.curveTangent(5, 10, 80, 30, t))).append("}, ");
    System.out.println(sb + "};");
    cg.curveTightness(0.5f);
    sb = new StringBuilder("tight05 = {");
    for (float t : new float[] {0.25f, 0.75f}) sb.append(f(cg.curvePoint(5, 10, 80, 30, t))).append(", ");
    System.out.println(sb + "};");
    Rec rec = new Rec();
    rec.bezierDetail(20);
    rec.beginShape(PConstants.POLYGON);
    rec.vertex(30, 20);
    rec.bezierVertex(80, 0, 80, 75, 30, 75);
    sb = new StringBuilder("bezier20 = {");
    for (float[] q2 : rec.pts) sb.append("{").append(f(q2[0])).append(", ").append(f(q2[1])).append("}, ");
    System.out.println(sb + "};");
    rec.bezierDetail(7);
    rec.beginShape(PConstants.POLYGON);
    rec.vertex(10, 10);
    rec.quadraticVertex(50, 0, 60, 40);
    sb = new StringBuilder("quadratic7 = {");
    for (float[] q2 : rec.pts) sb.append("{").append(f(q2[0])).append(", ").append(f(q2[1])).append("}, ");
    System.out.println(sb + "};");
    rec.curveTightness(0);
    rec.curveDetail(5);
    rec.beginShape(PConstants.POLYGON);
    rec.curveVertex(84, 91); rec.curveVertex(68, 19); rec.curveVertex(21, 17); rec.curveVertex(32, 100); rec.curveVertex(40, 60);
    sb = new StringBuilder("curve5 = {");
    for (float[] q2 : rec.pts) sb.append("{").append(f(q2[0])).append(", ").append(f(q2[1])).append("}, ");
    System.out.println(sb + "};");
  }
}
*/
#pragma once
#include <cstdint>

namespace jref {

struct ColorMode5 { int mode; float x, y, z, a; };
struct HsbProbe { float red, green, blue, alpha, hue, saturation, brightness; };
// One colorMode(): color(int) for kColorInts, color(float) for kColorFloats, color(v1, v2, v3)
// and color(v1, v2, v3, maxA / 2) for kColorTriples, color(int, maxA / 4) for kColorInts,
// red() .. brightness() of kColorProbes, lerpColor(0xFF336699, 0x80FF0000, t) and
// lerpColor(0xFF00FF00, 0xFF0000FF, t) for kLerpAmounts.
struct ColorCase {
  ColorMode5 mode;
  uint32_t ofInt[10], ofFloat[9], ofTriple[11], ofTripleHalfAlpha[11], ofIntQuarterAlpha[10];
  HsbProbe probe[6];
  uint32_t lerp[14];
};
const int32_t kColorInts[10] = {0, 100, 200, 255, 256, 300, int32_t(0xFF00FF00u), 0x00FF0000, -5, int32_t(0x80FF8040u)};
const float kColorFloats[9] = {0, 0.5f, 1, 2, 127.5f, 200, 255, 300, -3};
const float kColorTriples[11][3] = {{0, 0, 0},     {1, 0, 0},          {0.5f, 0.25f, 1}, {255, 0, 0},
                                    {127.5f, 64, 32}, {120, 50, 80},   {359.9f, 100, 100}, {0, 0, 50},
                                    {30, 100, 100}, {300, 300, 300},   {60, 100, 50}};
const uint32_t kColorProbes[6] = {0xFF336699u, 0x80FF0000u, 0xFF00FF80u, 0x00000000u, 0xFFFFFFFFu, 0xC0123456u};
const float kLerpAmounts[7] = {-0.5f, 0, 0.25f, 0.5f, 0.8f, 1, 2};
const float kNoisePoints[7][3] = {{0, 0, 0},     {0.5f, 0.25f, 2.5f},        {1.3f, 7.7f, 0.01f}, {-3.25f, 100.5f, 17.125f},
                                  {123.456f, 0, 0}, {0.01f, 0.02f, 0.03f}, {4000.5f, 2.5f, 1e-3f}};
struct StrFloat { float v; const char* text; };
struct StrDouble { double v; const char* text; };
struct NfFloat { float v; int left, right; const char *nf, *nfs, *nfp; };
struct NfcFloat { float v; int right; const char* nfc; };
struct NfInt { int v, digits; const char *nf, *nfs, *nfp; };
struct NfcInt { int v; const char* nfc; };
struct RoundCase { float v; int rounded; };

// random() / randomGaussian() (PApplet over java.util.Random)
const float kSeed42Random1[] = {0x1.74833ap-1f, 0x1.bfd14p-5f, 0x1.5dcf76p-1f, 0x1.88b8p-5f, 0x1.3c20fp-2f, 0x1.e25776p-1f, };
const float kSeed42ThenRange10to20[] = {0x1.98aa44p3f, 0x1.113bd4p4f, 0x1.0a7ce2p4f, 0x1.5d395p3f, };
const float kSeed42ThenGaussian[] = {0x1.8ae4e4p-1f, -0x1.00eb14p-2f, -0x1.c0e496p0f, -0x1.23060cp-2f, -0x1.9a7da6p-2f, };
const float kSeed0Random100[] = {0x1.24631ap6f, 0x1.4c938ep6f, 0x1.80dbb4p4f, 0x1.e5137ep5f, };
const float kSeedMinus7RandomM5to5[] = {-0x1.27862ep1f, 0x1.00f55cp2f, 0x1.bb58p0f, 0x1.1d575p2f, };
// noise() at kNoisePoints
const float kNoiseSeed42[] = {0x1.5d3b08p-1f, 0x1.5974eep-2f, 0x1.097e4cp-1f, 0x1.41a304p-2f, 0x1.9e68ccp-2f, 0x1.5bfb3p-1f, 0x1.69fb7ep-2f, };
const float kNoiseSeed42Detail8[] = {0x1.019a14p0f, 0x1.b683bcp-2f, 0x1.76a58ep-1f, 0x1.e4b51cp-2f, 0x1.5c4c72p-1f, 0x1.fdd236p-1f, 0x1.ff4e72p-2f, };
const float kNoiseSeed0OneD[] = {0x1.5edd52p-1f, 0x1.62370cp-1f, 0x1.50336p-1f, 0x1.2dbb88p-1f, 0x1.0af186p-1f, 0x1.905274p-2f, };
// colours, one entry per colorMode(): see ColorCase
const ColorCase kColorCases[] = {
    {{1, 255.0f, 255.0f, 255.0f, 255.0f}, {0xFF000000u, 0xFF646464u, 0xFFC8C8C8u, 0xFFFFFFFFu, 0x00000100u, 0x0000012Cu, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF000000u, 0xFF010101u, 0xFF020202u, 0xFF7F7F7Fu, 0xFFC8C8C8u, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF000000u, }, {0xFF000000u, 0xFF010000u, 0xFF000001u, 0xFFFF0000u, 0xFF7F4020u, 0xFF783250u, 0xFFFF6464u, 0xFF000032u, 0xFF1E6464u, 0xFFFFFFFFu, 0xFF3C6432u, }, {0x7F000000u, 0x7F010000u, 0x7F000001u, 0x7FFF0000u, 0x7F7F4020u, 0x7F783250u, 0x7FFF6464u, 0x7F000032u, 0x7F1E6464u, 0x7FFFFFFFu, 0x7F3C6432u, }, {0x3F000000u, 0x3F646464u, 0x3FC8C8C8u, 0x3FFFFFFFu, 0x00000100u, 0x0000012Cu, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.98p5f, 0x1.98p6f, 0x1.32p7f, 0x1.fep7f, 0x1.298p7f, 0x1.54p7f, 0x1.32p7f}, {0x1.fep7f, 0x0.0p0f, 0x0.0p0f, 0x1.0p7f, 0x0.0p0f, 0x1.fep7f, 0x1.fep7f}, {0x0.0p0f, 0x1.fep7f, 0x1.0p7f, 0x1.fep7f, 0x1.a95556p6f, 0x1.fep7f, 0x1.fep7f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.fep7f, 0x1.fep7f, 0x1.fep7f, 0x1.fep7f, 0x0.0p0f, 0x0.0p0f, 0x1.fep7f}, {0x1.2p4f, 0x1.ap5f, 0x1.58p6f, 0x1.8p7f, 0x1.298p7f, 0x1.93417ep7f, 0x1.58p6f}, }, {0xFF336699u, 0xFF336699u, 0xDF664D73u, 0xC099334Du, 0x99D6141Fu, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00BF40u, 0xFF008080u, 0xFF0033CCu, 0xFF0000FFu, 0xFF0000FFu, }},
    {{1, 1.0f, 1.0f, 1.0f, 1.0f}, {0xFF000000u, 0x00000064u, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF7F7F7Fu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF000000u, }, {0xFF000000u, 0xFFFF0000u, 0xFF7F3FFFu, 0xFFFF0000u, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF0000FFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, }, {0x7F000000u, 0x7FFF0000u, 0x7F7F3FFFu, 0x7FFF0000u, 0x7FFFFFFFu, 0x7FFFFFFFu, 0x7FFFFFFFu, 0x7F0000FFu, 0x7FFFFFFFu, 0x7FFFFFFFu, 0x7FFFFFFFu, }, {0x3F000000u, 0x00000064u, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.99999ap-3f, 0x1.99999ap-2f, 0x1.333334p-1f, 0x1.0p0f, 0x1.2aaaaap-1f, 0x1.555556p-1f, 0x1.333334p-1f}, {0x1.0p0f, 0x0.0p0f, 0x0.0p0f, 0x1.010102p-1f, 0x0.0p0f, 0x1.0p0f, 0x1.0p0f}, {0x0.0p0f, 0x1.0p0f, 0x1.010102p-1f, 0x1.0p0f, 0x1.ab0056p-2f, 0x1.0p0f, 0x1.0p0f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.0p0f, 0x1.0p0f, 0x1.0p0f, 0x1.0p0f, 0x0.0p0f, 0x0.0p0f, 0x1.0p0f}, {0x1.212122p-4f, 0x1.a1a1a2p-3f, 0x1.59595ap-2f, 0x1.818182p-1f, 0x1.2aaaaap-1f, 0x1.94d654p-1f, 0x1.59595ap-2f}, }, {0xFF336699u, 0xFF336699u, 0xDF664D73u, 0xC099334Du, 0x99D6141Fu, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00BF40u, 0xFF008080u, 0xFF0033CCu, 0xFF0000FFu, 0xFF0000FFu, }},
    {{3, 360.0f, 100.0f, 100.0f, 100.0f}, {0xFF000000u, 0xFF464646u, 0xFF8D8D8Du, 0xFFB4B4B4u, 0xFFB5B5B5u, 0xFFD4D4D4u, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF000000u, 0xFF000000u, 0xFF010101u, 0xFF5A5A5Au, 0xFF8D8D8Du, 0xFFB4B4B4u, 0xFFD4D4D4u, 0xFF000000u, }, {0xFF000000u, 0xFF000000u, 0xFF020202u, 0xFF000000u, 0xFF1D5123u, 0xFF66CC66u, 0xFFFF0000u, 0xFF7F7F7Fu, 0xFFFF7F00u, 0xFFFF00FFu, 0xFF7F7F00u, }, {0x7F000000u, 0x7F000000u, 0x7F020202u, 0x7F000000u, 0x7F1D5123u, 0x7F66CC66u, 0x7FFF0000u, 0x7F7F7F7Fu, 0x7FFF7F00u, 0x7FFF00FFu, 0x7F7F7F00u, }, {0x3F000000u, 0x3F464646u, 0x3F8D8D8Du, 0x3FB4B4B4u, 0x3FB5B5B5u, 0x3FD4D4D4u, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.2p6f, 0x1.4p5f, 0x1.e00002p5f, 0x1.9p6f, 0x1.a4p7f, 0x1.0aaaacp6f, 0x1.e00002p5f}, {0x1.68p8f, 0x0.0p0f, 0x0.0p0f, 0x1.919194p5f, 0x0.0p0f, 0x1.9p6f, 0x1.9p6f}, {0x0.0p0f, 0x1.9p6f, 0x1.919194p5f, 0x1.9p6f, 0x1.2c3c3cp7f, 0x1.9p6f, 0x1.9p6f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.68p8f, 0x1.9p6f, 0x1.9p6f, 0x1.9p6f, 0x0.0p0f, 0x0.0p0f, 0x1.9p6f}, {0x1.969698p4f, 0x1.464646p4f, 0x1.0dcdcep5f, 0x1.2d2d2ep6f, 0x1.a4p7f, 0x1.3c4772p6f, 0x1.0dcdcep5f}, }, {0xFF336699u, 0xFF336699u, 0xDF2DB380u, 0xC04DCC22u, 0x99EBA910u, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00FF80u, 0xFF00FFFFu, 0xFF0066FFu, 0xFF0000FFu, 0xFF0000FFu, }},
    {{3, 100.0f, 100.0f, 100.0f, 100.0f}, {0xFF000000u, 0xFFFFFFFFu, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF010101u, 0xFF020202u, 0xFF050505u, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF000000u, }, {0xFF000000u, 0xFF000000u, 0xFF020202u, 0xFF000000u, 0xFF511D1Du, 0xFFCC6666u, 0xFFFF0000u, 0xFF7F7F7Fu, 0xFF32FF00u, 0xFFFF0000u, 0xFF00327Fu, }, {0x7F000000u, 0x7F000000u, 0x7F020202u, 0x7F000000u, 0x7F511D1Du, 0x7FCC6666u, 0x7FFF0000u, 0x7F7F7F7Fu, 0x7F32FF00u, 0x7FFF0000u, 0x7F00327Fu, }, {0x3F000000u, 0x3FFFFFFFu, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.4p4f, 0x1.4p5f, 0x1.e00002p5f, 0x1.9p6f, 0x1.d2aaaap5f, 0x1.0aaaacp6f, 0x1.e00002p5f}, {0x1.9p6f, 0x0.0p0f, 0x0.0p0f, 0x1.919194p5f, 0x0.0p0f, 0x1.9p6f, 0x1.9p6f}, {0x0.0p0f, 0x1.9p6f, 0x1.919194p5f, 0x1.9p6f, 0x1.4d9844p5f, 0x1.9p6f, 0x1.9p6f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.9p6f, 0x1.9p6f, 0x1.9p6f, 0x1.9p6f, 0x0.0p0f, 0x0.0p0f, 0x1.9p6f}, {0x1.c3c3c6p2f, 0x1.464646p4f, 0x1.0dcdcep5f, 0x1.2d2d2ep6f, 0x1.d2aaaap5f, 0x1.3c4772p6f, 0x1.0dcdcep5f}, }, {0xFF336699u, 0xFF336699u, 0xDF2DB380u, 0xC04DCC22u, 0x99EBA910u, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00FF80u, 0xFF00FFFFu, 0xFF0066FFu, 0xFF0000FFu, 0xFF0000FFu, }},
    {{1, 255.0f, 255.0f, 255.0f, 100.0f}, {0xFF000000u, 0xFF646464u, 0xFFC8C8C8u, 0xFFFFFFFFu, 0x00000100u, 0x0000012Cu, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF000000u, 0xFF010101u, 0xFF020202u, 0xFF7F7F7Fu, 0xFFC8C8C8u, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF000000u, }, {0xFF000000u, 0xFF010000u, 0xFF000001u, 0xFFFF0000u, 0xFF7F4020u, 0xFF783250u, 0xFFFF6464u, 0xFF000032u, 0xFF1E6464u, 0xFFFFFFFFu, 0xFF3C6432u, }, {0x7F000000u, 0x7F010000u, 0x7F000001u, 0x7FFF0000u, 0x7F7F4020u, 0x7F783250u, 0x7FFF6464u, 0x7F000032u, 0x7F1E6464u, 0x7FFFFFFFu, 0x7F3C6432u, }, {0x3F000000u, 0x3F646464u, 0x3FC8C8C8u, 0x3FFFFFFFu, 0x00000100u, 0x0000012Cu, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.98p5f, 0x1.98p6f, 0x1.32p7f, 0x1.9p6f, 0x1.298p7f, 0x1.54p7f, 0x1.32p7f}, {0x1.fep7f, 0x0.0p0f, 0x0.0p0f, 0x1.919194p5f, 0x0.0p0f, 0x1.fep7f, 0x1.fep7f}, {0x0.0p0f, 0x1.fep7f, 0x1.0p7f, 0x1.9p6f, 0x1.a95556p6f, 0x1.fep7f, 0x1.fep7f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.fep7f, 0x1.fep7f, 0x1.fep7f, 0x1.9p6f, 0x0.0p0f, 0x0.0p0f, 0x1.fep7f}, {0x1.2p4f, 0x1.ap5f, 0x1.58p6f, 0x1.2d2d2ep6f, 0x1.298p7f, 0x1.93417ep7f, 0x1.58p6f}, }, {0xFF336699u, 0xFF336699u, 0xDF664D73u, 0xC099334Du, 0x99D6141Fu, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00BF40u, 0xFF008080u, 0xFF0033CCu, 0xFF0000FFu, 0xFF0000FFu, }},
    {{1, 100.0f, 200.0f, 300.0f, 400.0f}, {0xFF000000u, 0xFFFFFFFFu, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0xFF00FF00u, 0x00FF0000u, 0xFFFFFFFBu, 0x80FF8040u, }, {0xFF000000u, 0xFF010101u, 0xFF020202u, 0xFF050505u, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFF000000u, }, {0xFF000000u, 0xFF020000u, 0xFF010000u, 0xFFFF0000u, 0xFFFF511Bu, 0xFFFF3F44u, 0xFFFF7F55u, 0xFF00002Au, 0xFF4C7F55u, 0xFFFFFFFFu, 0xFF997F2Au, }, {0x7F000000u, 0x7F020000u, 0x7F010000u, 0x7FFF0000u, 0x7FFF511Bu, 0x7FFF3F44u, 0x7FFF7F55u, 0x7F00002Au, 0x7F4C7F55u, 0x7FFFFFFFu, 0x7F997F2Au, }, {0x3F000000u, 0x3FFFFFFFu, 0x000000C8u, 0x000000FFu, 0x00000100u, 0x0000012Cu, 0x3F00FF00u, 0x00FF0000u, 0x3FFFFFFBu, 0x20FF8040u, }, {{0x1.4p4f, 0x1.4p6f, 0x1.68p7f, 0x1.9p8f, 0x1.d2aaaap5f, 0x1.0aaaacp7f, 0x1.68p7f}, {0x1.9p6f, 0x0.0p0f, 0x0.0p0f, 0x1.919194p7f, 0x0.0p0f, 0x1.9p7f, 0x1.2cp8f}, {0x0.0p0f, 0x1.9p7f, 0x1.2d2d2ep7f, 0x1.9p8f, 0x1.4d9844p5f, 0x1.9p7f, 0x1.2cp8f}, {0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f, 0x0.0p0f}, {0x1.9p6f, 0x1.9p7f, 0x1.2cp8f, 0x1.9p8f, 0x0.0p0f, 0x0.0p0f, 0x1.2cp8f}, {0x1.c3c3c6p2f, 0x1.464646p5f, 0x1.94b4b6p6f, 0x1.2d2d2ep8f, 0x1.d2aaaap5f, 0x1.3c4772p7f, 0x1.94b4b6p6f}, }, {0xFF336699u, 0xFF336699u, 0xDF664D73u, 0xC099334Du, 0x99D6141Fu, 0x80FF0000u, 0x80FF0000u, 0xFF00FF00u, 0xFF00FF00u, 0xFF00BF40u, 0xFF008080u, 0xFF0033CCu, 0xFF0000FFu, 0xFF0000FFu, }},
};
const StrFloat kStrFloat[] = {{0x0.0p0f, "0.0"}, {0x1.0p0f, "1.0"}, {-0x1.0p0f, "-1.0"}, {0x1.99999ap-4f, "0.1"}, {0x1.8p0f, "1.5"}, {0x1.921fap1f, "3.14159"}, {0x1.9p6f, "100.0"}, {0x1.2d687p20f, "1234567.0"}, {0x1.312dp23f, "1.0E7"}, {0x1.78c29cp23f, "1.2345678E7"}, {0x1.0624dep-10f, "0.001"}, {0x1.a36e2ep-14f, "1.0E-4"}, {0x1.4f8b58p-17f, "1.0E-5"}, {0x1.edd2f2p6f, "123.456"}, {-0x0.0p0f, "-0.0"}, {0x1.47ae14p-9f, "0.0025"}, {0x1.2a05f2p33f, "1.0E10"}, {0x1.fffffep127f, "3.4028235E38"}, {0x1.0p-126f, "1.17549435E-38"}, {0x1.333334p-2f, "0.3"}, {0x1.555556p-1f, "0.6666667"}, {0x1.0p24f, "1.6777216E7"}, {0x1.0624dcp-10f, "9.999999E-4"}, {0x0.00000ap-126f, "7.0E-45"}, };
const StrDouble kStrDouble[] = {{0.0, "0.0"}, {1.0, "1.0"}, {0.1, "0.1"}, {0.3333333333333333, "0.3333333333333333"}, {1.0E7, "1.0E7"}, {0.001, "0.001"}, {1.0E-4, "1.0E-4"}, {1.23456789125E8, "1.23456789125E8"}, {1.9999999999999998E23, "1.9999999999999998E23"}, {4.9E-324, "4.9E-324"}, };
const NfFloat kNfFloat[] = {{0x0.0p0f, 0, 0, "0", " 0", "+0"}, {0x0.0p0f, 0, 2, "0.00", " 0.00", "+0.00"}, {0x0.0p0f, 3, 1, "000.0", " 000.0", "+000.0"}, {0x0.0p0f, 1, 3, "0.000", " 0.000", "+0.000"}, {0x0.0p0f, 5, 0, "00000", " 00000", "+00000"}, {0x0.0p0f, 0, 1, "0.0", " 0.0", "+0.0"}, {0x0.0p0f, 2, 4, "00.0000", " 00.0000", "+00.0000"}, {0x1.921fap1f, 0, 0, "3.142", " 3.142", "+3.142"}, {0x1.921fap1f, 0, 2, "3.14", " 3.14", "+3.14"}, {0x1.921fap1f, 3, 1, "003.1", " 003.1", "+003.1"}, {0x1.921fap1f, 1, 3, "3.142", " 3.142", "+3.142"}, {0x1.921fap1f, 5, 0, "00003.142", " 00003.142", "+00003.142"}, {0x1.921fap1f, 0, 1, "3.1", " 3.1", "+3.1"}, {0x1.921fap1f, 2, 4, "03.1416", " 03.1416", "+03.1416"}, {-0x1.921fap1f, 0, 0, "-3.142", "-3.142", "-3.142"}, {-0x1.921fap1f, 0, 2, "-3.14", "-3.14", "-3.14"}, {-0x1.921fap1f, 3, 1, "-003.1", "-003.1", "-003.1"}, {-0x1.921fap1f, 1, 3, "-3.142", "-3.142", "-3.142"}, {-0x1.921fap1f, 5, 0, "-00003.142", "-00003.142", "-00003.142"}, {-0x1.921fap1f, 0, 1, "-3.1", "-3.1", "-3.1"}, {-0x1.921fap1f, 2, 4, "-03.1416", "-03.1416", "-03.1416"}, {0x1.0p-3f, 0, 0, "0.125", " 0.125", "+0.125"}, {0x1.0p-3f, 0, 2, "0.12", " 0.12", "+0.12"}, {0x1.0p-3f, 3, 1, "000.1", " 000.1", "+000.1"}, {0x1.0p-3f, 1, 3, "0.125", " 0.125", "+0.125"}, {0x1.0p-3f, 5, 0, "00000.125", " 00000.125", "+00000.125"}, {0x1.0p-3f, 0, 1, "0.1", " 0.1", "+0.1"}, {0x1.0p-3f, 2, 4, "00.1250", " 00.1250", "+00.1250"}, {0x1.8p-2f, 0, 0, "0.375", " 0.375", "+0.375"}, {0x1.8p-2f, 0, 2, "0.38", " 0.38", "+0.38"}, {0x1.8p-2f, 3, 1, "000.4", " 000.4", "+000.4"}, {0x1.8p-2f, 1, 3, "0.375", " 0.375", "+0.375"}, {0x1.8p-2f, 5, 0, "00000.375", " 00000.375", "+00000.375"}, {0x1.8p-2f, 0, 1, "0.4", " 0.4", "+0.4"}, {0x1.8p-2f, 2, 4, "00.3750", " 00.3750", "+00.3750"}, {0x1.4p1f, 0, 0, "2.5", " 2.5", "+2.5"}, {0x1.4p1f, 0, 2, "2.50", " 2.50", "+2.50"}, {0x1.4p1f, 3, 1, "002.5", " 002.5", "+002.5"}, {0x1.4p1f, 1, 3, "2.500", " 2.500", "+2.500"}, {0x1.4p1f, 5, 0, "00002.5", " 00002.5", "+00002.5"}, {0x1.4p1f, 0, 1, "2.5", " 2.5", "+2.5"}, {0x1.4p1f, 2, 4, "02.5000", " 02.5000", "+02.5000"}, {-0x1.0624dep-10f, 0, 0, "-0.001", "-0.001", "-0.001"}, {-0x1.0624dep-10f, 0, 2, "-0.00", "-0.00", "-0.00"}, {-0x1.0624dep-10f, 3, 1, "-000.0", "-000.0", "-000.0"}, {-0x1.0624dep-10f, 1, 3, "-0.001", "-0.001", "-0.001"}, {-0x1.0624dep-10f, 5, 0, "-00000.001", "-00000.001", "-00000.001"}, {-0x1.0624dep-10f, 0, 1, "-0.0", "-0.0", "-0.0"}, {-0x1.0624dep-10f, 2, 4, "-00.0010", "-00.0010", "-00.0010"}, {0x1.34a456p10f, 0, 0, "1234.568", " 1234.568", "+1234.568"}, {0x1.34a456p10f, 0, 2, "1234.57", " 1234.57", "+1234.57"}, {0x1.34a456p10f, 3, 1, "1234.6", " 1234.6", "+1234.6"}, {0x1.34a456p10f, 1, 3, "1234.568", " 1234.568", "+1234.568"}, {0x1.34a456p10f, 5, 0, "01234.568", " 01234.568", "+01234.568"}, {0x1.34a456p10f, 0, 1, "1234.6", " 1234.6", "+1234.6"}, {0x1.34a456p10f, 2, 4, "1234.5677", " 1234.5677", "+1234.5677"}, {0x1.0147aep0f, 0, 0, "1.005", " 1.005", "+1.005"}, {0x1.0147aep0f, 0, 2, "1.00", " 1.00", "+1.00"}, {0x1.0147aep0f, 3, 1, "001.0", " 001.0", "+001.0"}, {0x1.0147aep0f, 1, 3, "1.005", " 1.005", "+1.005"}, {0x1.0147aep0f, 5, 0, "00001.005", " 00001.005", "+00001.005"}, {0x1.0147aep0f, 0, 1, "1.0", " 1.0", "+1.0"}, {0x1.0147aep0f, 2, 4, "01.0050", " 01.0050", "+01.0050"}, {0x1.8ffae2p6f, 0, 0, "99.995", " 99.995", "+99.995"}, {0x1.8ffae2p6f, 0, 2, "100.00", " 100.00", "+100.00"}, {0x1.8ffae2p6f, 3, 1, "100.0", " 100.0", "+100.0"}, {0x1.8ffae2p6f, 1, 3, "99.995", " 99.995", "+99.995"}, {0x1.8ffae2p6f, 5, 0, "00099.995", " 00099.995", "+00099.995"}, {0x1.8ffae2p6f, 0, 1, "100.0", " 100.0", "+100.0"}, {0x1.8ffae2p6f, 2, 4, "99.9950", " 99.9950", "+99.9950"}, {0x1.0624dep-10f, 0, 0, "0.001", " 0.001", "+0.001"}, {0x1.0624dep-10f, 0, 2, "0.00", " 0.00", "+0.00"}, {0x1.0624dep-10f, 3, 1, "000.0", " 000.0", "+000.0"}, {0x1.0624dep-10f, 1, 3, "0.001", " 0.001", "+0.001"}, {0x1.0624dep-10f, 5, 0, "00000.001", " 00000.001", "+00000.001"}, {0x1.0624dep-10f, 0, 1, "0.0", " 0.0", "+0.0"}, {0x1.0624dep-10f, 2, 4, "00.0010", " 00.0010", "+00.0010"}, {0x1.2d687ep20f, 0, 0, "1234567.875", " 1234567.875", "+1234567.875"}, {0x1.2d687ep20f, 0, 2, "1234567.88", " 1234567.88", "+1234567.88"}, {0x1.2d687ep20f, 3, 1, "1234567.9", " 1234567.9", "+1234567.9"}, {0x1.2d687ep20f, 1, 3, "1234567.875", " 1234567.875", "+1234567.875"}, {0x1.2d687ep20f, 5, 0, "1234567.875", " 1234567.875", "+1234567.875"}, {0x1.2d687ep20f, 0, 1, "1234567.9", " 1234567.9", "+1234567.9"}, {0x1.2d687ep20f, 2, 4, "1234567.8750", " 1234567.8750", "+1234567.8750"}, };
const NfcFloat kNfcFloat[] = {{0x0.0p0f, 0, "0"}, {0x0.0p0f, 2, "0.00"}, {0x1.921fap1f, 0, "3.142"}, {0x1.921fap1f, 2, "3.14"}, {-0x1.921fap1f, 0, "-3.142"}, {-0x1.921fap1f, 2, "-3.14"}, {0x1.0p-3f, 0, "0.125"}, {0x1.0p-3f, 2, "0.12"}, {0x1.8p-2f, 0, "0.375"}, {0x1.8p-2f, 2, "0.38"}, {0x1.4p1f, 0, "2.5"}, {0x1.4p1f, 2, "2.50"}, {-0x1.0624dep-10f, 0, "-0.001"}, {-0x1.0624dep-10f, 2, "-0.00"}, {0x1.34a456p10f, 0, "1,234.568"}, {0x1.34a456p10f, 2, "1,234.57"}, {0x1.0147aep0f, 0, "1.005"}, {0x1.0147aep0f, 2, "1.00"}, {0x1.8ffae2p6f, 0, "99.995"}, {0x1.8ffae2p6f, 2, "100.00"}, {0x1.0624dep-10f, 0, "0.001"}, {0x1.0624dep-10f, 2, "0.00"}, {0x1.2d687ep20f, 0, "1,234,567.875"}, {0x1.2d687ep20f, 2, "1,234,567.88"}, };
const NfInt kNfInt[] = {{0, 0, "0", " 0", "+0"}, {0, 1, "0", " 0", "+0"}, {0, 3, "000", " 000", "+000"}, {0, 8, "00000000", " 00000000", "+00000000"}, {7, 0, "7", " 7", "+7"}, {7, 1, "7", " 7", "+7"}, {7, 3, "007", " 007", "+007"}, {7, 8, "00000007", " 00000007", "+00000007"}, {-7, 0, "-7", "-7", "-7"}, {-7, 1, "-7", "-7", "-7"}, {-7, 3, "-007", "-007", "-007"}, {-7, 8, "-00000007", "-00000007", "-00000007"}, {42, 0, "42", " 42", "+42"}, {42, 1, "42", " 42", "+42"}, {42, 3, "042", " 042", "+042"}, {42, 8, "00000042", " 00000042", "+00000042"}, {12345, 0, "12345", " 12345", "+12345"}, {12345, 1, "12345", " 12345", "+12345"}, {12345, 3, "12345", " 12345", "+12345"}, {12345, 8, "00012345", " 00012345", "+00012345"}, {-1234567, 0, "-1234567", "-1234567", "-1234567"}, {-1234567, 1, "-1234567", "-1234567", "-1234567"}, {-1234567, 3, "-1234567", "-1234567", "-1234567"}, {-1234567, 8, "-01234567", "-01234567", "-01234567"}, {2147483647, 0, "2147483647", " 2147483647", "+2147483647"}, {2147483647, 1, "2147483647", " 2147483647", "+2147483647"}, {2147483647, 3, "2147483647", " 2147483647", "+2147483647"}, {2147483647, 8, "2147483647", " 2147483647", "+2147483647"}, };
const NfcInt kNfcInt[] = {{0, "0"}, {7, "7"}, {-7, "-7"}, {42, "42"}, {12345, "12,345"}, {-1234567, "-1,234,567"}, {2147483647, "2,147,483,647"}, };
const StrFloat kNf1[] = {{0x1.8p1f, "3"}, {0x1.cp1f, "3.5"}, {-0x1.0p1f, "-2"}, {0x1.2a05f2p33f, "1.0E10"}, {0x1.0p-2f, "0.25"}, };
const RoundCase kRound[] = {{0x1.4p1f, 3}, {-0x1.4p1f, -2}, {0x1.fffffep-2f, 0}, {-0x1.0p-1f, 0}, {0x1.8p0f, 2}, {0x1.d9999ap1f, 4}, {-0x1.d9999ap1f, -4}, {0x1.2a05f2p33f, 2147483647}, {-0x1.2a05f2p33f, INT32_MIN}, };
const float kCurvePoints[][4] = {{0x1.4p3f, 0x1.a4p7f, 0x1.4p3f, 0x1.2cp5f}, {0x1.5d6p5f, 0x1.284p6f, 0x1.9bep4f, 0x1.4aap6f}, {0x1.b3p5f, 0x1.a4p4f, 0x1.838p5f, 0x1.748p6f}, {0x1.3adc26p6f, 0x1.0a19ap7f, 0x1.36451cp6f, 0x1.2dccdp5f}, {0x1.7cp6f, 0x1.86p7f, 0x1.4p6f, 0x1.4p3f}, };
const float kCurveTight05[] = {0x1.757p4f, 0x1.14f4p6f, };
const float kBezier20[][2] = {{0x1.ep4f, 0x1.4p4f}, {0x1.29p5f, 0x1.1b0f5cp4f}, {0x1.5cp5f, 0x1.0ae148p4f}, {0x1.89p5f, 0x1.0d6b86p4f}, {0x1.bp5f, 0x1.20a3d8p4f}, {0x1.d1p5f, 0x1.428002p4f}, {0x1.ecp5f, 0x1.70f5c6p4f}, {0x1.008p6f, 0x1.a9fae6p4f}, {0x1.08p6f, 0x1.eb8524p4f}, {0x1.0c8p6f, 0x1.19c522p5f}, {0x1.0ep6f, 0x1.400004p5f}, {0x1.0c8p6f, 0x1.676e1ap5f}, {0x1.08p6f, 0x1.8f0a44p5f}, {0x1.008p6f, 0x1.b5cf64p5f}, {0x1.ecp5f, 0x1.dab85ap5f}, {0x1.d1p5f, 0x1.fcc00ap5f}, {0x1.bp5f, 0x1.0d70aap6f}, {0x1.89p5f, 0x1.1a0b8cp6f}, {0x1.5cp5f, 0x1.23ae1cp6f}, {0x1.29p5f, 0x1.29d5cap6f}, {0x1.e00002p4f, 0x1.2c0008p6f}, };
const float kQuadratic7[][2] = {{0x1.4p3f, 0x1.4p3f}, {0x1.4d0facp4f, 0x1.053978p3f}, {0x1.e687d6p4f, 0x1.0bc14ep3f}, {0x1.36344p5f, 0x1.539784p3f}, {0x1.6f58d4p5f, 0x1.dcbc18p3f}, {0x1.9eb1a6p5f, 0x1.539784p4f}, {0x1.c43eb8p5f, 0x1.d9782cp4f}, {0x1.e00008p5f, 0x1.400002p5f}, };
const float kCurve5Recorded[][2] = {{0x1.1p6f, 0x1.3p4f}, {0x1.dd3f7cp5f, 0x1.9851ecp3f}, {0x1.852f1ap5f, 0x1.228f6p3f}, {0x1.28e56p5f, 0x1.0a3d78p3f}, {0x1.b2f1a8p4f, 0x1.5ae154p3f}, {0x1.4ffffap4f, 0x1.10000ap4f}, {0x1.5p4f, 0x1.1p4f}, {0x1.389376p4f, 0x1.e20c4cp4f}, {0x1.55e356p4f, 0x1.8fdf3ep5f}, {0x1.908316p4f, 0x1.1e4dd4p6f}, {0x1.d1062ap4f, 0x1.67a5e6p6f}, {0x1.000004p5f, 0x1.900004p6f}, };
// PVector lines, as printed:
//   mag 0x1.ap3f magSq 0x1.52p7f dist 0x1.97afa8p3f dot 0x1.ap2f
//   cross -0x1.7p4f -0x1.2cp4f 0x1.8p3f
//   normalize 0x1.d89d8ap-3f 0x1.3b13b2p-2f 0x1.d89d8ap-1f
//   limit5 0x1.276276p0f 0x1.89d89ep0f 0x1.276276p2f
//   setMag10 -0x1.7e1824p2f 0x1.fd7586p2f 0x1.fd7586p-1f
//   heading 0x1.1b6e1ap1f angleBetween 0x1.5ed5e6p0f angle_same 0x0.0p0f angle_opp 0x1.921fb6p1f
//   rotate -0x1.2f7b62p1f -0x1.95ee1ap-1f 0x1.0p-2f
//   lerp 0x1.a66666p0f 0x1.b33334p1f 0x1.0f3334p3f
//   fromAngle -0x1.aa2266p-2f 0x1.d18f6ep-1f 0x0.0p0f
//   setHeading 0x1.d69dcep0f -0x1.b66cb4p0f 0x1.0p-2f
//   div 0x1.0p0f 0x1.555556p0f 0x1.0p2f
//   toString "[ -1.5, 2.0, 0.25 ]"
//   random2D -0x1.1fc13p-3f -0x1.faebc2p-1f 0x0.0p0f random3D 0x1.c08f4ap-1f 0x1.40da4ep-2f 0x1.773dd8p-2f

}  // namespace jref
