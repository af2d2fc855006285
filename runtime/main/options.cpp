#include "options.h"

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "../core/events_file.h"

namespace p3d {

bool parseOptions(int argc, const char* const* argv, Options& o, std::string& error) {
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    std::string value;
    bool hasValue = false;
    if (size_t eq = a.find('='); a.rfind("--", 0) == 0 && eq != std::string::npos) {
      value = a.substr(eq + 1);
      a = a.substr(0, eq);
      hasValue = true;
    }
    auto need = [&](std::string& dst) {
      if (hasValue) { dst = value; return true; }
      if (i + 1 >= argc) { error = a + " needs a value"; return false; }
      dst = argv[++i];
      return true;
    };
    if (a == "--help" || a == "-h") o.help = true;
    else if (a == "--headless") o.headless = true;
    else if (a == "--stats") o.stats = true;
    else if (a == "--counters") o.counters = true;
    else if (a == "--frames") {
      std::string v;
      if (!need(v)) return false;
      long n;
      if (!parseWholeNumber(v, n) || n < 1 || n > 100000000) {
        error = "--frames needs a whole number from 1 to 100000000, got '" + v + "'";
        return false;
      }
      o.frames = n;
    } else if (a == "--mouse" || a == "--probe") {
      std::string v;
      if (!need(v)) return false;
      const bool mouse = a == "--mouse";
      const long lowest = mouse ? -1000000 : 0;  // the mouse may be outside; a probed pixel may not
      size_t comma = v.find(',');
      long x, y;
      if (comma == std::string::npos || !parseWholeNumber(v.substr(0, comma), x) || !parseWholeNumber(v.substr(comma + 1), y) ||
          x < lowest || x > 1000000 || y < lowest || y > 1000000) {
        error = mouse ? "--mouse needs X,Y (two whole numbers), got '" + v + "'"
                      : "--probe needs X,Y (the pixel: two whole numbers from 0), got '" + v + "'";
        return false;
      }
      if (mouse) o.hasMouse = true, o.mouseX = int(x), o.mouseY = int(y);
      else o.probes.push_back({int(x), int(y)});
    } else if (a == "--backend") {
      if (!need(o.backend)) return false;
      if (o.backend != "window" && o.backend != "osmesa" && o.backend != "egl") {
        error = "--backend must be window, osmesa or egl, got '" + o.backend + "'";
        return false;
      }
    } else if (a == "--renderer") {
      if (!need(o.renderer)) return false;
      if (o.renderer != "cpu" && o.renderer != "gl") {
        error = "--renderer must be cpu or gl, got '" + o.renderer + "'";
        return false;
      }
    } else if (a == "--samples") {
      std::string v;
      if (!need(v)) return false;
      long n;
      if (!parseWholeNumber(v, n) || (n != 1 && n != 2 && n != 4 && n != 8)) {
        error = "--samples needs 1, 2, 4 or 8, got '" + v + "'";
        return false;
      }
      o.samples = int(n);
    } else if (a == "--out") {
      if (!need(o.out)) return false;
      if (o.out.empty()) { error = "--out needs a file name"; return false; }
    } else if (a == "--events") {
      if (!need(o.events)) return false;
      if (o.events.empty()) { error = "--events needs a file name"; return false; }
    } else if (a == "--record") {
      if (!need(o.record)) return false;
      if (o.record.empty()) { error = "--record needs a file name"; return false; }
    } else if (a == "--frame-log") {
      if (!need(o.frameLog)) return false;
      if (o.frameLog.empty()) { error = "--frame-log needs a file name"; return false; }
    } else {
      error = "unknown option '" + std::string(argv[i]) + "'";
      return false;
    }
  }
  return true;
}

bool readEnvironment(Options& o, std::string& error) {
  auto get = [](const char* name) -> const char* { return std::getenv(name); };
  if (const char* b = get("P3D_BACKEND"); o.backend.empty() && b && *b) {
    if (std::strcmp(b, "window") != 0 && std::strcmp(b, "osmesa") != 0 && std::strcmp(b, "egl") != 0) {
      error = std::string("P3D_BACKEND must be window, osmesa or egl, got '") + b + "'";
      return false;
    }
    o.backend = b;
    o.backendFromEnvironment = true;
  }
  const char* floats = get("P3D_FLOAT_TARGETS");
  o.floatTargets = floats && std::strcmp(floats, "1") == 0;
  if (const char* f = get("P3D_FONT")) o.font = f;
  o.programCacheDir.clear();
  const char* off = get("P3D_PROGRAM_CACHE");
  if (!(off && std::strcmp(off, "0") == 0)) {
    if (const char* d = get("P3D_CACHE_DIR"); d && *d) o.programCacheDir = d;
    else if (const char* x = get("XDG_CACHE_HOME"); x && *x) o.programCacheDir = (std::filesystem::path(x) / "p3d").string();
    else if (const char* home = get("HOME"); home && *home)
      o.programCacheDir = (std::filesystem::path(home) / ".cache" / "p3d").string();
  }
  return true;
}

