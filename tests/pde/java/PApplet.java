// PApplet.java - a stand-in for Processing's PApplet, for the text-only sketches of the .pde
// corpus: the reference the C++ port's printed output is checked against is what Java itself
// prints for the same sketch. Written for this project from Processing's reference (what each
// function returns); drawing functions do nothing here. The number text is Java's own.
import java.util.*;

public class PApplet {
  public int width = 100, height = 100, frameCount = 0;
  public int mouseX, mouseY, pmouseX, pmouseY, mouseButton, keyCode;
  public char key;
  public boolean mousePressed, keyPressed;
  public float frameRate = 60;
  public boolean looping = true, exited = false;

  public static final float PI = (float) Math.PI, HALF_PI = PI / 2, QUARTER_PI = PI / 4, TWO_PI = PI * 2, TAU = TWO_PI;
  public static final float DEG_TO_RAD = PI / 180.0f, RAD_TO_DEG = 180.0f / PI;
  public static final String JAVA2D = "java2d", P2D = "p2d", P3D = "p3d";
  public static final int CODED = 0xFFFF, UP = 38, DOWN = 40, LEFT = 37, RIGHT = 39, CENTER = 3, SHIFT = 16;
  public static final int BACKSPACE = 8, TAB = 9, ENTER = 10, RETURN = 13, ESC = 27, DELETE = 127;
  public static final int POINTS = 3, LINES = 5, TRIANGLES = 9, QUADS = 17, CLOSE = 2;

  public void settings() {}
  public void setup() {}
  public void draw() {}
  public void keyPressed() {}
  public void mousePressed() {}

  public void size(int w, int h) { width = w; height = h; }
  public void size(int w, int h, String renderer) { size(w, h); }
  public void noLoop() { looping = false; }
  public void loop() { looping = true; }
  public void exit() { exited = true; }
  public int millis() { return frameCount * 1000 / 60; }

  // ---- drawing: nothing happens in this stand-in
  public void background(float g) {}
  public void background(float r, float g, float b) {}
  public void fill(float g) {}
  public void fill(float r, float g, float b) {}
  public void stroke(float g) {}
  public void noStroke() {}
  public void noFill() {}
  public void lights() {}
  public void box(float s) {}
  public void sphere(float r) {}
  public void translate(float x, float y) {}
  public void translate(float x, float y, float z) {}
  public void rotateX(float a) {}
  public void rotateY(float a) {}
  public void pushMatrix() {}
  public void popMatrix() {}
  public void text(String s, float x, float y) {}
  public void textSize(float s) {}

  // ---- random: java.util.Random, as Processing uses it
  Random internalRandom;
  public final float random(float high) {
    if (high == 0 || high != high) return 0;
    if (internalRandom == null) internalRandom = new Random();
    float value;
    do {
      value = internalRandom.nextFloat() * high;
    } while (value == high);
    return value;
  }
  public final float random(float low, float high) {
    if (low >= high) return low;
    float diff = high - low, value;
    do {
      value = random(diff) + low;
    } while (value == high);
    return value;
  }
  public final void randomSeed(long seed) {
    if (internalRandom == null) internalRandom = new Random();
    internalRandom.setSeed(seed);
  }

