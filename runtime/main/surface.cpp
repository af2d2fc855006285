// surface.cpp - see surface.h.
#include "surface.h"

#include <glad/gl.h>

#include <cstdio>

#include "../core/message.h"
#include "../render/cpu/cpu_renderer.h"
#include "../render/gl_renderer.h"
#include "software_gl.h"

namespace p3d {

namespace {

// The CPU renderer (runtime/render/cpu, contract C2), with the options it takes.
std::unique_ptr<Renderer> createCpu(int w, int h, int samples, const Options& o, std::string& error) {
  CpuRendererOptions cpu;
  cpu.floatTargets = o.floatTargets;
  return createCpuRenderer(w, h, samples, cpu, error);
}

}  // namespace

Surface::Surface(const Options& options, std::string sketchName) : options_(options), name_(std::move(sketchName)) {}
Surface::~Surface() {
  presenter_.reset();  // its GL objects, while the context exists
  platform_.reset();
}

int Surface::start(std::string& error) {
  const std::string& backend = options_.backend;
  if (options_.headless && backend == "window") {
    error = "--headless and the window backend exclude each other";
    return 2;
  }
  const bool glBackend = backend == "osmesa" || backend == "egl";
  if (options_.renderer == "cpu" && glBackend && !options_.backendFromEnvironment) {
    error = "--renderer cpu draws without GL: --backend " + backend + " (headless GL) has nothing to do";
    return 2;
  }
  if (!backend.empty()) askedBy_ = (options_.backendFromEnvironment ? "P3D_BACKEND=" : "--backend ") + backend;
  headless_ = options_.headless || glBackend;
  // An explicit --renderer cpu beats a P3D_BACKEND naming headless GL.
  headlessKind_ = glBackend && options_.renderer != "cpu" ? backend : "";
  if (!headless_) {
    std::string why;
    platform_ = createWindowPlatform(why);
    if (!platform_ && !askedBy_.empty()) {
      notice(name_ + ": " + askedBy_ + ": cannot open a window: " + why + "; not falling back to another backend");
      return 1;
    }
    if (!platform_) {
      headless_ = true;
      notice(name_ + ": " + why + "; running headless");
    }
  }
  // Headless: the CPU renderer unless GL is asked for (by --renderer gl or by a GL backend).
  if (headless_) cpu_ = options_.renderer != "gl" && headlessKind_.empty();
  return 0;
}

bool Surface::openHeadless() {
  std::string message;
  platform_ = createHeadlessPlatform(headlessKind_, message);
  if (!message.empty()) notice(name_ + ": " + message);
  return platform_ != nullptr;
}

// A GL 3.3 context of w x h: the window's, or a headless one. A context can fail late: the
// library loads but gives no context, or one too old for GL 3.3. Each failure falls back one
// step (window -> headless; OSMesa -> EGL when no backend was asked for), with one notice
// saying why; the last one is an error. A window named explicitly does not fall back. Every failure has been told when this returns
// nullptr (`err` is then empty).
Platform* Surface::openContext(int w, int h, std::string& err) {
  err.clear();
  if (!platform_ && !openHeadless()) return nullptr;
  auto tryOpen = [&]() { return platform_->open(w, h, name_, err) && loadGl(*platform_, err); };
  if (tryOpen()) return platform_.get();
  if (platform_->isWindow() && !askedBy_.empty()) {
    notice(name_ + ": " + askedBy_ + ": " + err + "; not falling back to another backend");
    err.clear();
    return nullptr;
  }
  if (platform_->isWindow()) {
    notice(name_ + ": " + err + "; running headless");
    headless_ = true;
    platform_.reset();
    if (!openHeadless()) return nullptr;
    if (tryOpen()) return platform_.get();
  }
  if (headlessKind_.empty() && platform_->name() == "headless (OSMesa)") {
    std::string why;
    if (auto egl = createEglPlatform(why)) {
      notice(name_ + ": " + err + "; using EGL surfaceless");
      platform_ = std::move(egl);
      if (tryOpen()) return platform_.get();
    }
  }
  notice(name_ + ": " + err);
  err.clear();
  return nullptr;
}

std::unique_ptr<Renderer> Surface::open(int w, int h, int samples) {
  std::string err;
  if (headless_ && cpu_) {  // no GL at all
    auto r = createCpu(w, h, samples, options_, err);
    if (!r) notice(name_ + ": " + err);
    return r;
  }
  Platform* p = openContext(w, h, err);
  if (!p) return nullptr;
  if (p->isWindow()) {
    // The window's GL decides: a software rasteriser draws these scenes slower than the CPU
    // renderer, which then draws and GL only shows its picture.
    const char* gl = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    cpu_ = options_.renderer == "cpu" || (options_.renderer != "gl" && isSoftwareGl(gl ? gl : ""));
    presenter_ = std::make_unique<Presenter>();
    if (cpu_) {
      auto r = createCpu(w, h, samples, options_, err);
      if (!r) notice(name_ + ": " + err);
      return r;
    }
  }
  GlRendererOptions glOptions;
  glOptions.floatTargets = options_.floatTargets;
  glOptions.programCacheDir = options_.programCacheDir;
  glOptions.contextName = p->name();
  auto r = createGLRenderer(w, h, samples, glOptions, err);
  if (!r && !err.empty()) notice(name_ + ": " + err);
  return r;
}

void Surface::present(Renderer& renderer) { present(renderer.frameView()); }

void Surface::present(const FrameView& view) {
  if (!presenter_ || !platform_ || !platform_->isWindow()) return;  // headless: nothing to show
  presenter_->present(view, *platform_);
}

std::string Surface::backendName() const {
  if (platform_) return platform_->name();
  return cpu_ ? "headless (no GL)" : "headless (no GL context opened)";
}

}  // namespace p3d
