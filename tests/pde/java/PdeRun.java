// PdeRun.java - runs .pde sketches on a real JVM: the independent reference for what the C++
// port of a sketch prints.
//
//   java PdeRun <outDir> <frames> <sketchFolder>...
//
// Each sketch is turned into Java the way Processing's preprocessor does it (its documented
// rules: a float literal without f/d becomes a float, `color` is int, #RRGGBB is 0xFFRRGGBB,
// int(x) is PApplet.parseInt(x), the sketch's functions become public methods of a class that
// extends PApplet, its tabs are inner classes, static mode is setup()), compiled with javac in
// this process, and run: settings(), setup(), then draw() up to <frames> times (a sketch can set
// its own count with a line `// frames: N`). <outDir>/<Name>.out gets what it printed,
// <Name>.exc the exception that stopped it ("Class|message|Tab.pde|line"), if any.
//
// This is a restatement of Processing's rules, written for this test, independent of pde2cpp.
import java.io.*;
import java.lang.reflect.*;
import java.net.*;
import java.nio.charset.StandardCharsets;
import java.nio.file.*;
import java.util.*;
import javax.tools.*;

public class PdeRun {
  static class Tok {
    String text;
    char kind;  // i ident, n number, s string/char, o operator, c comment/space
    Tok(String t, char k) { text = t; kind = k; }
  }

  static List<Tok> lex(String s) {
    List<Tok> out = new ArrayList<>();
    int i = 0, n = s.length();
    while (i < n) {
      char c = s.charAt(i);
      int j = i + 1;
      if (Character.isWhitespace(c)) {
        while (j < n && Character.isWhitespace(s.charAt(j))) j++;
        out.add(new Tok(s.substring(i, j), 'c'));
      } else if (c == '/' && j < n && s.charAt(j) == '/') {
        while (j < n && s.charAt(j) != '\n') j++;
        out.add(new Tok(s.substring(i, j), 'c'));
      } else if (c == '/' && j < n && s.charAt(j) == '*') {
        j = s.indexOf("*/", j + 1) + 2;
        out.add(new Tok(s.substring(i, j), 'c'));
      } else if (c == '"' || c == '\'') {
        while (j < n && s.charAt(j) != c) j += s.charAt(j) == '\\' ? 2 : 1;
        out.add(new Tok(s.substring(i, j + 1), 's'));
        j++;
      } else if (Character.isJavaIdentifierStart(c)) {
        while (j < n && Character.isJavaIdentifierPart(s.charAt(j))) j++;
        out.add(new Tok(s.substring(i, j), 'i'));
      } else if (Character.isDigit(c) || (c == '.' && j < n && Character.isDigit(s.charAt(j)))) {
        while (j < n && (Character.isLetterOrDigit(s.charAt(j)) || s.charAt(j) == '.' || s.charAt(j) == '_' ||
                         ((s.charAt(j) == '-' || s.charAt(j) == '+') && (s.charAt(j - 1) == 'e' || s.charAt(j - 1) == 'E') && !s.startsWith("0x", i))))
          j++;
        out.add(new Tok(s.substring(i, j), 'n'));
      } else if (c == '#' && j + 5 < n && s.substring(j, j + 6).matches("[0-9a-fA-F]{6}")) {
        int k = j + 6;
        if (k + 1 < n && s.substring(k, k + 2).matches("[0-9a-fA-F]{2}")) k += 2;
        String hex = s.substring(j, k).toUpperCase();
        out.add(new Tok(hex.length() == 6 ? "0xFF" + hex : "0x" + hex, 'n'));
        j = k;
      } else {
        out.add(new Tok(String.valueOf(c), 'o'));
      }
      i = j;
    }
    return out;
  }

  static boolean isFloatLiteral(String t) {
    String l = t.toLowerCase();
    if (l.startsWith("0x")) return false;
    if (l.endsWith("f") || l.endsWith("d")) return false;
    return l.contains(".") || l.contains("e");
  }