  // ---- output
  public static void println() { System.out.println(); }
  public static void println(boolean x) { System.out.println(x); }
  public static void println(byte x) { System.out.println(x); }
  public static void println(char x) { System.out.println(x); }
  public static void println(int x) { System.out.println(x); }
  public static void println(long x) { System.out.println(x); }
  public static void println(float x) { System.out.println(x); }
  public static void println(double x) { System.out.println(x); }
  public static void println(String x) { System.out.println(x); }
  public static void println(Object... xs) {
    print(xs);
    System.out.println();
  }
  public static void println(Object x) {
    if (x == null) System.out.println("null");
    else if (x.getClass().isArray()) printArray(x);
    else System.out.println(x);
  }
  public static void print(boolean x) { System.out.print(x); }
  public static void print(char x) { System.out.print(x); }
  public static void print(int x) { System.out.print(x); }
  public static void print(float x) { System.out.print(x); }
  public static void print(double x) { System.out.print(x); }
  public static void print(String x) { System.out.print(x); }
  public static void print(Object... xs) {
    StringBuilder sb = new StringBuilder();
    for (Object o : xs) {
      if (sb.length() != 0) sb.append(" ");
      sb.append(o == null ? "null" : o);
    }
    System.out.print(sb);
  }
  public static void printArray(Object what) {
    if (what instanceof int[]) { int[] a = (int[]) what; for (int i = 0; i < a.length; i++) System.out.println("[" + i + "] " + a[i]); }
    else if (what instanceof float[]) { float[] a = (float[]) what; for (int i = 0; i < a.length; i++) System.out.println("[" + i + "] " + a[i]); }
    else if (what instanceof boolean[]) { boolean[] a = (boolean[]) what; for (int i = 0; i < a.length; i++) System.out.println("[" + i + "] " + a[i]); }
    else if (what instanceof char[]) { char[] a = (char[]) what; for (int i = 0; i < a.length; i++) System.out.println("[" + i + "] '" + a[i] + "'"); }
    else if (what instanceof Object[]) {
      Object[] a = (Object[]) what;
      for (int i = 0; i < a.length; i++)
        System.out.println("[" + i + "] " + (a[i] instanceof String ? "\"" + a[i] + "\"" : String.valueOf(a[i])));
    } else System.out.println(what);
  }

  // ---- conversions
  public static String str(boolean x) { return String.valueOf(x); }
  public static String str(char x) { return String.valueOf(x); }
  public static String str(int x) { return String.valueOf(x); }
  public static String str(float x) { return String.valueOf(x); }
  public static String str(String x) { return x; }
  public static int parseInt(boolean x) { return x ? 1 : 0; }
  public static int parseInt(char x) { return x; }
  public static int parseInt(byte x) { return x; }
  public static int parseInt(float x) { return (int) x; }
  public static int parseInt(String what) { return parseInt(what, 0); }
  public static int parseInt(String what, int otherwise) {
    try {
      int offset = what.indexOf('.');
      return Integer.parseInt(offset == -1 ? what : what.substring(0, offset));
    } catch (NumberFormatException e) {
      return otherwise;
    }
  }
  public static float parseFloat(int x) { return x; }
  public static float parseFloat(String what) {
    try {
      return Float.parseFloat(what);
    } catch (NumberFormatException e) {
      return Float.NaN;
    }
  }
  public static boolean parseBoolean(int x) { return x != 0; }
  public static boolean parseBoolean(String s) { return Boolean.parseBoolean(s); }
  public static char parseChar(int x) { return (char) x; }
  public static byte parseByte(int x) { return (byte) x; }
  public static byte parseByte(char x) { return (byte) x; }
  public static byte parseByte(float x) { return (byte) (int) x; }

  // ---- math: float in, float out (Processing computes in double, then rounds)
  public static float map(float v, float a, float b, float c, float d) { return c + (d - c) * ((v - a) / (b - a)); }
  public static float sq(float n) { return n * n; }
  public static float sqrt(float n) { return (float) Math.sqrt(n); }
  public static float pow(float a, float b) { return (float) Math.pow(a, b); }
  public static float sin(float a) { return (float) Math.sin(a); }
  public static float cos(float a) { return (float) Math.cos(a); }
  public static float atan2(float y, float x) { return (float) Math.atan2(y, x); }
  public static float radians(float d) { return DEG_TO_RAD * d; }
  public static float degrees(float r) { return RAD_TO_DEG * r; }
  public static int abs(int n) { return n < 0 ? -n : n; }
  public static float abs(float n) { return n < 0 ? -n : n; }
  public static int min(int a, int b) { return a < b ? a : b; }
  public static float min(float a, float b) { return a < b ? a : b; }
  public static int max(int a, int b) { return a > b ? a : b; }
  public static float max(float a, float b) { return a > b ? a : b; }
  public static int constrain(int a, int lo, int hi) { return a < lo ? lo : (a > hi ? hi : a); }
  public static float constrain(float a, float lo, float hi) { return a < lo ? lo : (a > hi ? hi : a); }
  public static int floor(float n) { return (int) Math.floor(n); }
  public static int ceil(float n) { return (int) Math.ceil(n); }
  public static int round(float n) { return Math.round(n); }
  public static float dist(float x1, float y1, float x2, float y2) { return sqrt(sq(x2 - x1) + sq(y2 - y1)); }
  public static float lerp(float a, float b, float t) { return a + (b - a) * t; }

