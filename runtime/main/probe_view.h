// probe_view.h - the runner's side of the pixel probe (runtime/render/cpu/probe.h): `--probe
// X,Y` printed after the last frame, and in a window F1, an overlay at the pointer.
//
// F1 belongs to the runtime: consume() takes its key events before the sketch or --record
// sees them. The overlay is drawn into a copy of the picture that is shown; the picture
// itself (save(), --out, loadPixels()) never contains it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../core/input.h"
#include "../core/renderer.h"
#include "options.h"

namespace p3d {

class Font;

class ProbeView {
 public:
  ProbeView(const Options& o, std::string sketch);
  ~ProbeView();
  // After the renderer exists (a w x h picture): sets --probe's pixels (one message if the
  // renderer cannot probe, one for each pixel outside the picture).
  void attach(Renderer& r, int w, int h);
  // True for F1's key events (F1 down toggles the overlay): they go no further.
  bool consume(const InputEvent& e, Renderer* r);
  // Before a frame in a window with the overlay on: the probe follows the pointer.
  void beforeFrame(Renderer& r, int mouseX, int mouseY);
  // The picture to show: the renderer's, or with the overlay on a copy with it drawn in.
  FrameView view(Renderer& r);
  // --probe's pixels explained, for the frame just saved (empty without --probe, or when the
  // renderer cannot probe).
  std::string report(Renderer& r, int frame);

 private:
  void setPixels(Renderer& r);
  bool drawOverlay(Renderer& r, const FrameView& v);
  const Options& opt_;
  std::string sketch_;
  bool attached_ = false, overlay_ = false, said_ = false;
  int mouseX_ = 0, mouseY_ = 0;
  std::vector<uint8_t> picture_;  // the shown copy (rows as the renderer's)
  std::unique_ptr<Font> font_;
};

// Draws `lines` in white on a dark box into rgba (w x h, RGBA8, top row first unless
// bottomUp), near (x, y) (y down), kept inside the picture. For the overlay and its test.
void drawTextBox(uint8_t* rgba, int w, int h, bool bottomUp, int x, int y, const std::vector<std::string>& lines,
                 Font& font, float size);

}  // namespace p3d
