// gl_renderer.h - the OpenGL 3.3 core renderer behind the Renderer interface: the reference
// the tests hold the CPU renderer to (on Debian 12's llvmpipe), and the renderer of a window
// whose GL is a hardware one.
#pragma once
#include <memory>
#include <string>

#include "../core/renderer.h"
#include "../platform/platform.h"

namespace p3d {

// Loads the GL functions through the platform's getProcAddress (the one loader, glad) and
// checks for GL 3.3; false and `error` when the context cannot be used.
bool loadGl(Platform& platform, std::string& error);

// Set up by runtime/main from the command line and the environment (read there, once).
struct GlRendererOptions {
  bool floatTargets = false;    // float colour buffers (P3D_FLOAT_TARGETS=1: tests read PFMs)
  std::string programCacheDir;  // linked programs kept here between runs; "" = no cache
  std::string contextName;      // which backend's GL (the cache keeps their programs apart)
};

// Builds the renderer for a w x h sketch in the current context (GL loaded: loadGl).
// `samples` is the MSAA request (Processing: 2); the driver may round it up (llvmpipe: 4).
// The renderer draws and resolves; it never presents: frameView() names its picture.
std::unique_ptr<Renderer> createGLRenderer(int width, int height, int samples, const GlRendererOptions& options,
                                           std::string& error);

}  // namespace p3d
