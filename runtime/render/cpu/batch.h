// batch.h - consecutive beginShape()/line()/point() draws collected into one, as P3D does.
//
// PGraphicsOpenGL (FLUSH_WHEN_FULL) collects shapes while the shader and its uniforms stay the
// same, in eye space, and draws the collection as fills, then points, then lines. The order
// decides which of two equal depths shows and how translucent strokes blend, so this renderer
// batches by the same rules as the GL path (render/gl_immediate.cpp): the pixels agree.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "../../core/renderer.h"

namespace p3d::cpu {

class ImmediateBatch {
 public:
  // `draw` receives each finished batch (or a shape with a projective modelview, alone), as a
  // DrawCall with identity matrices over eye-space geometry.
  explicit ImmediateBatch(std::function<void(const DrawCall&)> draw) : draw_(std::move(draw)) {}
  // Adds a shape (the batch before it is drawn first when the shape cannot join).
  void add(const DrawCall& dc, FrameCounters& counters);
  // Draws what is collected. Called before anything else is drawn or read.
  void flush();

 private:
  bool joins(const DrawCall& dc, const std::string& key) const;
  std::function<void(const DrawCall&)> draw_;
  std::shared_ptr<ImmediateGeometry> batch_;
  std::shared_ptr<ImmediateGeometry> spare_;  // the last batch, emptied, memory kept
  DrawCall call_;
  std::string key_;
};

// Which light terms a draw's fill can produce (its shader variant on the GL side): two shapes
// batch only when these agree.
std::string termsKey(const DrawCall& dc);

}  // namespace p3d::cpu
