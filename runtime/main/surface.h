// surface.h - which backend and which renderer a sketch gets, and showing its frames.
//
// Backend: --backend (or P3D_BACKEND), else a window when a display works, else headless.
// Renderer (--renderer cpu|gl chooses explicitly):
//   headless   the CPU renderer, unless --renderer gl or a headless GL backend is named
//              (--backend osmesa|egl or P3D_BACKEND): then GL, through OSMesa, else EGL
//              surfaceless. A headless CPU run never loads a GL library.
//   window     GL when the window's GL_RENDERER is a hardware one; the CPU renderer, its
//              picture shown through a texture, when it is a software rasteriser
//              (software_gl.h: llvmpipe, softpipe, swrast, SwiftShader, the Microsoft Basic
//              Render Driver of WSL), which draws these scenes slower than the CPU renderer.
// Every fallback (no display, a backend or context that fails) prints one notice naming what
// is used instead. A backend named explicitly is honoured or the run fails (exit 1, one
// message naming the flag or variable): it never falls back to another.
#pragma once
#include <memory>
#include <string>

#include "../core/renderer.h"
#include "../platform/platform.h"
#include "options.h"
#include "present.h"

namespace p3d {

class Surface {
 public:
  Surface(const Options& options, std::string sketchName);
  ~Surface();
  // Before setup(): 0, or the exit code: 2 for a usage conflict (`error` says which), 1 when
  // a backend named explicitly cannot be used (told already). A window that cannot be made
  // falls back to headless with a notice, unless it was named.
  int start(std::string& error);
  bool headless() const { return headless_; }
  // The window (input, title), or the headless GL platform once opened; null otherwise.
  Platform* platform() const { return platform_.get(); }
  // size(): the renderer for a w x h sketch with `samples` MSAA (Context::openSurface);
  // nullptr when none can be made (the reason already told).
  std::unique_ptr<Renderer> open(int w, int h, int samples);
  // End of a frame: in a window, show the renderer's picture and swap.
  void present(Renderer& renderer);
  // Shows `view` (the renderer's picture with the probe's overlay: probe_view.h).
  void present(const FrameView& view);
  // For --counters: "cpu" or "gl", and the backend in words.
  std::string rendererKind() const { return cpu_ ? "cpu" : "gl"; }
  std::string backendName() const;

 private:
  Platform* openContext(int w, int h, std::string& err);
  bool openHeadless();

  const Options& options_;
  std::string name_;
  std::unique_ptr<Platform> platform_;
  bool headless_ = false;
  std::string headlessKind_;  // "osmesa", "egl", or "" (the default order)
  std::string askedBy_;       // "--backend X" or "P3D_BACKEND=X": honoured or the run fails
  bool cpu_ = false;          // the CPU renderer draws
  std::unique_ptr<Presenter> presenter_;
};

}  // namespace p3d
