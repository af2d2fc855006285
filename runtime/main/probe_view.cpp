// probe_view.cpp - see probe_view.h.
#include "probe_view.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "../core/message.h"
#include "../core/text_layout.h"
#include "../render/cpu/cpu_renderer.h"
#include "../render/cpu/probe.h"

namespace p3d {

namespace {

// The window backend hands a key without a java.awt meaning to the runner as key = CODED with
// GLFW's own key code (platform_glfw.cpp's onKey); F1 is GLFW_KEY_F1.
constexpr int kCoded = 0xFFFF;  // Processing's CODED
constexpr int kKeyF1 = 290;     // GLFW_KEY_F1

const char* kCannotProbe =
    "the probe reads the CPU renderer's record of each pixel, and this sketch draws with the GL renderer "
    "(run it with --renderer cpu); no probe";

}  // namespace

ProbeView::ProbeView(const Options& o, std::string sketch) : opt_(o), sketch_(std::move(sketch)) {}
ProbeView::~ProbeView() = default;

void ProbeView::attach(Renderer& r, int w, int h) {
  if (opt_.probes.empty()) return;
  attached_ = setCpuProbes(r, opt_.probes);
  if (!attached_) return notice(sketch_ + ": --probe: " + kCannotProbe);
  for (const auto& p : opt_.probes)
    if (p[0] >= w || p[1] >= h)
      notice(sketch_ + ": --probe " + std::to_string(p[0]) + "," + std::to_string(p[1]) + " is outside the " +
             std::to_string(w) + "x" + std::to_string(h) + " picture; that pixel is not probed");
}

// The pixels the renderer keeps: the pointer's first while the overlay is on, then --probe's.
void ProbeView::setPixels(Renderer& r) {
  std::vector<std::array<int, 2>> at;
  if (overlay_) at.push_back({mouseX_, mouseY_});
  for (const auto& p : opt_.probes) at.push_back(p);
  setCpuProbes(r, at);
}

bool ProbeView::consume(const InputEvent& e, Renderer* r) {
  if ((e.type != EventType::KeyDown && e.type != EventType::KeyUp) || e.key != kCoded || e.keyCode != kKeyF1) return false;
  if (e.type == EventType::KeyDown && r) {
    if (!setCpuProbes(*r, opt_.probes)) {
      if (!said_) notice(sketch_ + ": F1: " + kCannotProbe);
      said_ = true;
      return true;
    }
    overlay_ = !overlay_;
    setPixels(*r);
  }
  return true;
}

void ProbeView::beforeFrame(Renderer& r, int mouseX, int mouseY) {
  if (!overlay_) return;
  mouseX_ = mouseX, mouseY_ = mouseY;
  setPixels(r);
}

FrameView ProbeView::view(Renderer& r) {
  FrameView v = r.frameView();
  if (!overlay_ || !v.rgba || !drawOverlay(r, v)) return v;
  v.rgba = picture_.data();
  return v;
}

bool ProbeView::drawOverlay(Renderer& r, const FrameView& v) {
  std::vector<cpu::ProbeReport> reps;
  if (!cpuProbeReports(r, reps, true) || reps.empty()) return false;
  if (!font_) {
    font_ = std::make_unique<Font>();
    std::string why;
    const std::string path = findDefaultFontPath();
    if (path.empty() || !font_->open(path, why)) {
      warnOnce("probe:font", sketch_ + ": F1: no font for the probe's overlay (install fonts-dejavu-core, or set P3D_FONT); "
                                       "the numbers go to the terminal instead");
      for (const std::string& l : reps[0].lines) notice(l);
      overlay_ = false;
      return false;
    }
  }
  picture_.assign(v.rgba, v.rgba + size_t(v.width) * size_t(v.height) * 4);
  // A cross around the probed pixel (the pixel itself left as drawn), then the numbers.
  for (int d = 2; d <= 5; d++)
    for (const auto& o : {std::array<int, 2>{d, 0}, {-d, 0}, {0, d}, {0, -d}}) {
      const int px = mouseX_ + o[0], py = mouseY_ + o[1];
      if (px < 0 || py < 0 || px >= v.width || py >= v.height) continue;
      uint8_t* p = &picture_[(size_t(v.topRowFirst ? py : v.height - 1 - py) * size_t(v.width) + size_t(px)) * 4];
      p[0] = 255, p[1] = 0, p[2] = 255;
    }
  drawTextBox(picture_.data(), v.width, v.height, !v.topRowFirst, mouseX_ + 12, mouseY_ + 12, reps[0].lines, *font_, 8.0f);
  return true;
}

std::string ProbeView::report(Renderer& r, int frame) {
  if (!attached_) return "";
  std::vector<cpu::ProbeReport> reps;
  if (!cpuProbeReports(r, reps)) return "";
  std::string text;
  for (size_t i = overlay_ ? 1 : 0; i < reps.size(); i++)
    for (size_t j = 0; j < reps[i].lines.size(); j++)
      text += (j ? "  " : "probe frame " + std::to_string(frame) + ": ") + reps[i].lines[j] + "\n";
  return text;
}

void drawTextBox(uint8_t* rgba, int w, int h, bool bottomUp, int x, int y, const std::vector<std::string>& lines,
                 Font& font, float size) {
  TextStyle style;
  style.size = size;
  style.alignX = kAlignLeft, style.alignY = kAlignTop;
  const float leading = font.defaultLeading(size);
  float boxW = 0;
  for (const std::string& l : lines) boxW = std::max(boxW, font.textWidth(l, size));
  const int pad = 4;
  const int bw = int(std::ceil(boxW)) + 2 * pad, bh = int(std::ceil(leading * float(lines.size()))) + 2 * pad;
  // Beside the pointer, moved in where it would leave the picture.
  int x0 = x + bw > w ? std::max(0, x - 24 - bw) : x, y0 = y + bh > h ? std::max(0, h - bh) : y;
  x0 = std::max(0, std::min(x0, w - bw));
  auto at = [&](int px, int py) { return rgba + (size_t(bottomUp ? h - 1 - py : py) * size_t(w) + size_t(px)) * 4; };
  for (int py = y0; py < std::min(h, y0 + bh); py++)  // a dark box, 80 % opaque
    for (int px = x0; px < std::min(w, x0 + bw); px++) {
      uint8_t* p = at(px, py);
      for (int ch = 0; ch < 3; ch++) p[ch] = uint8_t(p[ch] / 5 + 8);
    }
  std::vector<GlyphQuad> quads;
  for (size_t i = 0; i < lines.size(); i++)
    font.layout(lines[i], float(x0 + pad), float(y0 + pad) + leading * float(i), style, quads);
  const GlyphAtlas& atlas = font.atlas();
  for (const GlyphQuad& q : quads)  // each glyph's coverage, nearest texel, white over the box
    for (int py = int(std::floor(q.y0)); py < int(std::ceil(q.y1)); py++)
      for (int px = int(std::floor(q.x0)); px < int(std::ceil(q.x1)); px++) {
        if (px < 0 || py < 0 || px >= w || py >= h || q.x1 <= q.x0 || q.y1 <= q.y0) continue;
        const float u = q.u0 + (q.u1 - q.u0) * ((float(px) + 0.5f - q.x0) / (q.x1 - q.x0));
        const float v = q.v0 + (q.v1 - q.v0) * ((float(py) + 0.5f - q.y0) / (q.y1 - q.y0));
        const int ax = std::clamp(int(u * float(atlas.width)), 0, atlas.width - 1);
        const int ay = std::clamp(int(v * float(atlas.height)), 0, atlas.height - 1);
        const float a = float(atlas.alpha[size_t(ay) * size_t(atlas.width) + size_t(ax)]) / 255.0f;
        uint8_t* p = at(px, py);
        for (int ch = 0; ch < 3; ch++) p[ch] = uint8_t(float(p[ch]) * (1.0f - a) + 255.0f * a + 0.5f);
      }
}

}  // namespace p3d
