// cpu_renderer.cpp - see cpu_renderer.h: the frame, its two stages, and the picture.
//
// draw() runs the vertex stage at once (geometry.cpp): the triangles land in the frame, listed
// per 64x64 tile. Nothing is rasterised until the picture is needed (endFrame(), readPixels());
// then both threads take tiles in turn and each tile draws its list in order (raster.cpp), its
// samples in cache from the clear to the resolve.
#include "cpu_renderer.h"

#include <array>
#include <chrono>
#include <cstring>
#include <new>

#include "../../core/message.h"
#include "batch.h"
#include "geometry.h"
#include "probe.h"
#include "raster.h"
#include "simd.h"
#include "workers.h"

namespace p3d {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

constexpr double kBufferBudgetMiB = 1024;    // as the GL renderer's buffers
constexpr size_t kMaxFrameTriangles = 1 << 21;  // then the frame so far is drawn (memory stays bounded)

class CpuRenderer final : public Renderer {
 public:
  CpuRenderer() : batch_([this](const DrawCall& dc) { drawImmediate(dc); }) {}

  bool init(int w, int h, int samples, const CpuRendererOptions& o, std::string& error) {
    w_ = w, h_ = h;
    samples = samples <= 1 ? 1 : samples == 2 ? 2 : samples <= 4 ? 4 : 8;
    // Colour (4 or 16 bytes) and depth (4) a sample, the picture a pixel: the GL renderer's sum.
    const double colourBytes = o.floatTargets ? 16.0 : 4.0;
    const double mib = double(w) * h * ((colourBytes + 4.0) * samples + colourBytes) / (1 << 20);
    const std::string call = "size(" + std::to_string(w) + ", " + std::to_string(h) + ")";
    if (samples > 1 && mib > kBufferBudgetMiB) {
      warnOnce("size:samples", call + ": multisampling would need at least " + std::to_string(long(mib)) +
                                   " MB of buffers; drawing without it (as noSmooth())");
      samples = 1;
    }
    if (!cpu::allocateTargets(targets_, w, h, cpu::standardPattern(samples), o.floatTargets)) {
      // Contract C7: a message, not a bad_alloc (the budget above keeps this to sizes whose
      // single-sampled buffers alone do not fit).
      const double need = double(w) * h * ((colourBytes + 4.0) * samples + colourBytes) / (1 << 20);
      error = call + ": cannot allocate " + std::to_string(long(need)) + " MB for the " + std::to_string(w) + "x" +
              std::to_string(h) + " frame";
      return false;
    }
    frame_.bins.assign(size_t(targets_.tiles()), {});
    scalar_ = o.scalarLanes;
    geometry_.init(w, h, targets_.pattern, workers_);
    return true;
  }

  void beginFrame(bool clearColor, glm::vec4 color) override {
    drawNumber_ = 0;
    if (clearColor) clear(color);
    else command({cpu::Command::ClearDepth, glm::vec4(0)});
  }

  void clear(glm::vec4 c) override {
    batch_.flush();
    // A clear hides everything before it: those tiles' lists start again.
    for (auto& b : frame_.bins) b.clear();
    command({cpu::Command::ClearAll, c});
    if (probe_)
      for (cpu::ProbePixel& p : probe_->pixels) p.noteClear(c, (1u << targets_.pattern.count) - 1);
  }

  void draw(const DrawCall& dc) override {
    if (dc.immediate) {  // beginShape(), line(), point(): batched as P3D batches them
      // The batching is vertex-stage time too (C5), with any batch it draws (counted once).
      const auto start = Clock::now();
      const double before = counters.vertexMs;
      batch_.add(dc, counters);
      counters.vertexMs = before + msSince(start);
      return;
    }
    batch_.flush();
    counters.drawCalls++;
    drawNumber_++;
    const auto start = Clock::now();
    if (dc.material.hasFill && dc.mesh && !dc.mesh->triangles.empty()) {
      const size_t first = frame_.states.size();
      geometry_.fill(dc, frame_);
      counters.triangles += dc.mesh->triangleCount();
      if (probe_) labelStates(dc, first, "fill");
    }
    if (dc.material.hasStroke && dc.strokeMesh && !dc.strokeMesh->lines.empty()) {
      const size_t first = frame_.states.size();
      geometry_.meshLines(dc, frame_);
      if (probe_) labelStates(dc, first, "stroke");
    }
    counters.vertexMs += msSince(start);
    bounded();
  }

