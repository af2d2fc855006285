// geometry.h - the vertex stage: a draw's vertices transformed, lit and clipped, its triangles
// set in window space and listed in the tiles they touch (frame.h).
//
// Follow one vertex of a sphere (geometry.cpp): toClip() (the vertex shader's transform, in
// llvmpipe's order of float operations, so window positions are GL's to the bit), toWindow()
// and snap(), then litColour() (the lighting, C1) for the vertices some drawn triangle uses;
// per triangle: its facing from the snapped area (P3D's front faces are clockwise on screen),
// clipClass() and clipTriangle() where it crosses the near or far plane or the guard band,
// and bin() into tiles.
#pragma once
#include "facing.h"
#include "frame.h"
#include "workers.h"

namespace p3d::cpu {

class Geometry {
 public:
  void init(int width, int height, const SamplePattern& pattern, Workers& workers);
  // A draw's fill: sphere(), box() (dc.mesh), beginShape() shapes (dc.immediate's colours).
  void fill(const DrawCall& dc, Frame& f);
  // A mesh's outline (dc.strokeMesh) as P3D's GL path draws it: GL_LINES, one pixel wide.
  void meshLines(const DrawCall& dc, Frame& f);
  // beginShape() outlines and line(): quads of strokeWeight pixels (P3D's line shader).
  void strokes(const DrawCall& dc, Frame& f);
  // point(): squares or discs of strokeWeight pixels (P3D's point shader).
  void points(const DrawCall& dc, Frame& f);
  // text(): textured glyph quads, on top.
  void glyphs(const GlyphBatch& b, Frame& f);

 private:
  struct ClipVertex {  // a vertex before the clip (clip.w may be <= 0), with its attributes
    glm::vec4 clip;
    float attr[2 * kMaxAttributes];
  };
  void toWindow(glm::vec4 clip, RasterVertex& v) const;
  uint32_t addVertex(Frame& f, glm::vec4 clip, int attributes, int sides);
  void addTriangle(Frame& f, const uint32_t v[3], uint32_t state, bool cull);
  void clipTriangle(Frame& f, const ClipVertex in[3], uint32_t state, int attributes, bool cull);
  void emit(Frame& f, const ClipVertex* verts, int count, const uint32_t* tris, int ntris, uint32_t state,
            int attributes);
  void bin(Frame& f, size_t firstTriangle);
  void lineQuad(Frame& f, glm::vec4 a, glm::vec4 b, uint32_t state, uint32_t colour);

  int w_ = 0, h_ = 0;
  float halfW_ = 0, halfH_ = 0, guardX_ = 1, guardY_ = 1;
  SamplePattern pattern_;
  Workers* workers_ = nullptr;
  // Scratch, kept between draws.
  FrontFacets facets_;
  std::vector<glm::vec4> clip_;
  std::vector<glm::vec3> eye_;
  std::vector<uint8_t> outcode_, needs_;
  std::vector<uint32_t> ids_;
};

}  // namespace p3d::cpu
