// cpu_raster.h - a frame of lit spheres on a cleared background, rasterised on the CPU.
//
// On llvmpipe every triangle costs about 1 us of CPU (setup, binning, a thread hand-off) and a
// multisampled frame costs its buffers' clear and resolve even where nothing is drawn. A frame
// that is only background() and a few opaque spheres needs none of that: each sample belongs
// to exactly one front facet of one sphere, or shows the background. So the rasteriser's work
// is done here, for just that case, with the rasteriser's own rules:
//  * coverage: vertices snapped to 1/256 pixel, integer edge functions at the framebuffer's
//    sample positions, GL's fill rule (a sample exactly on an edge belongs to a left edge, or a
//    horizontal top edge: the same rule sphere_raycast's rim test uses);
//  * colour: each covered sample takes its facet's colour at the pixel centre, interpolated
//    perspective-correct from the unsnapped window positions (what MSAA without sample shading
//    computes), clamped, and rounded to 8 bits per sample unless the targets are float;
//  * resolve: the average of the pixel's samples, the uncovered ones the background.
// The vertex numbers (lit colour, window position, 1/w) come from the mesh path's vertex
// shader run in C++ (cpu_vertex.h; its window positions are llvmpipe's to the bit), or from
// the shader itself read back (sphere_raycast's transform-feedback pass, P3D_VERTEX_PASS=gl).
// gl_renderer.cpp decides when a frame qualifies (P3D_FAST, README "Speed") and falls back to
// the GL path, replaying the frame, the moment it does not.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "../core/renderer.h"

namespace p3d {

// One vertex as the vertex pass leaves it: its lit colour, then its window position (x, y in
// pixels with y up, as unsnapped floats), window depth and 1/w.
struct PassVertex {
  glm::vec4 colour;
  glm::vec4 window;
};

// A pixel rectangle [x0, x1) x [y0, y1), GL rows (y up).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x0 >= x1 || y0 >= y1; }
  bool overlaps(const PixelRect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// The facets of a closed convex mesh that can face the eye, and the vertices they use: the
// vertex pass and the rasteriser then skip the hidden half. Chosen in object space with a
// margin (a facet within ~15 degrees of edge-on is kept: the rasteriser's own snapped-area
// test decides those), so no facet the rasteriser would draw is left out.
class FrontFacets {
 public:
  struct Selection {
    std::vector<uint32_t> vertices;   // mesh vertex ids, in the order the vertex pass runs them
    std::vector<uint32_t> triangles;  // 3 indices into `vertices` a facet, the mesh's winding
    std::vector<uint32_t> meshTriangles;  // the same facets by mesh vertex id
  };
  // `eye`: the eye in object space, or with `ortho` the direction toward it. Valid until the
  // next call. The last few answers are kept: a still scene asks the same every frame.
  const Selection& select(const Mesh& mesh, glm::vec3 eye, bool ortho);

 private:
  static constexpr size_t kKept = 8;
  struct Planes {  // per facet of a mesh: outward unit normal, and its distance (w)
    uint64_t mesh = 0;
    long lastUse = 0;
    std::vector<glm::vec4> planes;
  };
  struct Answer {
    uint64_t mesh = 0;
    glm::vec3 eye{0};
    bool ortho = false;
    long lastUse = 0;
    Selection selection;
  };
  std::vector<Planes> planes_;
  std::vector<Answer> answers_;
  std::vector<uint32_t> slot_;  // per mesh vertex: its index in `vertices`, or ~0 (scratch)
  long clock_ = 0;
};

class CpuRaster {
 public:
  CpuRaster();
  ~CpuRaster();
  // `positions`: `samples` (x, y) pairs within the pixel, as glGetMultisamplefv reports them
  // (ignored for one sample: the pixel centre). `floatColours`: keep colours unrounded.
  void init(int width, int height, int samples, const float* positions, bool floatColours);
  void clear(glm::vec4 colour);
  // The pixels the mesh can touch (its vertices' bounding box, a pixel wider); false where a
  // vertex is not finite or too far off screen for the fixed-point edge functions.
  bool bounds(const std::vector<PassVertex>& v, PixelRect& out) const;
  // Draws the front facets (clockwise on screen, P3D's front faces) of an opaque convex mesh,
  // 3 indices a triangle. Its samples must be ones no draw since the clear covered (the
  // caller keeps the draws' rectangles apart). Returns the facets drawn.
  long drawConvex(const std::vector<PassVertex>& v, const std::vector<uint32_t>& triangles, const PixelRect& rect);
  // body(begin, end) over [0, n): the second half on the helper thread when there is one
  // and n is large enough to pay for the hand-off.
  void forRanges(size_t n, const std::function<void(size_t, size_t)>& body);
  void read(Image& out) const;
  void readFloat(FloatImage& out) const;
  // The picture in GL's row order (bottom first): RGBA8, or RGBA floats with float colours.
  const uint32_t* glRows8() const { return picture8_.data(); }
  const float* glRowsFloat() const { return pictureF_.data(); }

 private:
  int w_ = 0, h_ = 0, samples_ = 1;
  int sx_[4] = {128}, sy_[4] = {128};  // sample offsets within the pixel, in 1/256 pixel
  bool float_ = false;
  glm::vec4 background_{0};
  // The picture, GL rows (bottom first): RGBA8, or RGBA floats (0..1) with float colours.
  std::vector<uint32_t> picture8_;
  std::vector<float> pictureF_;
  // What differs from a plain fill of background_: the rectangles drawn since the last full
  // fill (a clear to the same colour refills only them).
  std::vector<PixelRect> drawn_;
  bool filled_ = false;
  // Per pixel partly covered by a facet of the current draw: the covered samples' colour sum
  // (in levels, 0..255 a sample) and how many are covered.
  std::vector<float> sum_;
  std::vector<uint8_t> count_;
  std::vector<uint32_t> touched_[2];  // per band: the pixels with samples in sum_
  std::vector<int32_t> snapped_;      // the current draw's vertices in 1/256 pixel: x, y
  class Helper;
  std::unique_ptr<Helper> helper_;  // a second thread (two or more cores)
  void fill(const PixelRect& r);
  // The facets' samples in rows [band0, band1) of `rect`.
  template <int S>
  long drawFacets(const std::vector<PassVertex>& v, const std::vector<uint32_t>& triangles, const PixelRect& rect,
                  int band0, int band1, std::vector<uint32_t>& touched);
  void resolve(std::vector<uint32_t>& touched);
};

}  // namespace p3d
