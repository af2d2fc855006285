// gl_renderer.cpp - draws DrawCalls with OpenGL 3.3 core, the way P3D's shaders do.
//
// Frame flow: everything is drawn into our own framebuffer (multisampled when smooth() is
// on), which persists between frames exactly like P3D's back buffer: without background()
// the previous frame stays underneath. At the end of a frame it is resolved into a plain
// RGBA8 framebuffer, which is read back (PNG) and, in a window, copied to the screen.
// Window and headless runs therefore produce the same pixels.
// Frames of background() and spheres are drawn on the CPU instead (cpu_raster.h), and a
// headless renderer opens its context only when a frame first needs GL (gl_renderer.h).
#include "gl_renderer.h"

#include <glad/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include "../core/message.h"
#include "cpu_raster.h"
#include "cpu_vertex.h"
#include "gl_immediate.h"
#include "gl_text.h"
#include "../platform/window_map.h"
#include "shader_cache.h"
#include "sphere_raycast.h"

namespace p3d {

namespace {

struct GpuMesh {
  GLuint vao = 0, vbo = 0, triIbo = 0, lineVao = 0, lineIbo = 0;
  GLsizei triIndices = 0, lineIndices = 0;
  long lastUse = 0;
};

void release(GpuMesh& m) {
  GLuint bufs[] = {m.vbo, m.triIbo, m.lineIbo};
  glDeleteBuffers(3, bufs);
  GLuint vaos[] = {m.vao, m.lineVao};
  glDeleteVertexArrays(2, vaos);
}

// The GL objects that need a current context to exist (and to be destroyed).
struct GlParts {
  ShaderCache shaders;
  GlText text;                 // text() (gl_text.cpp)
  ImmediateDrawer immediate;   // after shaders: destroyed first
  SphereRaycaster fast{SphereRaycaster::modeFromEnvironment()};
};

// llvmpipe's multisampling, assumed by CPU frames drawn before a context exists: at most 4
// samples a pixel (2 and 3 round up to 4), at the standard positions (glGetMultisamplefv).
constexpr int kLlvmpipeMaxSamples = 4;
constexpr float kLlvmpipePositions[8] = {0.375f, 0.125f, 0.875f, 0.375f, 0.125f, 0.625f, 0.625f, 0.875f};

class GLRenderer final : public Renderer {
 public:
  explicit GLRenderer(OpenContext open) : open_(std::move(open)) {}
  ~GLRenderer() override {
    if (!gl_) return;  // no context was ever opened: no GL object exists
    for (auto& [k, m] : meshes_) release(m);
    freeTargets();
    gl_.reset();
  }

  bool init(int w, int h, int samples, bool lazy, std::string& error) {
    w_ = w;
    h_ = h;
    requestedSamples_ = samples;
    // P3D_FLOAT_TARGETS=1 (for tests): float colour buffers, so that read-backs (--out x.pfm)
    // show colours before they are rounded to 8 bits.
    const char* floats = std::getenv("P3D_FLOAT_TARGETS");
    colourFormat_ = floats && std::strcmp(floats, "1") == 0 ? GL_RGBA32F : GL_RGBA8;
    // Frames of spheres on the CPU (cpu_raster.h), their vertices lit in C++ (cpu_vertex.h)
    // unless P3D_VERTEX_PASS=gl (the GL shader's own pass, read back: the reference the C++
    // one is tested against). P3D_FAST unset or =cpu: CPU frames; =0 never (the mesh path),
    // =1 never (the ray caster alone, for its tests). A window shows their picture through
    // a texture.
    const SphereRaycaster::Mode mode = SphereRaycaster::modeFromEnvironment();
    const char* pass = std::getenv("P3D_VERTEX_PASS");
    glVertexPass_ = pass && std::strcmp(pass, "gl") == 0;
    cpuFrames_ = mode == SphereRaycaster::Mode::Auto || mode == SphereRaycaster::Mode::VertexPassOnly;
    if (lazy && cpuFrames_ && !glVertexPass_) {  // no context until a frame needs one
      samples_ = affordableSamples(std::min(samples, kLlvmpipeMaxSamples));
      multisampled_ = samples_ > 1;
      if (multisampled_) samples_ = kLlvmpipeMaxSamples;
      assumedSamples_ = samples_;
      cpu_.init(w_, h_, samples_, kLlvmpipePositions, colourFormat_ == GL_RGBA32F);
      return true;
    }
    return openGl(error);
  }