  // ---- strings and arrays
  public static String join(String[] list, String sep) { return String.join(sep, list); }
  public static String[] split(String v, char delim) { return split(v, String.valueOf(delim)); }
  public static String[] split(String v, String delim) {
    List<String> out = new ArrayList<>();
    int at = 0, hit;
    while ((hit = v.indexOf(delim, at)) != -1) { out.add(v.substring(at, hit)); at = hit + delim.length(); }
    out.add(v.substring(at));
    return out.toArray(new String[0]);
  }
  public static String[] splitTokens(String v, String delims) {
    StringTokenizer t = new StringTokenizer(v, delims);
    String[] out = new String[t.countTokens()];
    for (int i = 0; t.hasMoreTokens(); i++) out[i] = t.nextToken();
    return out;
  }
  public static String[] splitTokens(String v) { return splitTokens(v, " \t\n\r\f\u00A0"); }
  public static String trim(String s) { return s.replace('\u00A0', ' ').trim(); }
  public static String hex(int v) { return hex(v, 8); }
  public static String hex(int v, int digits) {
    String s = Integer.toHexString(v).toUpperCase();
    while (s.length() < 8) s = "0" + s;
    return digits < 8 ? s.substring(8 - digits) : s;
  }
  public static String binary(int v) { return Integer.toBinaryString(v); }
  public static int unhex(String s) { return (int) Long.parseLong(s, 16); }
  public static int[] append(int[] a, int v) { int[] b = Arrays.copyOf(a, a.length + 1); b[a.length] = v; return b; }
  public static float[] append(float[] a, float v) { float[] b = Arrays.copyOf(a, a.length + 1); b[a.length] = v; return b; }
  public static String[] append(String[] a, String v) { String[] b = Arrays.copyOf(a, a.length + 1); b[a.length] = v; return b; }
  public static Object append(Object a, Object v) {
    int n = java.lang.reflect.Array.getLength(a);
    Object b = java.lang.reflect.Array.newInstance(a.getClass().getComponentType(), n + 1);
    System.arraycopy(a, 0, b, 0, n);
    java.lang.reflect.Array.set(b, n, v);
    return b;
  }
  public static int[] shorten(int[] a) { return Arrays.copyOf(a, a.length - 1); }
  public static int[] expand(int[] a) { return Arrays.copyOf(a, a.length > 0 ? a.length << 1 : 1); }
  public static int[] expand(int[] a, int n) { return Arrays.copyOf(a, n); }
  public static int[] concat(int[] a, int[] b) { int[] c = Arrays.copyOf(a, a.length + b.length); System.arraycopy(b, 0, c, a.length, b.length); return c; }
  public static int[] subset(int[] a, int start, int count) { return Arrays.copyOfRange(a, start, start + count); }
  public static int[] reverse(int[] a) { int[] b = new int[a.length]; for (int i = 0; i < a.length; i++) b[i] = a[a.length - 1 - i]; return b; }
  public static int[] sort(int[] a) { int[] b = a.clone(); Arrays.sort(b); return b; }
  public static float[] sort(float[] a) { float[] b = a.clone(); Arrays.sort(b); return b; }
  public static String[] sort(String[] a) { String[] b = a.clone(); Arrays.sort(b); return b; }
  public static void arrayCopy(Object src, int sp, Object dst, int dp, int n) { System.arraycopy(src, sp, dst, dp, n); }
  public static void arrayCopy(Object src, Object dst, int n) { System.arraycopy(src, 0, dst, 0, n); }
}