  // Processing's token rules; `public` before the sketch's own functions (depth 0).
  static String rewrite(List<Tok> toks, boolean sketchLevel) {
    StringBuilder sb = new StringBuilder();
    int depth = 0;
    Tok prev = null, prev2 = null;
    for (int k = 0; k < toks.size(); k++) {
      Tok t = toks.get(k);
      String s = t.text;
      if (t.kind == 'n' && isFloatLiteral(s)) s = s + "f";
      if (t.kind == 'i' && s.equals("color")) {
        Tok next = nextReal(toks, k);
        s = next != null && next.text.equals("(") ? "color" : "int";
      }
      if (t.kind == 'i' && (s.equals("int") || s.equals("float") || s.equals("boolean") || s.equals("char") || s.equals("byte"))) {
        Tok next = nextReal(toks, k);
        if (next != null && next.text.equals("(") && (prev == null || !prev.text.equals(".")))
          s = "PApplet.parse" + Character.toUpperCase(s.charAt(0)) + s.substring(1);
      }
      if (t.kind == 'o' && s.equals("{")) depth++;
      if (t.kind == 'o' && s.equals("}")) depth--;
      // a function of the sketch: "type name (" at depth 0
      if (sketchLevel && depth == 0 && t.kind == 'i' && isMethodStart(toks, k)) sb.append("public ");
      sb.append(s);
      if (t.kind != 'c') { prev2 = prev; prev = t; }
    }
    return sb.toString();
  }

  static Tok nextReal(List<Tok> toks, int k) {
    for (int j = k + 1; j < toks.size(); j++)
      if (toks.get(j).kind != 'c') return toks.get(j);
    return null;
  }
  static Tok prevReal(List<Tok> toks, int k) {
    for (int j = k - 1; j >= 0; j--)
      if (toks.get(j).kind != 'c') return toks.get(j);
    return null;
  }

  // At token k (a type's first token): does "type[ []...] name (" follow, with no modifier before it?
  static boolean isMethodStart(List<Tok> toks, int k) {
    Tok before = prevReal(toks, k);
    if (before != null && !(before.text.equals(";") || before.text.equals("}") || before.text.equals("{"))) return false;
    Set<String> notTypes = new HashSet<>(Arrays.asList("return", "new", "else", "class", "interface", "import", "public", "private", "static", "final"));
    if (notTypes.contains(toks.get(k).text)) return false;
    int j = k + 1;
    List<Tok> real = new ArrayList<>();
    for (; j < toks.size() && real.size() < 8; j++)
      if (toks.get(j).kind != 'c') real.add(toks.get(j));
    int p = 0;
    while (p + 1 < real.size() && real.get(p).text.equals("[") && real.get(p + 1).text.equals("]")) p += 2;
    if (p < real.size() && real.get(p).text.equals("<")) {  // ArrayList<Ball> f(
      int d = 0;
      for (; p < real.size(); p++) {
        if (real.get(p).text.equals("<")) d++;
        if (real.get(p).text.equals(">")) d--;
        if (d == 0) { p++; break; }
      }
    }
    return p + 1 < real.size() && real.get(p).kind == 'i' && real.get(p + 1).text.equals("(");
  }

  static boolean hasFunctions(List<Tok> toks) {
    int depth = 0;
    for (int k = 0; k < toks.size(); k++) {
      Tok t = toks.get(k);
      if (t.text.equals("{")) depth++;
      if (t.text.equals("}")) depth--;
      if (depth == 0 && t.kind == 'i' && isMethodStart(toks, k)) return true;
    }
    return false;
  }

  static String blankLines(String s) { return s.replaceAll("[^\n]", " "); }