  static constexpr double kBufferBudgetMiB = 1024;

  // Colour and depth/stencil cost 4 + 4 bytes per sample, the resolve buffer 4 per pixel.
  // Past the budget a huge size() would stall for a minute and then fail (llvmpipe
  // allocates and clears it all), so such sizes draw single-sampled, as after noSmooth().
  int affordableSamples(int samples) const {
    const double colourBytes = colourFormat_ == GL_RGBA32F ? 16.0 : 4.0;
    double mib = double(w_) * h_ * ((colourBytes + 4.0) * samples + colourBytes) / (1 << 20);
    if (samples > 1 && mib > kBufferBudgetMiB) {
      warnOnce("size:samples", sizeCall() + ": " + "multisampling would need at least " + std::to_string(long(mib)) +
                                   " MB of buffers; drawing without it (as noSmooth())");
      return 1;
    }
    return samples;
  }
  std::string sizeCall() const { return "size(" + std::to_string(w_) + ", " + std::to_string(h_) + ")"; }

  // Opens the context (open_) and builds what GL needs; CPU frames drawn before it keep
  // their picture (the next GL frame starts from it).
  bool openGl(std::string& error) {
    platform_ = open_(error);
    if (!platform_) return false;
    gl_ = std::make_unique<GlParts>();
    int samples = requestedSamples_;
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    if (samples > maxSamples) samples = maxSamples;
    samples = affordableSamples(samples);
    const std::string call = sizeCall();
    if (!makeTargets(samples)) {
      freeTargets();
      if (samples == 1 || !makeTargets(1)) {
        error = call + ": could not create a " + std::to_string(w_) + "x" + std::to_string(h_) +
                " framebuffer (out of memory, or larger than this OpenGL allows)";
        return false;
      }
      warnOnce("size:samples", call + ": could not create " + std::to_string(samples) +
                                   "x multisampled buffers; drawing without multisampling");
    }
    gl_->shaders.setFloatTargets(colourFormat_ == GL_RGBA32F);
    if (!gl_->shaders.init(error, platform_->name())) return false;
    gl_->immediate.init(gl_->shaders, counters, w_, h_);
    SphereRaycaster& fast = gl_->fast;
    fast.init(w_, h_, samples_);  // with the draw framebuffer bound (it reads the sample positions)
    if (assumedSamples_) {
      // CPU frames were drawn before the context existed, with llvmpipe's pattern assumed:
      // where this GL differs they stop (the next GL frame starts from their picture).
      const bool same = samples_ == assumedSamples_ &&
                        (samples_ == 1 || std::equal(kLlvmpipePositions, kLlvmpipePositions + 8, fast.samplePositions()));
      if (!same) cpuFrames_ = false;
    } else {
      cpuFrames_ = cpuFrames_ && (samples_ == 1 || samples_ == 4);  // the sample counts CpuRaster knows
      if (cpuFrames_) cpu_.init(w_, h_, samples_, fast.samplePositions(), colourFormat_ == GL_RGBA32F);
    }
    return true;
  }

  // A frame needs GL: open the context now if it is not open yet. Failing here ends the
  // sketch: open_ has said why.
  void needGl() {
    if (gl_) return;  // (made only once open_ gave a context)
    std::string error;
    if (!openGl(error)) {
      if (!error.empty()) notice(error);  // the context opened, but its buffers could not be made
      std::fflush(nullptr);
      std::_Exit(1);
    }
  }

