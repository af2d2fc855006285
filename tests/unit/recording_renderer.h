// recording_renderer.h - a Renderer that records DrawCalls instead of drawing (no GL).
// State tests drive the Processing API against it, like sokol's dummy backend.
#pragma once
#include <memory>
#include <vector>

#include "core/context.h"
#include "core/input.h"
#include "core/message.h"
#include "processing.h"

namespace p3d::fake {

class RecordingRenderer : public Renderer {
 public:
  std::vector<DrawCall> draws;
  std::vector<GlyphBatch> glyphs;  // text() calls
  int clears = 0, frames = 0, beginClears = 0;
  void beginFrame(bool clearColor, glm::vec4) override { beginClears += clearColor; }
  void clear(glm::vec4) override { clears++; }
  void draw(const DrawCall& dc) override { draws.push_back(dc); }
  void drawGlyphs(const GlyphBatch& b) override { glyphs.push_back(b); }
  // The picture: what writePixels() last put there (updatePixels()), else 1x1 black as before
  // (a test that reads pixels sets `picture` to the sketch's size first).
  Image picture;
  int pixelWrites = 0;
  bool readPixels(Image& out) override {
    if (picture.width > 0) {
      out = picture;
      return true;
    }
    out.width = out.height = 1;
    out.rgba = {0, 0, 0, 255};
    return true;
  }
  bool writePixels(const Image& img) override {
    picture = img;
    pixelWrites++;
    return true;
  }
  void endFrame() override { frames++; }
  int samples() const override { return 1; }
  std::string description() const override { return "recording"; }
};

// Resets the global sketch and routes drawing to a fresh RecordingRenderer.
inline RecordingRenderer* freshSketch(int w = 400, int h = 300) {
  resetWarnings();
  resetInput();
  ctx().reset();
  RecordingRenderer* rec = nullptr;
  ctx().openSurface = [&rec](int, int, int) {
    auto r = std::make_unique<RecordingRenderer>();
    rec = r.get();
    return std::unique_ptr<Renderer>(std::move(r));
  };
  size(w, h, P3D);
  ctx().beginFrame();
  return rec;
}

}  // namespace p3d::fake