  void drawGlyphs(const GlyphBatch& b) override {
    batch_.flush();
    if (!b.atlas || b.vertices.empty() || b.atlas->alpha.empty()) return;
    // The atlas is read when the tile is drawn: if new glyphs went into it since this frame's
    // last text, the text before them is drawn first (the old texels are unchanged, but a
    // glyph's filtered border could read a neighbour's new ones).
    if (glyphsPending_ && atlasVersion_ != b.atlas->version) flush();
    atlasVersion_ = b.atlas->version;
    glyphsPending_ = true;
    counters.drawCalls++;
    counters.triangles += long(b.vertices.size() / 15);
    const auto start = Clock::now();
    drawNumber_++;
    const size_t first = frame_.states.size();
    geometry_.glyphs(b, frame_);
    if (probe_) labelStates(DrawCall{}, first, "text");
    counters.vertexMs += msSince(start);
    bounded();
  }

  // Contract C7: a picture too large for memory is false, never a throw.
  bool readPixels(Image& out) override {
    flush();
    try {
      out.width = w_, out.height = h_;
      out.rgba.resize(size_t(w_) * size_t(h_) * 4);
    } catch (const std::bad_alloc&) {
      out = Image();
      return false;
    }
    for (int y = 0; y < h_; y++)  // picture rows are GL's (bottom first); images are top-down
      std::memcpy(&out.rgba[size_t(y) * size_t(w_) * 4], &targets_.picture8[size_t(h_ - 1 - y) * size_t(w_)],
                  size_t(w_) * 4);
    return true;
  }

  bool readPixelsFloat(FloatImage& out) override {
    flush();
    try {
      out.width = w_, out.height = h_;
      out.rgb.resize(size_t(w_) * size_t(h_) * 3);
    } catch (const std::bad_alloc&) {
      out = FloatImage();
      return false;
    }
    for (int y = 0; y < h_; y++)
      for (int x = 0; x < w_; x++) {
        const size_t src = size_t(h_ - 1 - y) * size_t(w_) + size_t(x), dst = size_t(y) * size_t(w_) + size_t(x);
        for (int ch = 0; ch < 3; ch++)
          out.rgb[dst * 3 + size_t(ch)] = targets_.floats ? targets_.pictureF[src * 4 + size_t(ch)]
                                                          : float((targets_.picture8[src] >> (8 * ch)) & 255) / 255.0f;
      }
    return true;
  }

  // updatePixels() / set() (contract C4): the picture so far replaced, each pixel into all of
  // its samples, no blending; depth untouched, so later draws are tested against it as before.
  bool writePixels(const Image& img) override {
    if (img.width != w_ || img.height != h_ || img.rgba.size() != size_t(w_) * size_t(h_) * 4) return false;
    flush();  // the draws before it are under it
    cpu::writePicture(targets_, img.rgba.data());
    if (probe_)  // (probe.h) the probed pixels' samples now hold the image's colour
      for (cpu::ProbePixel& p : probe_->pixels) {
        const uint8_t* c = &img.rgba[(size_t(h_ - 1 - p.y) * size_t(w_) + size_t(p.x)) * 4];
        p.noteClear(glm::vec4(c[0], c[1], c[2], c[3]) / 255.0f, (1u << targets_.pattern.count) - 1, "updatePixels()");
      }
    return true;
  }

  void endFrame() override { flush(); }

  // Contract C3: the resolved picture (RGBA8, GL's rows: the bottom one first).
  FrameView frameView() override {
    FrameView v;
    v.width = w_, v.height = h_;
    v.rgba = reinterpret_cast<const uint8_t*>(targets_.picture8.data());
    v.topRowFirst = false;
    return v;
  }

  int samples() const override { return targets_.pattern.count; }
  std::string description() const override {
    return "CPU renderer (" + std::string(scalar_ ? cpu::Scalar::name : cpu::Lanes::name) + ", " + std::to_string(workers_.threads()) +
           " threads), " + std::to_string(targets_.pattern.count) + "x MSAA";
  }

