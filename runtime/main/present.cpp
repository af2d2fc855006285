// present.cpp - see present.h.
#include "present.h"

#include <glad/gl.h>

#include "../platform/window_map.h"

namespace p3d {

Presenter::~Presenter() {
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (texture_) glDeleteTextures(1, &texture_);
}

void Presenter::present(const FrameView& view, Platform& window) {
  GLuint from = view.framebuffer;
  bool flip = false;  // GL's rows count from the bottom; a top-first picture is blitted upside down
  if (!from && view.rgba) {
    if (!texture_ || width_ != view.width || height_ != view.height) {
      if (!texture_) glGenTextures(1, &texture_);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, view.width, view.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      if (!framebuffer_) glGenFramebuffers(1, &framebuffer_);
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
      width_ = view.width;
      height_ = view.height;
    }
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, view.width, view.height, GL_RGBA, GL_UNSIGNED_BYTE, view.rgba);
    from = framebuffer_;
    flip = view.topRowFirst;
  }
  int fw = 0, fh = 0;
  window.framebufferSize(fw, fh);
  const Viewport v = fitViewport(view.width, view.height, fw, fh);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (v.w != fw || v.h != fh) {  // black bars
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (from) {
    const int y0 = fh - (v.y + v.h);  // window_map.h counts from the top
    glBlitFramebuffer(0, flip ? view.height : 0, view.width, flip ? 0 : view.height, v.x, y0, v.x + v.w, y0 + v.h,
                      GL_COLOR_BUFFER_BIT, (v.w == view.width && v.h == view.height) ? GL_NEAREST : GL_LINEAR);
  }
  window.swap();
}

}  // namespace p3d
