// platform_headless.cpp - which headless backend a run gets.
//
// Default order: OSMesa (Debian 12's Mesa has it), then EGL surfaceless (the only one left
// in Mesa 25.1 and later). Both render with llvmpipe here, so the pixels are the same.
#include "platform.h"

namespace p3d {

#ifndef P3D_HAVE_OSMESA
std::unique_ptr<Platform> createOSMesaPlatform(std::string& why) {
  why = "this build has no OSMesa backend (GL/osmesa.h was not found when it was configured)";
  return nullptr;
}
#endif
#ifndef P3D_HAVE_EGL
std::unique_ptr<Platform> createEglPlatform(std::string& why) {
  why = "this build has no EGL backend (EGL/egl.h was not found when it was configured)";
  return nullptr;
}
#endif

std::unique_ptr<Platform> createHeadlessPlatform(const std::string& which, std::string& message) {
  std::string whyOSMesa, whyEgl;
  if (which == "osmesa") {
    auto p = createOSMesaPlatform(whyOSMesa);
    if (!p) message = "the OSMesa backend is not available: " + whyOSMesa;
    return p;
  }
  if (which == "egl") {
    auto p = createEglPlatform(whyEgl);
    if (!p) message = "the EGL backend is not available: " + whyEgl;
    return p;
  }
  if (auto p = createOSMesaPlatform(whyOSMesa)) return p;
  if (auto p = createEglPlatform(whyEgl)) {
    message = "OSMesa is not available (" + whyOSMesa + "); using EGL surfaceless";
    return p;
  }
  message = "headless rendering is unavailable: OSMesa: " + whyOSMesa + "; EGL: " + whyEgl;
  return nullptr;
}

}  // namespace p3d