 private:
  void command(const cpu::Command& c) {
    batch_.flush();
    const uint32_t entry = cpu::kCommand | uint32_t(frame_.commands.size());
    frame_.commands.push_back(c);
    for (auto& b : frame_.bins) b.push_back(entry);
  }

  // beginShape() shapes as the batch hands them over: fills, then points, then lines (P3D's
  // flush order).
  void drawImmediate(const DrawCall& dc) {
    const auto start = Clock::now();
    const ImmediateGeometry& g = *dc.immediate;
    drawNumber_++;
    size_t first = frame_.states.size();
    if (dc.material.hasFill && dc.mesh && !dc.mesh->triangles.empty()) geometry_.fill(dc, frame_);
    if (probe_) labelStates(dc, first, "fill"), first = frame_.states.size();
    if (g.pointCount() > 0) geometry_.points(dc, frame_);
    if (probe_) labelStates(dc, first, "point"), first = frame_.states.size();
    if (g.segmentCount() > 0) geometry_.strokes(dc, frame_);
    if (probe_) labelStates(dc, first, "stroke");
    counters.vertexMs += msSince(start);
    bounded();
  }

  void bounded() {
    if (frame_.triangles.size() > kMaxFrameTriangles) flush();
  }

  // Every tile draws its list and resolves; two threads take tiles in turn.
  void flush() {
    batch_.flush();
    if (frame_.empty()) return;
    const auto start = Clock::now();
    double busy[2][2] = {};  // per thread: raster, resolve (ms)
    workers_.forEach(size_t(targets_.tiles()), [&](size_t tile, int thread) {
      const auto t0 = Clock::now();
      cpu::rasterTile(frame_, targets_, int(tile), scratch_[thread], scalar_);
      const auto t1 = Clock::now();
      cpu::resolveTile(targets_, int(tile), scalar_);
      busy[thread][0] += std::chrono::duration<double, std::milli>(t1 - t0).count();
      busy[thread][1] += msSince(t1);
    });
    // The wall time, shared between the two stages as the threads spent it.
    const double wall = msSince(start), raster = busy[0][0] + busy[1][0], resolve = busy[0][1] + busy[1][1];
    const double share = raster + resolve > 0 ? resolve / (raster + resolve) : 0;
    counters.rasterMs += wall * (1 - share);
    counters.resolveMs += wall * share;
    frame_.reset();
    if (probe_) probe_->vertices.clear(), probe_->labels.clear();
    glyphsPending_ = false;
  }

 public:
  // --- the pixel probe (probe.h) ---
  // From now on, what is written into the pixels `at` (sketch coordinates, y down; those
  // outside the picture are left out) is kept. What a pixel holds already is its starting
  // point, as a clear would be. The same pixels again: their records go on.
  void setProbes(const std::vector<std::array<int, 2>>& at) {
    flush();
    std::vector<std::array<int, 2>> inside;
    for (const auto& p : at)
      if (p[0] >= 0 && p[1] >= 0 && p[0] < w_ && p[1] < h_) inside.push_back({p[0], h_ - 1 - p[1]});
    if (inside.empty()) {
      probe_.reset(), frame_.probe = nullptr;
      return;
    }
    if (!probe_) probe_ = std::make_unique<cpu::ProbeCapture>();
    frame_.probe = probe_.get();
    bool same = inside.size() == probe_->pixels.size();
    for (size_t i = 0; same && i < inside.size(); i++)
      same = probe_->pixels[i].x == inside[i][0] && probe_->pixels[i].y == inside[i][1];
    if (same) return;
    probe_->pixels.assign(inside.size(), {});
    for (size_t i = 0; i < inside.size(); i++) {
      cpu::ProbePixel& px = probe_->pixels[i];
      px.x = inside[i][0], px.y = inside[i][1];
      const int tile = (px.y / cpu::kTile) * targets_.tilesX + px.x / cpu::kTile;
      const int lx = px.x % cpu::kTile, ly = px.y % cpu::kTile;
      const size_t idx = size_t(ly) * cpu::kTile + size_t(lx);
      const int block = (ly / cpu::kBlock) * (cpu::kTile / cpu::kBlock) + lx / cpu::kBlock;
      const bool cleared = targets_.blockState[size_t(tile) * cpu::kBlocksPerTile + size_t(block)] &
                           cpu::Targets::kColourCleared;
      for (int s = 0; s < targets_.pattern.count; s++) {
        glm::vec4 c = targets_.clearColour[size_t(tile)];
        if (!cleared && targets_.floats) {
          for (int ch = 0; ch < 4; ch++)
            c[ch] = targets_.colourFAt(tile)[(size_t(s) * 4 + size_t(ch)) * targets_.planeSize() + idx];
        } else if (!cleared) {
          const uint32_t v = targets_.colour8At(tile)[size_t(s) * targets_.planeSize() + idx];
          for (int ch = 0; ch < 4; ch++) c[ch] = float((v >> (8 * ch)) & 255) / 255.0f;
        }
        px.noteClear(c, 1u << s, "before");
      }
    }
  }
  bool probeReports(std::vector<cpu::ProbeReport>& out, bool brief) {
    out.clear();
    if (!probe_) return false;
    flush();
    for (const cpu::ProbePixel& p : probe_->pixels)
      out.push_back(cpu::explainProbe(p, targets_.pattern, targets_.floats, p.x, h_ - 1 - p.y, brief));
    return true;
  }

