// window_map.h - where the sketch's picture goes in a window, and where the mouse is in it.
//
// Three sizes meet in a window:
//   sketch       size(w, h): what the sketch draws, and the units of mouseX / mouseY
//   window       GLFW's window size in screen coordinates (cursor positions use these)
//   framebuffer  the window's pixels; larger than the window on a high-DPI screen (content
//                scale 2: a 400x300 window has an 800x600 framebuffer)
// The picture is shown letterboxed: scaled by the largest factor that fits the framebuffer,
// aspect ratio kept, centred, black bars on the two sides that are left over. (A stretch
// would make spheres look like eggs after a resize.) The mouse is mapped back through the
// same rectangle, so mouseX / mouseY are always sketch pixels; over a bar they fall outside
// 0..width-1 (negative, or past the edge), as a cursor outside a Processing window does.
// Header-only: the window backend, the renderer and the unit tests share it.
#pragma once
#include <cmath>

namespace p3d {

struct Viewport {
  int x = 0, y = 0, w = 0, h = 0;  // in framebuffer pixels, from the top-left corner
};

// The letterboxed rectangle of a sketchW x sketchH picture in an fbW x fbH framebuffer.
// Degenerate sizes (0 or negative) give the whole framebuffer (or an empty one).
inline Viewport fitViewport(int sketchW, int sketchH, int fbW, int fbH) {
  Viewport v;
  if (fbW <= 0 || fbH <= 0) return v;
  v.w = fbW;
  v.h = fbH;
  if (sketchW <= 0 || sketchH <= 0) return v;
  // Compare aspect ratios in integers: sketchW/sketchH > fbW/fbH means bars top and bottom.
  if (long(sketchW) * fbH > long(fbW) * sketchH) {
    v.h = int((long(fbW) * sketchH + sketchW / 2) / sketchW);  // rounded
  } else {
    v.w = int((long(fbH) * sketchW + sketchH / 2) / sketchH);
  }
  if (v.w < 1) v.w = 1;
  if (v.h < 1) v.h = 1;
  v.x = (fbW - v.w) / 2;
  v.y = (fbH - v.h) / 2;
  return v;
}

// A cursor position (window coordinates, as GLFW reports it) to sketch pixels:
//   framebuffer = cursor * fb / window            (the content scale)
//   sketch      = (framebuffer - viewport) * sketch / viewport
// floor(), not truncation, so a cursor just left of the picture is -1, not 0.
inline void windowToSketch(double cx, double cy, int winW, int winH, int fbW, int fbH, int sketchW,
                           int sketchH, int& sx, int& sy) {
  if (winW <= 0 || winH <= 0 || fbW <= 0 || fbH <= 0) {  // minimised: no scale to undo
    sx = int(std::floor(cx));
    sy = int(std::floor(cy));
    return;
  }
  Viewport v = fitViewport(sketchW, sketchH, fbW, fbH);
  double fx = cx * fbW / winW, fy = cy * fbH / winH;
  double x = (fx - v.x) * sketchW / v.w, y = (fy - v.y) * sketchH / v.h;
  // A tiny epsilon: 2x scale of pixel 37 is 74.0, which must map back to exactly 37.
  sx = int(std::floor(x + 1e-9));
  sy = int(std::floor(y + 1e-9));
}

}  // namespace p3d
