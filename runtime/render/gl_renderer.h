// gl_renderer.h - the OpenGL 3.3 core renderer behind the Renderer interface.
#pragma once
#include <memory>
#include <string>

#include "../core/renderer.h"
#include "../platform/platform.h"

namespace p3d {

// Loads GL through the platform's getProcAddress and builds the framebuffers.
// `samples` is the MSAA request (Processing: 2); the driver may round it up (llvmpipe: 4).
std::unique_ptr<Renderer> createGLRenderer(Platform& platform, int width, int height, int samples,
                                           std::string& error);

}  // namespace p3d
