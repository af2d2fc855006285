// platform.h - the small interface every backend implements: a GL context to draw into,
// input, presentation. The renderer never includes a window or OSMesa header; it only gets
// this interface and the backend's getProcAddress for the one GL loader (glad).
//
// Backends:
//   platform_glfw.cpp    a window (GLFW): mouse, keys, vsync-free pacing by the runner
//   platform_osmesa.cpp  headless (OSMesa, llvmpipe): no display needed
//   platform_egl.cpp     headless (EGL surfaceless, llvmpipe): for Mesa without OSMesa (25.1+)
// The headless libraries are opened at run time, so a missing one is a message.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "../core/input.h"

namespace p3d {

using GLProc = void (*)();
using GetProcAddress = GLProc (*)(const char*);

class Platform {
 public:
  virtual ~Platform() = default;
  virtual std::string name() const = 0;
  // Creates the GL 3.3 core context (and window) of w x h sketch pixels.
  virtual bool open(int w, int h, const std::string& title, std::string& error) = 0;
  virtual GetProcAddress procAddress() const = 0;
  virtual bool isWindow() const = 0;
  // Appends the input events that arrived since the last call (in sketch pixels).
  virtual void poll(std::vector<InputEvent>& out) = 0;
  virtual bool closeRequested() const = 0;
  // The size of the default framebuffer the frame is shown in (window), in pixels.
  virtual void framebufferSize(int& w, int& h) const = 0;
  virtual void swap() = 0;
  virtual void setTitle(const std::string& title) = 0;
};

// Window backend. Returns nullptr and sets `why` if no display can be used.
std::unique_ptr<Platform> createWindowPlatform(std::string& why);
// Headless backends; nullptr and `why` when the library (or this build) lacks them.
std::unique_ptr<Platform> createOSMesaPlatform(std::string& why);
std::unique_ptr<Platform> createEglPlatform(std::string& why);
// `which` = "osmesa" or "egl", or "" for the default order: OSMesa, then EGL. Returns nullptr
// when none works; `message` then says why, or, after a fallback, names the backend used.
std::unique_ptr<Platform> createHeadlessPlatform(const std::string& which, std::string& message);

}  // namespace p3d
