// options.h - the command line every sketch executable understands, and the environment
// variables the runtime reads: both are read here, once, and passed down (nothing below
// runtime/main reads the environment).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace p3d {

struct Options {
  bool help = false;
  bool headless = false;   // --headless: never open a window
  std::string backend;     // --backend window|osmesa|egl (or P3D_BACKEND); "" = default order
  std::string renderer;    // --renderer cpu|gl; "" = the default (surface.h: which renderer runs)
  int samples = 0;         // --samples N (1, 2, 4, 8): overrides smooth() (tests, benchmarks); 0 = the sketch's
  long frames = -1;        // --frames N: draw() N times, then exit (-1: not given)
  bool hasMouse = false;   // --mouse X,Y: the mouse position from the start
  int mouseX = 0, mouseY = 0;
  std::string out;         // --out FILE.png (last frame) or 'dir/f-####.png' (every frame)
  std::string events;      // --events FILE
  bool stats = false;      // --stats: one timing line at exit
  bool counters = false;   // --counters: triangles and draw calls of the last frame
  std::string record;      // --record FILE: write the input received, in --events format
  std::string frameLog;    // --frame-log FILE: one timing line per frame (benchmarks)
  std::vector<std::array<int, 2>> probes;  // --probe X,Y (repeatable): explain those pixels (probe_view.h)

  // --- from the environment (readEnvironment) ---
  bool backendFromEnvironment = false;  // `backend` came from P3D_BACKEND, not the command line
  bool floatTargets = false;    // P3D_FLOAT_TARGETS=1: float colour buffers (tests read PFMs)
  std::string programCacheDir;  // linked GL programs: $P3D_CACHE_DIR, else $XDG_CACHE_HOME/p3d,
                                // else $HOME/.cache/p3d; "" with P3D_PROGRAM_CACHE=0 or none
  std::optional<std::string> font;  // P3D_FONT: the .ttf text() uses instead of the default
};

// Parses argv. On a usage error returns false and sets `error` to a one-line message that
// names the flag.
bool parseOptions(int argc, const char* const* argv, Options& o, std::string& error);

// Reads the environment variables the runtime understands into `o` (after parseOptions: a
// flag beats its variable). False and `error` for a bad value (P3D_BACKEND=x).
bool readEnvironment(Options& o, std::string& error);

std::string usage(const std::string& name);

}  // namespace p3d