 private:
  // The probe's names for the frame states [first, end) that one draw call made.
  void labelStates(const DrawCall& dc, size_t first, const char* part) {
    if (frame_.states.size() <= first) return;
    cpu::ProbeLabel l;
    l.part = part;
    l.draw = drawNumber_;
    const Mesh* m = dc.mesh;
    if (std::string(part) == "text") l.shape = "text()";
    else if (dc.immediate) l.shape = "beginShape() shape";
    // Which built mesh, from its cache key (core/mesh.cpp: bit 62 a sphere with U in bits
    // 31..60 and V below, bit 63 the box, bit 61 the flat-shading copy of either).
    else if (m && m->key >> 62 == 1)
      l.shape = "sphere() " + std::to_string((m->key >> 31) & 0x3FFFFFFF) + "x" + std::to_string(m->key & 0x7FFFFFFF);
    else if (m && m->key >> 62 == 2) l.shape = "box()";
    static const char* kinds[] = {"ambientLight", "directionalLight", "pointLight", "spotLight"};
    if (dc.lights.enabled)  // the lights shade::lightParams() keeps, in its order
      for (int i = 0; i < dc.lights.count; i++)
        if (shading::lightFlags(dc.lights.light[size_t(i)], dc.material) != 0)
          l.lights.push_back(std::string(kinds[int(dc.lights.light[size_t(i)].kind)]) + " " + std::to_string(i + 1));
    probe_->labels.resize(frame_.states.size());
    for (size_t i = first; i < frame_.states.size(); i++) probe_->labels[i] = l;
  }

  int w_ = 0, h_ = 0;
  bool scalar_ = false;
  cpu::Workers workers_;
  cpu::Targets targets_;
  cpu::Frame frame_;
  cpu::TileScratch scratch_[2];  // per thread
  cpu::Geometry geometry_;
  cpu::ImmediateBatch batch_;
  uint64_t atlasVersion_ = 0;
  bool glyphsPending_ = false;  // text in the frame not drawn yet
  int drawNumber_ = 0;          // draw calls this frame (the probe's "draw N")
  std::unique_ptr<cpu::ProbeCapture> probe_;
};

}  // namespace

bool setCpuProbes(Renderer& r, const std::vector<std::array<int, 2>>& pixels) {
  auto* cpu = dynamic_cast<CpuRenderer*>(&r);
  if (cpu) cpu->setProbes(pixels);
  return cpu != nullptr;
}

bool cpuProbeReports(Renderer& r, std::vector<cpu::ProbeReport>& out, bool brief) {
  auto* cpu = dynamic_cast<CpuRenderer*>(&r);
  return cpu && cpu->probeReports(out, brief);
}

std::unique_ptr<Renderer> createCpuRenderer(int width, int height, int samples, const CpuRendererOptions& options,
                                            std::string& error) {
  auto r = std::make_unique<CpuRenderer>();
  if (!r->init(width, height, samples, options, error)) return nullptr;
  return r;
}

}  // namespace p3d
