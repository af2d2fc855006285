// gl_renderer.h - the OpenGL 3.3 core renderer behind the Renderer interface.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "../core/renderer.h"
#include "../platform/platform.h"

namespace p3d {

// Loads the GL functions through the platform's getProcAddress (the one loader, glad) and
// checks for GL 3.3; false and `error` when the context cannot be used.
bool loadGl(Platform& platform, std::string& error);

// Opens a GL 3.3 context (and loads its functions with loadGl), falling back between backends
// as the runner decides; returns the platform that holds it, or nullptr with the reason
// (already told to the user).
using OpenContext = std::function<Platform*(std::string& error)>;

// Builds the renderer for a w x h sketch. `samples` is the MSAA request (Processing: 2); the
// driver may round it up (llvmpipe: 4).
// `lazy` (headless): the context is opened only when a frame first needs GL. Frames of
// background() and spheres are drawn on the CPU (cpu_raster.h) with the vertex shader in C++
// (cpu_vertex.h), so a sketch made only of such frames never loads OSMesa (~100 ms of
// start-up). The CPU frames then assume llvmpipe's sample pattern (1 or 4 samples at the
// standard positions), checked when the context opens. A context that cannot be opened then
// ends the sketch (exit 1) with the message `open` gave.
std::unique_ptr<Renderer> createGLRenderer(OpenContext open, bool lazy, int width, int height, int samples,
                                           std::string& error);

}  // namespace p3d
