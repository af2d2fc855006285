// gl_renderer.cpp - draws DrawCalls with OpenGL 3.3 core, the way P3D's shaders do.
//
// Frame flow: everything is drawn into our own framebuffer (multisampled when smooth() is
// on), which persists between frames exactly like P3D's back buffer: without background()
// the previous frame stays underneath. At the end of a frame it is resolved into a plain
// RGBA8 framebuffer, which is read back (PNG) and, in a window, shown by the platform side
// (runtime/main/present.cpp reads it through frameView()). Window and headless runs
// therefore produce the same pixels.
#include "gl_renderer.h"

#include <glad/gl.h>

#include <cstring>
#include <new>
#include <unordered_map>

#include "../core/message.h"
#include "gl_immediate.h"
#include "gl_text.h"
#include "shader_cache.h"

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

class GLRenderer final : public Renderer {
 public:
  explicit GLRenderer(const GlRendererOptions& options) : options_(options) {}
  ~GLRenderer() override {
    for (auto& [k, m] : meshes_) release(m);
    freeTargets();
  }

  bool init(int w, int h, int samples, std::string& error) {
    w_ = w;
    h_ = h;
    // Float colour buffers (P3D_FLOAT_TARGETS=1, for tests): read-backs (--out x.pfm) show
    // colours before they are rounded to 8 bits.
    colourFormat_ = options_.floatTargets ? GL_RGBA32F : GL_RGBA8;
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
    shaders_.setFloatTargets(options_.floatTargets);
    shaders_.init(options_.programCacheDir, options_.contextName);
    immediate_.init(shaders_, counters, w_, h_);
    return true;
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
    glDeleteFramebuffers(1, &pixelsFbo_);
    glDeleteTextures(1, &pixelsTexture_);
    pixelsFbo_ = pixelsTexture_ = 0;
    drawFbo_ = resolveFbo_ = drawColor_ = drawDepth_ = resolveColor_ = 0;
  }

  void beginFrame(bool clearColor, glm::vec4 color) override {
    // PGraphicsOpenGL.setGLSettings: depth test LEQUAL, BLEND, front faces clockwise on screen
    // (GL window y is up and P3D flips y in the projection), no culling.
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glViewport(0, 0, w_, h_);
    text_.beginFrame();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE);
    glFrontFace(GL_CW);
    glDisable(GL_CULL_FACE);
    if (multisampled_) glEnable(GL_MULTISAMPLE);
    immediate_.beginFrame();
    if (clearColor) clear(color);
    else glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  void clear(glm::vec4 c) override {
    immediate_.flush();
    glClearColor(c.r, c.g, c.b, c.a);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  void draw(const DrawCall& dc) override {
    if (dc.immediate) {  // beginShape(), line(), point(): batched (gl_immediate.cpp)
      immediate_.add(dc);
      return;
    }
    immediate_.flush();  // the shapes before this one go first
    const Material& m = dc.material;
    counters.drawCalls++;
    DepthState depth(dc);
    const GpuMesh& gm = upload(*dc.mesh);
    if (m.hasFill && gm.triIndices > 0) {
      const Program& prog = shaders_.fill(dc);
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
        const Program& prog = shaders_.line();
        glUseProgram(prog.id);
        prog.setLine(dc);
        glBindVertexArray(sm.lineVao);
        glDrawElements(GL_LINES, sm.lineIndices, GL_UNSIGNED_INT, nullptr);
      }
    }
  }

  void drawGlyphs(const GlyphBatch& batch) override {
    immediate_.flush();  // the shapes before this text go first
    counters.drawCalls++;
    counters.triangles += long(batch.vertices.size() / 15);
    text_.draw(batch);
  }

  // A picture too large for memory is false (contract C7: read-backs return false, never throw).
  bool readPixels(Image& out) override {
    try {
      out.width = w_;
      out.height = h_;
      out.rgba.resize(size_t(w_) * h_ * 4);
      return readResolved(GL_RGBA, GL_UNSIGNED_BYTE, 4, out.rgba.data());
    } catch (const std::bad_alloc&) {
      out = Image();
      return false;
    }
  }

  // updatePixels(): the picture into a texture of the colour format (rows flipped: GL's count
  // from the bottom), blitted over the draw buffer, which replicates each pixel into its
  // samples.
  bool writePixels(const Image& img) override {
    if (img.width != w_ || img.height != h_ || img.rgba.size() != size_t(w_) * h_ * 4) return false;
    immediate_.flush();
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
    return glGetError() == GL_NO_ERROR;
  }

  bool readPixelsFloat(FloatImage& out) override {
    try {
      out.width = w_;
      out.height = h_;
      out.rgb.resize(size_t(w_) * h_ * 3);
      return readResolved(GL_RGB, GL_FLOAT, 3 * sizeof(float), reinterpret_cast<uint8_t*>(out.rgb.data()));
    } catch (const std::bad_alloc&) {
      out = FloatImage();
      return false;
    }
  }

  // The frame finished, so that a frame's time is its real cost (llvmpipe renders at flush).
  // It is resolved only when it is looked at (frameView(), readPixels()): a headless frame
  // that is not saved skips the resolve. Showing it is the platform side's (frameView()).
  void endFrame() override {
    immediate_.flush();
    glFinish();
  }

  FrameView frameView() override {
    resolve();
    FrameView v;
    v.width = w_;
    v.height = h_;
    v.framebuffer = resolveFbo_;
    return v;
  }

  int samples() const override { return samples_; }
  std::string description() const override {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(r ? r : "unknown GL") + ", " + std::to_string(samples_) + "x MSAA";
  }

 private:
  GLuint pixelsFbo_ = 0, pixelsTexture_ = 0;  // updatePixels()'s picture (writePixels)

  // The resolved picture into `dst`, rows top-down, `pixelBytes` per pixel.
  bool readResolved(GLenum format, GLenum type, size_t pixelBytes, uint8_t* dst) {
    immediate_.flush();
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

  GlRendererOptions options_;
  // The GL objects (a current context exists for the renderer's whole life).
  ShaderCache shaders_;
  GlText text_;                 // text() (gl_text.cpp)
  ImmediateDrawer immediate_;   // after shaders_: destroyed first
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

std::unique_ptr<Renderer> createGLRenderer(int width, int height, int samples, const GlRendererOptions& options,
                                           std::string& error) {
  auto r = std::make_unique<GLRenderer>(options);
  if (!r->init(width, height, samples, error)) return nullptr;
  return r;
}

}  // namespace p3d
