// options.h - the command line every sketch executable understands.
#pragma once
#include <string>

namespace p3d {

struct Options {
  bool help = false;
  bool headless = false;   // --headless: never open a window
  std::string backend;     // --backend window|osmesa|egl (or P3D_BACKEND); "" = default order
  std::string renderer;    // --renderer cpu|gl; "" = the default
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
};

// Parses argv. On a usage error returns false and sets `error` to a one-line message that
// names the flag.
bool parseOptions(int argc, const char* const* argv, Options& o, std::string& error);

std::string usage(const std::string& name);

}  // namespace p3d
