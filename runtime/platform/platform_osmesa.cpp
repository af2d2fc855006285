// platform_osmesa.cpp - headless backend: an OSMesa GL 3.3 core context (Mesa's llvmpipe).
//
// Implemented features
//  [X] GL 3.3 core context with no display
//  [X] getProcAddress for the GL loader
//  [X] libOSMesa opened at run time: a system without it gets a message, not a loader error
//  [ ] input (headless runs take input from --mouse and --events only)
//  [ ] presentation (the runner reads pixels back and writes PNGs instead)
//
// Mesa removed OSMesa in 25.1; platform_egl.cpp is the other headless backend.
// We draw into our own framebuffer objects; OSMesa's own buffer is only the required
// "default framebuffer" (its rows are bottom-up; we never read it).
#include <GL/osmesa.h>

#include <vector>

#include "dynamic_library.h"
#include "platform.h"

namespace p3d {

namespace {
class OSMesaPlatform final : public Platform {
 public:
  ~OSMesaPlatform() override {
    if (ctx_) destroyContext_(ctx_);
  }
  bool load(std::string& error) {
    return lib_.open("P3D_OSMESA_LIBRARY", {"libOSMesa.so.8", "libOSMesa.so"}, error) &&
           lib_.get(createContextAttribs_, "OSMesaCreateContextAttribs", error) &&
           lib_.get(makeCurrent_, "OSMesaMakeCurrent", error) &&
           lib_.get(destroyContext_, "OSMesaDestroyContext", error) &&
           lib_.get(getProcAddress_, "OSMesaGetProcAddress", error);
  }
  std::string name() const override { return "headless (OSMesa)"; }
  bool open(int w, int h, const std::string&, std::string& error) override {
    // Nothing is drawn into OSMesa's own framebuffer (the renderer draws into framebuffer
    // objects of its own), so it is 1x1 and has no depth or stencil: allocating and
    // faulting in a w x h one would only cost start-up time.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0,
                           OSMESA_STENCIL_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    ctx_ = createContextAttribs_(attribs, nullptr);
    if (!ctx_) {
      error = "OSMesa could not create a GL 3.3 core context";
      return false;
    }
    w_ = w;
    h_ = h;
    buffer_.assign(4, 0);
    if (!makeCurrent_(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      error = "OSMesa could not make the context current";
      return false;
    }
    return true;
  }
  GetProcAddress procAddress() const override {
    gGetProcAddress = getProcAddress_;
    return [](const char* n) -> GLProc { return gGetProcAddress(n); };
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
  using CreateFn = OSMesaContext (*)(const int*, OSMesaContext);
  using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using DestroyFn = void (*)(OSMesaContext);
  using ProcFn = OSMESAproc (*)(const char*);
  static inline ProcFn gGetProcAddress = nullptr;  // the loader takes a plain function

  DynamicLibrary lib_;
  CreateFn createContextAttribs_ = nullptr;
  MakeCurrentFn makeCurrent_ = nullptr;
  DestroyFn destroyContext_ = nullptr;
  ProcFn getProcAddress_ = nullptr;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  int w_ = 0, h_ = 0;
};
}  // namespace

std::unique_ptr<Platform> createOSMesaPlatform(std::string& why) {
  auto p = std::make_unique<OSMesaPlatform>();
  if (!p->load(why)) return nullptr;
  return p;
}

}  // namespace p3d