  // The draw target (multisampled when samples > 1) and the single-sample resolve target.
  bool makeTargets(int samples) {
    const int w = w_, h = h_;
    while (glGetError() != GL_NO_ERROR) {
    }
    multisampled_ = samples > 1;
    glGenRenderbuffers(1, &resolveColor_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveColor_);
    glRenderbufferStorage(GL_RENDERBUFFER, colourFormat_, w, h);
    glGenFramebuffers(1, &resolveFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor_);

    if (multisampled_) {
      glGenRenderbuffers(1, &drawColor_);
      glBindRenderbuffer(GL_RENDERBUFFER, drawColor_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, colourFormat_, w, h);
      glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples_);
      glGenFramebuffers(1, &drawFbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColor_);
    } else {
      samples_ = 1;
      drawFbo_ = resolveFbo_;  // draw straight into the single-sample buffer
    }
    glGenRenderbuffers(1, &drawDepth_);
    glBindRenderbuffer(GL_RENDERBUFFER, drawDepth_);
    if (multisampled_) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, drawDepth_);
    bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    return complete && glGetError() == GL_NO_ERROR;
  }

  void freeTargets() {
    GLuint fbos[] = {drawFbo_ == resolveFbo_ ? 0u : drawFbo_, resolveFbo_};
    glDeleteFramebuffers(2, fbos);
    GLuint rbs[] = {drawColor_, drawDepth_, resolveColor_};
    glDeleteRenderbuffers(3, rbs);
    glDeleteFramebuffers(1, &cpuFbo_);
    glDeleteTextures(1, &cpuTexture_);
    cpuFbo_ = cpuTexture_ = 0;
    glDeleteFramebuffers(1, &pixelsFbo_);
    glDeleteTextures(1, &pixelsTexture_);
    pixelsFbo_ = pixelsTexture_ = 0;
    drawFbo_ = resolveFbo_ = drawColor_ = drawDepth_ = resolveColor_ = 0;
  }

  void beginFrame(bool clearColor, glm::vec4 color) override {
    if (cpuFrames_) {  // recorded: drawn on the CPU while the frame allows
      cpuPending_ = true;
      cpuCleared_ = false;
      beginColour_ = color;
      forgetRecording();
      if (clearColor) clear(color);
      return;
    }
    beginGlFrame(clearColor, color);
  }

