// platform_egl.cpp - headless backend: EGL on Mesa's surfaceless platform, GL 3.3 core.
//
// Implemented features
//  [X] GL 3.3 core context with no display and no window surface
//      (EGL_MESA_platform_surfaceless + EGL_KHR_surfaceless_context); we draw into our own
//      framebuffer objects anyway, so no EGL surface is needed
//  [X] getProcAddress (eglGetProcAddress) for the GL loader
//  [X] libEGL opened at run time: a system without it gets a message, not a loader error
//  [ ] input, presentation (as the OSMesa backend)
//
// This is Mesa's answer to the removal of OSMesa (Mesa 25.1). On Debian 12 it runs llvmpipe,
// the same rasteriser as OSMesa, so both headless backends give the same pixels.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "dynamic_library.h"
#include "platform.h"

namespace p3d {

namespace {
class EglPlatform final : public Platform {
 public:
  ~EglPlatform() override {
    if (display_ != EGL_NO_DISPLAY) {
      if (context_ != EGL_NO_CONTEXT) {
        makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        destroyContext_(display_, context_);
      }
      terminate_(display_);
    }
  }
  bool load(std::string& error) {
    return lib_.open("P3D_EGL_LIBRARY", {"libEGL.so.1", "libEGL.so"}, error) && lib_.get(getProcAddress_, "eglGetProcAddress", error) &&
           lib_.get(initialize_, "eglInitialize", error) && lib_.get(bindAPI_, "eglBindAPI", error) &&
           lib_.get(chooseConfig_, "eglChooseConfig", error) && lib_.get(createContext_, "eglCreateContext", error) &&
           lib_.get(makeCurrent_, "eglMakeCurrent", error) && lib_.get(destroyContext_, "eglDestroyContext", error) &&
           lib_.get(terminate_, "eglTerminate", error) && lib_.get(queryString_, "eglQueryString", error);
  }
  std::string name() const override { return "headless (EGL surfaceless)"; }

  bool open(int w, int h, const std::string&, std::string& error) override {
    w_ = w;
    h_ = h;
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(getProcAddress_("eglGetPlatformDisplayEXT"));
    const char* clientExt = queryString_(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!getPlatformDisplay || !clientExt || std::string(clientExt).find("EGL_MESA_platform_surfaceless") == std::string::npos) {
      error = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)";
      return false;
    }
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !initialize_(display_, &major, &minor)) {
      error = "EGL could not initialise the surfaceless display";
      return false;
    }
    if (!bindAPI_(EGL_OPENGL_API)) {
      error = "EGL has no desktop OpenGL";
      return false;
    }
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!chooseConfig_(display_, configAttribs, &config, 1, &count) || count < 1) config = nullptr;  // no-config is fine
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = createContext_(display_, config, EGL_NO_CONTEXT, contextAttribs);
    if (context_ == EGL_NO_CONTEXT) {
      error = "EGL could not create a GL 3.3 core context";
      return false;
    }
    if (!makeCurrent_(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      error = "EGL could not make the context current without a surface";
      return false;
    }
    return true;
  }
  GetProcAddress procAddress() const override {
    gGetProcAddress = getProcAddress_;
    return [](const char* n) -> GLProc { return reinterpret_cast<GLProc>(gGetProcAddress(n)); };
  }
  bool isWindow() const override { return false; }
  void poll(std::vector<InputEvent>&) override {}
  bool closeRequested() const override { return false; }
  void framebufferSize(int& w, int& h) const override {
    w = w_;
    h = h_;
  }
  void swap() override {}
  void setTitle(const std::string&) override {}

 private:
  using ProcFn = __eglMustCastToProperFunctionPointerType (*)(const char*);
  static inline ProcFn gGetProcAddress = nullptr;

  DynamicLibrary lib_;
  ProcFn getProcAddress_ = nullptr;
  EGLBoolean (*initialize_)(EGLDisplay, EGLint*, EGLint*) = nullptr;
  EGLBoolean (*bindAPI_)(EGLenum) = nullptr;
  EGLBoolean (*chooseConfig_)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*) = nullptr;
  EGLContext (*createContext_)(EGLDisplay, EGLConfig, EGLContext, const EGLint*) = nullptr;
  EGLBoolean (*makeCurrent_)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) = nullptr;
  EGLBoolean (*destroyContext_)(EGLDisplay, EGLContext) = nullptr;
  EGLBoolean (*terminate_)(EGLDisplay) = nullptr;
  const char* (*queryString_)(EGLDisplay, EGLint) = nullptr;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  int w_ = 0, h_ = 0;
};
}  // namespace

std::unique_ptr<Platform> createEglPlatform(std::string& why) {
  auto p = std::make_unique<EglPlatform>();
  if (!p->load(why)) return nullptr;
  return p;
}

}  // namespace p3d
