// gl_text.h - draws text()'s GlyphBatches: the glyph atlas as one texture, unlit, on top.
#pragma once
#include <glad/gl.h>

#include <vector>

#include "../core/renderer.h"

namespace p3d {

class GlText {
 public:
  ~GlText();
  void beginFrame() { next_ = 0; }  // every draw of a frame gets its own vertex buffer
  void draw(const GlyphBatch& batch);  // returns with the GL state as it found it

 private:
  void init();  // builds the program on the first text() drawn
  void uploadAtlas(const GlyphAtlas& atlas);

  GLuint program_ = 0;
  GLint modelview_ = -1, projection_ = -1, color_ = -1, atlasUnit_ = -1;
  GLuint texture_ = 0;
  const GlyphAtlas* atlas_ = nullptr;
  uint64_t atlasVersion_ = 0;
  struct Buffer { GLuint vao = 0, vbo = 0; };
  std::vector<Buffer> buffers_;
  size_t next_ = 0;
};

}  // namespace p3d