  void beginGlFrame(bool clearColor, glm::vec4 color) {
    needGl();
    // PGraphicsOpenGL.setGLSettings: depth test LEQUAL, BLEND, front faces clockwise on screen
    // (GL window y is up and P3D flips y in the projection), no culling.
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glViewport(0, 0, w_, h_);
    gl_->text.beginFrame();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE);
    glFrontFace(GL_CW);
    glDisable(GL_CULL_FACE);
    if (multisampled_) glEnable(GL_MULTISAMPLE);
    gl_->immediate.beginFrame();
    gl_->fast.beginFrame();
    if (clearColor) {
      clear(color);
    } else {
      glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
      if (pictureOnCpu_) uploadCpuPicture();  // the last frame was drawn on the CPU
    }
    pictureOnCpu_ = false;
  }

  void clear(glm::vec4 c) override {
    if (cpuPending_) {
      cpuCleared_ = true;
      clearColour_ = c;
      forgetRecording();  // a clear hides everything before it
      cpu_.clear(c);
      return;
    }
    needGl();
    gl_->immediate.flush();
    glClearColor(c.r, c.g, c.b, c.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  void draw(const DrawCall& dc) override {
    if (cpuPending_) {
      if (cpuCleared_ && drawOnCpu(dc)) return;
      switchToGl();
    }
    needGl();
    if (dc.immediate) {  // beginShape(), line(), point(): batched (gl_immediate.cpp)
      gl_->immediate.add(dc);
      return;
    }
    gl_->immediate.flush();  // the shapes before this one go first
    const Material& m = dc.material;
    counters.drawCalls++;
    SphereRaycaster& fast = gl_->fast;
    const bool plainDepth = dc.depthTest && dc.depthWrite;  // the ray caster assumes both
    if (plainDepth && fast.enabled() && fast.draw(dc, counters)) return;  // a sphere it can ray-cast exactly
    DepthState depth(dc);
    const GpuMesh& gm = upload(*dc.mesh);
    if (m.hasFill && gm.triIndices > 0) {
      const Program& prog = gl_->shaders.fill(dc);
      glUseProgram(prog.id);
      prog.setCommon(dc);
      if (dc.cullBackFaces) glEnable(GL_CULL_FACE), glCullFace(GL_BACK);
      glBindVertexArray(gm.vao);
      glDrawElements(GL_TRIANGLES, gm.triIndices, GL_UNSIGNED_INT, nullptr);
      if (dc.cullBackFaces) glDisable(GL_CULL_FACE);
      counters.triangles += gm.triIndices / 3;
    }
    if (m.hasStroke && dc.strokeMesh) {
      const GpuMesh& sm = upload(*dc.strokeMesh);
      if (sm.lineIndices > 0) {
        const Program& prog = gl_->shaders.line();
        glUseProgram(prog.id);
        prog.setLine(dc);
        glBindVertexArray(sm.lineVao);
        glDrawElements(GL_LINES, sm.lineIndices, GL_UNSIGNED_INT, nullptr);
      }
    }
  }

  void drawGlyphs(const GlyphBatch& batch) override {
    if (cpuPending_) switchToGl();
    needGl();
    gl_->immediate.flush();  // the shapes before this text go first
    counters.drawCalls++;
    counters.triangles += long(batch.vertices.size() / 15);
    gl_->text.draw(batch);
  }

  bool readPixels(Image& out) override {
    if (cpuPicture()) {
      cpu_.read(out);
      return true;
    }
    needGl();
    out.width = w_;
    out.height = h_;
    out.rgba.resize(size_t(w_) * h_ * 4);
    return readResolved(GL_RGBA, GL_UNSIGNED_BYTE, 4, out.rgba.data());
  }

  // updatePixels(): the picture into a texture of the colour format (rows flipped: GL's count
  // from the bottom), blitted over the draw buffer, which replicates each pixel into its
  // samples (as uploadCpuPicture does).
  bool writePixels(const Image& img) override {
    if (img.width != w_ || img.height != h_ || img.rgba.size() != size_t(w_) * h_ * 4) return false;
    if (cpuPending_) switchToGl();
    needGl();
    gl_->immediate.flush();
    if (!pixelsFbo_) {
      glGenTextures(1, &pixelsTexture_);
      glBindTexture(GL_TEXTURE_2D, pixelsTexture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(colourFormat_), w_, h_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glGenFramebuffers(1, &pixelsFbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, pixelsFbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, pixelsTexture_, 0);
    }
    const size_t row = size_t(w_) * 4;
    std::vector<uint8_t> rows(img.rgba.size());
    for (int y = 0; y < h_; y++) std::memcpy(&rows[size_t(h_ - 1 - y) * row], &img.rgba[size_t(y) * row], row);
    glBindTexture(GL_TEXTURE_2D, pixelsTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w_, h_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, pixelsFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo_);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    pictureOnCpu_ = false;
    return glGetError() == GL_NO_ERROR;
  }

  bool readPixelsFloat(FloatImage& out) override {
    if (cpuPicture()) {
      cpu_.readFloat(out);
      return true;
    }
    needGl();
    out.width = w_;
    out.height = h_;
    out.rgb.resize(size_t(w_) * h_ * 3);
    return readResolved(GL_RGB, GL_FLOAT, 3 * sizeof(float), reinterpret_cast<uint8_t*>(out.rgb.data()));
  }

  void endFrame() override {
    if (cpuPending_) {  // the whole frame was drawn on the CPU (or it drew nothing)
      cpuPending_ = false;
      if (cpuCleared_) pictureOnCpu_ = true;
      if (platform_ && platform_->isWindow()) present(pictureOnCpu_ ? cpuPictureFbo() : (resolve(), resolveFbo_));
      return;
    }
    needGl();
    gl_->immediate.flush();
    if (platform_->isWindow()) {
      resolve();
      present(resolveFbo_);
    } else {
      glFinish();  // llvmpipe renders at flush: finish so a frame's time is its real cost
    }
  }

  // The picture in framebuffer `from` to the window, and swap.
  void present(GLuint from) {
    int fw = 0, fh = 0;
    platform_->framebufferSize(fw, fh);
    // Letterboxed into the window (resized, or high-DPI): window_map.h, which the mouse
    // mapping shares. Black bars; GL's rows count from the bottom.
    Viewport v = fitViewport(w_, h_, fw, fh);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (v.w != fw || v.h != fh) {
      glClearColor(0, 0, 0, 1);
      glClear(GL_COLOR_BUFFER_BIT);
    }
    const int y0 = fh - (v.y + v.h);
    glBlitFramebuffer(0, 0, w_, h_, v.x, y0, v.x + v.w, y0 + v.h, GL_COLOR_BUFFER_BIT,
                      (v.w == w_ && v.h == h_) ? GL_NEAREST : GL_LINEAR);
    platform_->swap();
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  }

  int samples() const override { return samples_; }
  std::string description() const override {
    if (!gl_) return "the CPU alone (no GL context opened: every frame was drawn on the CPU), " + std::to_string(samples_) + "x MSAA";
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(r ? r : "unknown GL") + ", " + std::to_string(samples_) + "x MSAA";
  }

 private:
  // --- frames drawn on the CPU (cpu_raster.h) ---
  // A frame is recorded from beginFrame(). While it is background() and spheres the CPU
  // rasteriser takes (opaque, culled, Gouraud or unlit, apart on screen), they are drawn
  // there and GL draws nothing. The first call it does not take switches the frame to GL:
  // the frame so far is replayed (the clear and the recorded draws, through the GL path),
  // so a frame is always wholly one or the other. The picture then lives on the CPU until a
  // frame draws in GL without clearing first: it is copied into GL's buffer (each pixel's
  // resolved colour into all its samples).
  // On llvmpipe the GL path costs about 1 us per front triangle and a fixed ~0.3 ms a frame
  // (the multisampled buffers' clear and resolve), the ray caster ~60 ns per covered pixel;
  // the CPU path ~50 ns per front facet and ~25 ns per vertex for the C++ vertex pass, on
  // two threads, and was faster in every chapter sketch at every detail (README "Speed"), so
  // Auto takes every frame it can. A frame past this many facets goes to GL all the same:
  // the CPU's buffers grow with it. (kListSkips: GL's own vertex pass only.)
  static constexpr long kCpuTriangleBudget = 2000000;
  static constexpr size_t kListSkips = 4096;

  void forgetRecording() {
    recorded_.clear();
    meshesInFrame_.clear();
    rects_.clear();
    cpuTriangles_ = 0;
  }

  bool cpuPicture() const { return cpuPending_ ? cpuCleared_ || pictureOnCpu_ : pictureOnCpu_; }

  bool drawOnCpu(const DrawCall& dc) {
    const Material& m = dc.material;
    if (dc.immediate || !dc.depthTest || !dc.depthWrite || !dc.mesh || dc.mesh->sphereU < 3 || !dc.cullBackFaces || !m.hasFill || m.hasStroke ||
        !(m.fill.a >= 1.0f) || (dc.lights.enabled && m.shadingMethod != ShadingMethod::Gouraud))
      return false;
    // The replay needs the recorded meshes alive. The sphere cache (core/mesh.h) keeps the
    // kMeshCacheSize most recently used and builds a new detail before draw() sees it: with
    // at most kMeshCacheSize - 1 of the frame's own in it, what it dropped for the newcomer
    // was none of them. So a frame holds that many different meshes at most.
    const bool newMesh = std::find(meshesInFrame_.begin(), meshesInFrame_.end(), dc.mesh) == meshesInFrame_.end();
    if (newMesh && meshesInFrame_.size() + 1 >= kMeshCacheSize) return false;
    const long front = dc.mesh->triangleCount() / 2;
    if (cpuTriangles_ + front > kCpuTriangleBudget) return false;
    // Only the facets that can face the eye, and their vertices (about half).
    const glm::mat4 toObject = glm::inverse(dc.modelview);
    const bool ortho = dc.projection[2][3] == 0.0f;
    const FrontFacets::Selection& facing =
        front_.select(*dc.mesh, glm::vec3(toObject * (ortho ? glm::vec4(0, 0, 1, 0) : glm::vec4(0, 0, 0, 1))), ortho);
    // The vertex pass over just those vertices (cpu_vertex.h). GL's own pass (the reference,
    // P3D_VERTEX_PASS=gl) over all of them unless the list skips more than ~4000: on
    // llvmpipe a draw of listed vertices costs ~0.13 ms more than one of a range (and ~30 ns
    // a vertex either way).
    const bool listed = !glVertexPass_ || size_t(dc.mesh->vertexCount()) > facing.vertices.size() + kListSkips;
    PixelRect rect;
    if (glVertexPass_) {
      if (!gl_->fast.vertexPass(dc, pass_, listed ? &facing.vertices : nullptr)) return false;
    } else {
      if (!cpuVertexPassTakes(dc)) return false;
      cpuVertexPass(dc, w_, h_, &facing.vertices, pass_, [this](size_t n, const auto& body) { cpu_.forRanges(n, body); });
    }
    if (!pass_.empty() && !cpu_.bounds(pass_, rect)) return false;
    for (const PixelRect& r : rects_)
      if (r.overlaps(rect)) return false;  // spheres apart on screen: no depth test needed
    cpu_.drawConvex(pass_, listed ? facing.triangles : facing.meshTriangles, rect);
    rects_.push_back(rect);
    recorded_.push_back(dc);
    if (newMesh) meshesInFrame_.push_back(dc.mesh);
    cpuTriangles_ += front;
    counters.drawCalls++;
    counters.cpuSpheres++;
    return true;
  }

  // The frame so far through GL: what the CPU drew is drawn again there.
  void switchToGl() {
    cpuPending_ = false;
    counters = {};
    if (cpuCleared_) pictureOnCpu_ = false;  // the clear replaces the last picture anyway
    beginGlFrame(false, beginColour_);  // (a later clear covers the colour)
    if (cpuCleared_) clear(clearColour_);
    std::vector<DrawCall> replay;
    replay.swap(recorded_);
    for (const DrawCall& dc : replay) draw(dc);
  }

  // The CPU's picture in a single-sample framebuffer of its own (a texture), for the window
  // or for a GL frame drawn over it.
  GLuint cpuPictureFbo() {
    const bool f = colourFormat_ == GL_RGBA32F;
    if (!cpuFbo_) {
      glGenTextures(1, &cpuTexture_);
      glBindTexture(GL_TEXTURE_2D, cpuTexture_);
      glTexImage2D(GL_TEXTURE_2D, 0, GLint(colourFormat_), w_, h_, 0, GL_RGBA, f ? GL_FLOAT : GL_UNSIGNED_BYTE, nullptr);
      glGenFramebuffers(1, &cpuFbo_);
      glBindFramebuffer(GL_FRAMEBUFFER, cpuFbo_);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, cpuTexture_, 0);
      glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    }
    glBindTexture(GL_TEXTURE_2D, cpuTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w_, h_, GL_RGBA, f ? GL_FLOAT : GL_UNSIGNED_BYTE,
                    f ? static_cast<const void*>(cpu_.glRowsFloat()) : static_cast<const void*>(cpu_.glRows8()));
    return cpuFbo_;
  }

  // The CPU's picture into GL's draw buffer: a single-sample blit into a multisampled
  // buffer replicates each pixel into its samples.
  void uploadCpuPicture() {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, cpuPictureFbo());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo_);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  }

  GLuint cpuFbo_ = 0, cpuTexture_ = 0;
  GLuint pixelsFbo_ = 0, pixelsTexture_ = 0;  // updatePixels()'s picture (writePixels)
  bool cpuFrames_ = false;     // P3D_FAST lets it
  bool cpuPending_ = false;    // this frame is recorded, and drawn on the CPU so far
  bool cpuCleared_ = false;    // ... and has cleared (the CPU draws only on a cleared picture)
  bool pictureOnCpu_ = false;  // the current picture is the CPU's (GL's buffers are stale)
  glm::vec4 beginColour_{0}, clearColour_{0};
  std::vector<DrawCall> recorded_;  // the draws since the clear (for the switch to GL)
  std::vector<const Mesh*> meshesInFrame_;  // their meshes, each once
  std::vector<PixelRect> rects_;    // their pixels
  long cpuTriangles_ = 0;
  FrontFacets front_;
  std::vector<PassVertex> pass_;
  CpuRaster cpu_;

  // The resolved picture into `dst`, rows top-down, `pixelBytes` per pixel.
  bool readResolved(GLenum format, GLenum type, size_t pixelBytes, uint8_t* dst) {
    gl_->immediate.flush();
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
    const size_t row = size_t(w_) * pixelBytes;
    std::vector<uint8_t> rows(row * size_t(h_));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w_, h_, format, type, rows.data());
    for (int y = 0; y < h_; y++)  // GL rows are bottom-up; images are top-down
      std::memcpy(dst + size_t(y) * row, &rows[size_t(h_ - 1 - y) * row], row);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    return glGetError() == GL_NO_ERROR;
  }

  void resolve() {
    if (!multisampled_) return;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glBlitFramebuffer(0, 0, w_, h_, 0, 0, w_, h_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  }

  // Meshes go to the GPU once and stay there (keyed by kind and detail) while they are among
  // the kMeshCacheSize most recently used; GL keeps a deleted buffer alive for queued draws.
  const GpuMesh& upload(const Mesh& mesh) {
    auto it = meshes_.find(mesh.key);
    if (it != meshes_.end()) {
      it->second.lastUse = ++useClock_;
      return it->second;
    }
    if (meshes_.size() >= kMeshCacheSize) {
      auto oldest = leastRecentlyUsed(meshes_, [](const GpuMesh& g) { return g.lastUse; });
      release(oldest->second);
      meshes_.erase(oldest);
    }
    GpuMesh g;
    g.lastUse = ++useClock_;
    // One buffer: positions, then normals, then (flat-shading copies) centroids.
    const size_t n = mesh.positions.size() * sizeof(float);
    const bool flat = !mesh.centroids.empty();
    glGenVertexArrays(1, &g.vao);
    glBindVertexArray(g.vao);
    glGenBuffers(1, &g.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr((flat ? 3 : 2) * n), nullptr, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(n), mesh.positions.data());
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(n), GLsizeiptr(n), mesh.normals.data());
    if (flat) glBufferSubData(GL_ARRAY_BUFFER, GLintptr(2 * n), GLsizeiptr(n), mesh.centroids.data());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(n));
    if (flat) {
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(2 * n));
    }
    glGenBuffers(1, &g.triIbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.triIbo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.triangles.size() * 4), mesh.triangles.data(), GL_STATIC_DRAW);
    g.triIndices = GLsizei(mesh.triangles.size());

    glGenVertexArrays(1, &g.lineVao);
    glBindVertexArray(g.lineVao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glGenBuffers(1, &g.lineIbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.lineIbo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.lines.size() * 4), mesh.lines.data(), GL_STATIC_DRAW);
    g.lineIndices = GLsizei(mesh.lines.size());
    glBindVertexArray(0);
    return meshes_.emplace(mesh.key, g).first->second;
  }

  OpenContext open_;
  Platform* platform_ = nullptr;  // the context's, once opened
  std::unique_ptr<GlParts> gl_;   // exists once the context does
  int requestedSamples_ = 1;
  int assumedSamples_ = 0;        // CPU frames before the context: the samples assumed (else 0)
  bool glVertexPass_ = false;     // P3D_VERTEX_PASS=gl
  int w_ = 0, h_ = 0;
  GLint samples_ = 1;
  bool multisampled_ = false;
  GLenum colourFormat_ = GL_RGBA8;
  GLuint drawFbo_ = 0, drawColor_ = 0, drawDepth_ = 0, resolveFbo_ = 0, resolveColor_ = 0;
  std::unordered_map<uint64_t, GpuMesh> meshes_;
  long useClock_ = 0;
};

}  // namespace

bool loadGl(Platform& platform, std::string& error) {
  int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(platform.procAddress()));
  if (!version) {
    error = "could not load the OpenGL functions";
    return false;
  }
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33) {
    error = "OpenGL 3.3 is needed, the context has " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
            std::to_string(GLAD_VERSION_MINOR(version));
    return false;
  }
  return true;
}

std::unique_ptr<Renderer> createGLRenderer(OpenContext open, bool lazy, int width, int height, int samples,
                                           std::string& error) {
  auto r = std::make_unique<GLRenderer>(std::move(open));
  if (!r->init(width, height, samples, lazy, error)) return nullptr;
  return r;
}

}  // namespace p3d
