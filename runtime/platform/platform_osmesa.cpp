// platform_osmesa.cpp - headless backend: an OSMesa GL 3.3 core context (Mesa's llvmpipe).
//
// Implemented features
//  [X] GL 3.3 core context with no display
//  [X] getProcAddress for the GL loader
//  [ ] input (headless runs take input from --mouse and --events only)
//  [ ] presentation (the runner reads pixels back and writes PNGs instead)
//
// We draw into our own framebuffer objects; OSMesa's own buffer is only the required
// "default framebuffer" (its rows are bottom-up; we never read it).
#include <GL/osmesa.h>

#include <vector>

#include "platform.h"

namespace p3d {

namespace {
class OSMesaPlatform final : public Platform {
 public:
  ~OSMesaPlatform() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  std::string name() const override { return "headless (OSMesa)"; }
  bool open(int w, int h, const std::string&, std::string& error) override {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 24,
                           OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) {
      error = "OSMesa could not create a GL 3.3 core context";
      return false;
    }
    w_ = w;
    h_ = h;
    buffer_.assign(size_t(w) * h * 4, 0);
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
      error = "OSMesa could not make the context current";
      return false;
    }
    return true;
  }
  GetProcAddress procAddress() const override {
    return reinterpret_cast<GetProcAddress>(&OSMesaGetProcAddress);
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
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
  int w_ = 0, h_ = 0;
};
}  // namespace

std::unique_ptr<Platform> createHeadlessPlatform() { return std::make_unique<OSMesaPlatform>(); }

}  // namespace p3d
