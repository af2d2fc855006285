// rendering.cpp - hint() (Processing's "Rendering"), and what a 2D sketch is told once.
//
// The depth hints become per-draw flags (DrawCall::depthTest / depthWrite, contract C4), so
// every renderer honours them the same way; ENABLE_DEPTH_SORT makes Context hold the shapes and
// sort their triangles back to front (core/depth_sort.h). Like Processing's hints[] they persist
// across frames. Hints that only tune Processing's own OpenGL pipeline change nothing here.
#include <string>

#include "../core/context.h"
#include "../core/message.h"
#include "api_util.h"
#include "processing.h"

using p3d::ctx;

void hint(int which) {
  auto& s = ctx().state;
  switch (which) {
    case DISABLE_DEPTH_TEST: s.depthTest = false; return;
    case ENABLE_DEPTH_TEST: s.depthTest = true; return;
    case DISABLE_DEPTH_MASK: s.depthMask = false; return;
    case ENABLE_DEPTH_MASK: s.depthMask = true; return;
    case ENABLE_DEPTH_SORT:
    case DISABLE_DEPTH_SORT:
      // PGraphicsOpenGL.hint: the shapes so far are drawn first (flushed), then the mode changes.
      if (ctx().frameBegun) ctx().flushSorted();
      s.depthSort = which == ENABLE_DEPTH_SORT;
      return;
    case DISABLE_OPTIMIZED_STROKE: case ENABLE_OPTIMIZED_STROKE:
    case ENABLE_STROKE_PERSPECTIVE: case DISABLE_STROKE_PERSPECTIVE:
    case DISABLE_TEXTURE_MIPMAPS: case ENABLE_TEXTURE_MIPMAPS:
    case ENABLE_STROKE_PURE:
    case ENABLE_BUFFER_READING: case DISABLE_BUFFER_READING:
    case DISABLE_KEY_REPEAT: case ENABLE_KEY_REPEAT:
    case DISABLE_ASYNC_SAVEFRAME: case ENABLE_ASYNC_SAVEFRAME:
      return;  // Processing's pipeline tuning: nothing to change here
    default:
      p3d::warnOnce("hint:unknown", "hint(" + std::to_string(which) + "): not a hint Processing knows; ignored");
  }
}

namespace p3d::api {

void note2DStroke(float weight) {
  if (ctx().state.renderer == P3D || weight < 2) return;
  warnOnce("2d:strokes", "strokeWeight(" + num(weight) + "): the sketch asked for Processing's 2D renderer, "
                         "which joins the corners of thick outlines (strokeJoin) and caps line ends (strokeCap); "
                         "P3D, which draws it here, draws each segment as a band of its own");
}

}  // namespace p3d::api
