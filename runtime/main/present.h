// present.h - the platform side of a frame: showing the renderer's picture in the window and
// swapping (as sokol keeps sokol_gfx and sokol_app apart, the renderer only draws).
//
// The picture comes from Renderer::frameView() (contract C3): the GL renderer names its
// resolve framebuffer, which is blitted to the window; the CPU renderer hands its resolved
// RGBA8 rows, which are uploaded into a texture of the window's context first. Either way the
// window shows it letterboxed (platform/window_map.h, which the mouse mapping shares).
#pragma once
#include <cstdint>

#include "../core/renderer.h"
#include "../platform/platform.h"

namespace p3d {

class Presenter {
 public:
  ~Presenter();
  // With the window's context current (its GL loaded): shows `view` and swaps.
  void present(const FrameView& view, Platform& window);

 private:
  unsigned texture_ = 0, framebuffer_ = 0;  // the CPU renderer's picture, in the window's GL
  int width_ = 0, height_ = 0;
};

}  // namespace p3d