  public static void main(String[] args) throws Exception {
    Path outDir = Paths.get(args[0]);
    int defaultFrames = Integer.parseInt(args[1]);
    Files.createDirectories(outDir);
    List<String> names = new ArrayList<>();
    List<JavaFileObject> sources = new ArrayList<>();
    Map<String, int[]> tabStarts = new HashMap<>();
    Map<String, List<String>> tabNames = new HashMap<>();
    Map<String, Integer> frames = new HashMap<>();
    for (int a = 2; a < args.length; a++) {
      Path dir = Paths.get(args[a]);
      String name = dir.getFileName().toString();
      List<Path> tabs = new ArrayList<>();
      tabs.add(dir.resolve(name + ".pde"));
      try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*.pde")) {
        List<Path> others = new ArrayList<>();
        for (Path p : ds) if (!p.getFileName().toString().equals(name + ".pde")) others.add(p);
        Collections.sort(others);
        tabs.addAll(others);
      }
      StringBuilder all = new StringBuilder();
      int[] starts = new int[tabs.size()];
      List<String> tn = new ArrayList<>();
      boolean active = false;
      List<String> texts = new ArrayList<>();
      for (Path p : tabs) {
        String text = new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
        texts.add(text);
        if (hasFunctions(lex(text))) active = true;
        java.util.regex.Matcher m = java.util.regex.Pattern.compile("// frames: (\\d+)").matcher(text);
        if (m.find()) frames.put(name, Integer.parseInt(m.group(1)));
      }
      String cls = "Sk_" + name;
      String header = "import java.util.*; public class " + cls + " extends PApplet { ";
      int line = 1;
      for (int t = 0; t < tabs.size(); t++) {
        String text = texts.get(t).replaceAll("(?m)^\\s*import [^;]*;", "");
        starts[t] = line;
        tn.add(tabs.get(t).getFileName().toString());
        String body = rewrite(lex(text), true);
        if (t == 0 && !active) body = "public void setup() { " + body + "\n noLoop(); }";
        all.append(t == 0 ? header : "").append(body).append("\n");
        line += body.split("\n", -1).length;
      }
      all.append("}\n");
      tabStarts.put(cls, starts);
      tabNames.put(cls, tn);
      names.add(name);
      final String code = all.toString();
      sources.add(new SimpleJavaFileObject(URI.create("string:///" + cls + ".java"), JavaFileObject.Kind.SOURCE) {
        public CharSequence getCharContent(boolean ignore) { return code; }
      });
    }
    JavaCompiler javac = ToolProvider.getSystemJavaCompiler();
    Path classes = outDir.resolve("classes");
    Files.createDirectories(classes);
    List<String> options = Arrays.asList("-d", classes.toString(), "-cp", System.getProperty("java.class.path"), "-nowarn");
    boolean ok = javac.getTask(null, null, null, options, null, sources).call();
    if (!ok) {
      System.err.println("PdeRun: javac rejected a sketch (see above)");
      System.exit(1);
    }
    URLClassLoader loader = new URLClassLoader(new URL[] {classes.toUri().toURL()}, PdeRun.class.getClassLoader());
    PrintStream realOut = System.out;
    for (String name : names) {
      String cls = "Sk_" + name;
      ByteArrayOutputStream buf = new ByteArrayOutputStream();
      PrintStream ps = new PrintStream(buf, true, "UTF-8");
      System.setOut(ps);
      String exc = null;
      try {
        PApplet sk = (PApplet) loader.loadClass(cls).getDeclaredConstructor().newInstance();
        sk.settings();
        sk.setup();
        int n = frames.getOrDefault(name, defaultFrames);
        for (int f = 1; f <= n && sk.looping && !sk.exited; f++) {
          sk.frameCount = f;
          sk.draw();
        }
      } catch (Throwable t) {
        while ((t instanceof InvocationTargetException || t instanceof ExceptionInInitializerError) && t.getCause() != null) t = t.getCause();
        String where = "?|0";
        for (StackTraceElement e : t.getStackTrace()) {
          if (e.getClassName().equals(cls) || e.getClassName().startsWith(cls + "$")) {
            int line = e.getLineNumber();
            int[] starts = tabStarts.get(cls);
            int tab = 0;
            for (int k = 0; k < starts.length; k++) if (line >= starts[k]) tab = k;
            where = tabNames.get(cls).get(tab) + "|" + (line - starts[tab] + 1);
            break;
          }
        }
        exc = t.getClass().getSimpleName() + "|" + (t.getMessage() == null ? "" : t.getMessage()) + "|" + where;
      }
      ps.flush();
      System.setOut(realOut);
      Files.write(outDir.resolve(name + ".out"), buf.toByteArray());
      if (exc != null) Files.write(outDir.resolve(name + ".exc"), (exc + "\n").getBytes(StandardCharsets.UTF_8));
      else Files.deleteIfExists(outDir.resolve(name + ".exc"));
    }
  }
}