std::string usage(const std::string& name) {
  return "usage: " + name + R"( [options]

Runs the sketch in a window, or headless when there is no display or with --headless.

options:
  --headless         render off-screen; no window (also the fallback without a display)
  --backend B        window, osmesa or egl (default: a window if a display works, else
                     headless; also the environment P3D_BACKEND). osmesa and egl are
                     headless GL: they imply --renderer gl
  --renderer R       cpu or gl. Default: headless, the CPU renderer (no GL library is
                     loaded); in a window, GL when the window's GL is a hardware one, the
                     CPU renderer (shown through a texture) when it is a software one
                     (llvmpipe, softpipe, swrast, SwiftShader, Microsoft Basic Render Driver)
  --samples N        1, 2, 4 or 8 samples a pixel, whatever smooth() asks (for tests and
                     benchmarks; GL may round up: llvmpipe has 1 and 4)
  --frames N         run N frames of draw(), then exit (headless default: 60, or up to
                     the last event of --events)
  --mouse X,Y        the mouse is at X,Y from the start (sketch pixels)
  --out FILE.png     save the last frame; with #### in the name ('dir/f-####.png'),
                     save every frame, #### replaced by frameCount
                     (headless default: <sketch>.png in the current directory);
                     a name ending in .pfm saves floats (with P3D_FLOAT_TARGETS=1:
                     the colours before 8-bit rounding, for tests)
  --events FILE      replay input, one event per line ('#' starts a comment):
                       F mouse X Y | F press [LEFT|RIGHT|CENTER] | F release [...]
                       F key C | F keydown C | F keyup C | F save PATH
                     C is a character or UP DOWN LEFT RIGHT ENTER ESC TAB BACKSPACE
                     DELETE SPACE SHIFT CONTROL ALT. An event at frame F arrives before
                     the draw() in which frameCount == F; save writes after that draw().
  --record FILE      write the input the sketch receives (window or --events), one line
                     per event in the --events format above, with the frame it arrived
                     in: '--headless --events FILE' replays it (millis() differs: headless
                     time is virtual)
  --frame-log FILE   for benchmarks: one line per drawn frame, 'frame=N mouseX=X mouseY=Y
                     start_ns=S end_ns=E' (before draw(), after the frame is shown; system
                     clock, as 'date +%s%N')
  --stats            print 'stats: frames=N startup_ms=S median_ms=M p90_ms=P' at exit,
                     and 'stages: api_ms=A vertex_ms=V raster_ms=R resolve_ms=Q' (medians
                     of the CPU renderer's stages; api is the rest of the frame)
  --counters         print triangles and draw calls of the last frame, and which renderer
                     and backend ran, at exit
  --probe X,Y        print the numbers behind pixel X,Y with each saved frame (the last,
                     or every one with ####): the shape and lights, N L V H R, the angles,
                     each term, the weights, each sample's share, the colour before and
                     after rounding (CPU renderer; repeat the flag for more pixels).
                     In a window F1 shows them at the pointer (F1 never reaches the
                     sketch, and --record does not write it)
  --help             this text

Environment: P3D_BACKEND (as --backend), P3D_FLOAT_TARGETS=1 (float colour buffers),
P3D_FONT (the font text() uses), P3D_PROGRAM_CACHE=0 (no GL program cache; else kept in
P3D_CACHE_DIR, $XDG_CACHE_HOME/p3d or ~/.cache/p3d).
Headless runs are deterministic: millis() advances exactly 1000/frameRate per frame.
In a window, the title shows the frame rate ('sketch — 60.0 fps', twice a second); the
window is not resizable, and if something resizes it the picture is letterboxed and
mouseX/mouseY stay in sketch pixels.
Exit codes: 0 success, 1 runtime failure (no GL context, unwritable output, a sketch
error), 2 bad usage (the message names the flag or the events-file line).
)";
}

}  // namespace p3d
