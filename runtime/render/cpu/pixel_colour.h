// pixel_colour.h - a pixel's colour from the triangle that shows in it (raster.cpp calls
// colourAt() for four pixels of a row at a time): Gouraud's interpolation, Phong's per-pixel
// lighting, text.
//
// The chapter's smooth shading walks a scanline: along each edge the intensity is interpolated
// to I_L and I_R, then across the span I_P = I_L + (I_R - I_L) t (linear in screen space). A GPU
// computes the same thing per pixel in one step, as barycentric weights of the triangle's three
// vertex values: the weights are planes in screen space (linear in x and y, so the scanline's
// two lerps and the plane agree exactly for a screen-space interpolation). GL interpolates
// perspective-correctly instead: it interpolates value/w and 1/w with those planes and divides,
// which is what the eye sees of a value linear over the triangle in 3D. interpolate() does
// that (setupPlanes() builds the planes); under ortho() w = 1 and it is the chapter's I_P
// exactly. Gouraud shading interpolates the vertex colours (interpolateColour()); Phong shading
// interpolates P and N and lights each pixel (phongShade()).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "phong_pixel.h"
#include "raster.h"
#include "simd.h"

namespace p3d::cpu {

template <class L, int S>
class PixelColour {
  using F4 = typename L::F4;
  using I4 = typename L::I4;

 public:
  // planes: the tile's scratch (TileScratch::planes), where each triangle's planes are kept.
  explicit PixelColour(std::vector<float>& planes) : planes_(planes) {}

  void colourAt(ShadeSetup& ss, int px, int py, int lanesNeeded, F4 rgba[4], I4* keep) {
    if (ss.state->shading == Shading::Interpolated) interpolateColour(ss, px, py, rgba, keep);
    else if (ss.state->shading == Shading::PerPixel) phongShade(ss, px, py, rgba, lanesNeeded);
    else glyphColour(ss, px, py, rgba, lanesNeeded);
  }

  // The perspective-correct planes of the triangle's attributes (see the top of this file),
  // set up as llvmpipe's setup does (its lp_state_setup.c, in float, the same operations in
  // the same order, about the window's origin), so the two interpolate alike: with corners
  // p0, p1, p2 in llvmpipe's order (as drawn for a front face; p1, p0, p2 for a back face),
  // each attribute times 1/w (and 1/w itself) is a plane  a(X, Y) = c + dadx X + dady Y.
  void setupPlanes(ShadeSetup& ss) {
    const int n = ss.state->attributes;
    const RasterVertex* p[3] = {ss.v[0], ss.v[1], ss.v[2]};
    const float* attr[3] = {ss.attr[0], ss.attr[1], ss.attr[2]};
    if (ss.back) {  // ss.v is (0, 2, 1) of the drawn order; llvmpipe's is (1, 0, 2)
      p[0] = ss.v[2], p[1] = ss.v[0], p[2] = ss.v[1];
      attr[0] = ss.attr[2], attr[1] = ss.attr[0], attr[2] = ss.attr[1];
    }
    const float centre = S > 1 ? 0.0f : 0.5f;  // single-sampled: the half pixel is in c
    const float x0c = p[0]->x - centre, y0c = p[0]->y - centre;
    const float dx01 = p[0]->x - p[1]->x, dy01 = p[0]->y - p[1]->y;
    const float dx20 = p[2]->x - p[0]->x, dy20 = p[2]->y - p[0]->y;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    ss.edgeOn = !(std::fabs(ooa) < 3.0e38f);  // no area in the unsnapped positions
    const float dx20o = dx20 * ooa, dy20o = dy20 * ooa, dx01o = dx01 * ooa, dy01o = dy01 * ooa;
    ss.planes = uint32_t(planes_.size());
    planes_.resize(planes_.size() + size_t(4 * (3 * (n + 1) + n)));
    float* out = &planes_[ss.planes];
    auto put = [&](int slot, float v) { std::fill_n(out + 4 * slot, 4, v); };
    for (int a = 0; a <= n; a++) {
      // Attribute a premultiplied by 1/w; the last plane is 1/w itself.
      float v[3];
      for (int i = 0; i < 3; i++) v[i] = a < n ? attr[i][a] * p[i]->invW : p[i]->invW;
      const float da01 = v[0] - v[1], da20 = v[2] - v[0];
      const float dadx = da01 * dy20o - da20 * dy01o;
      const float dady = da20 * dx01o - da01 * dx20o;
      put(3 * a, dadx), put(3 * a + 1, dady), put(3 * a + 2, v[0] - (dadx * x0c + dady * y0c));
    }
    for (int a = 0; a < n; a++) put(3 * (n + 1) + a, (attr[0][a] + attr[1][a] + attr[2][a]) / 3.0f);
    ss.planesReady = true;
  }

  // The attributes at the centres of pixels px .. px+3 of row py, `count` of them from the
  // first (Gouraud: the chapter's I_P, perspective-correct): each plane over the 1/w plane.
  void interpolate(ShadeSetup& ss, int px, int py, int count, F4* out) {
    if (!ss.planesReady) setupPlanes(ss);
    const int n = ss.state->attributes;
    const float* p = &planes_[ss.planes];
    if (ss.edgeOn) {
      for (int a = 0; a < count; a++) out[a] = L::load(p + 4 * (3 * (n + 1) + a));
      return;
    }
    const float centre = S > 1 ? 0.5f : 0.0f;
    const F4 X = L::splat(float(px) + centre) + L::lanes(0, 1, 2, 3), Y = L::splat(float(py) + centre);
    auto plane = [&](int a) { return (L::load(p + 12 * a + 8) + L::load(p + 12 * a) * X) + L::load(p + 12 * a + 4) * Y; };
    const F4 inv = L::splat(1.0f) / plane(n);
    for (int a = 0; a < count; a++) out[a] = plane(a) * inv;
  }

  // Gouraud shading (and unlit fills, flat shading's equal corners, strokes, points): the
  // vertex colours interpolated. A round point's corner (attributes 4, 5) outside the unit
  // disc is discarded, as P3D's point shader does.
  void interpolateColour(ShadeSetup& ss, int px, int py, F4 rgba[4], I4* keep) {
    if (!ss.state->roundPoints) return interpolate(ss, px, py, 4, rgba);
    F4 v[6];
    interpolate(ss, px, py, 6, v);
    for (int ch = 0; ch < 4; ch++) rgba[ch] = v[ch];
    if (keep) *keep = v[4] * v[4] + v[5] * v[5] <= L::splat(1.0f);
  }

  // Phong shading: the eye-space position and normal interpolated, the normal made unit
  // (phongNormal(): the probe's too), the lighting evaluated per pixel (C1).
  void phongShade(ShadeSetup& ss, int px, int py, F4 rgba[4], int lanesNeeded) {
    const DrawState& st = *ss.state;
    F4 v[13];
    interpolate(ss, px, py, st.attributes, v);
    float out[4][4] = {};
    shading::MaterialParams m = st.material;
    for (int j = 0; j < 4; j++) {
      if (!(lanesNeeded >> j & 1)) continue;
      const glm::vec3 P(lane(v[0], j), lane(v[1], j), lane(v[2], j));
      const glm::vec3 N = phongNormal(P, glm::vec3(lane(v[3], j), lane(v[4], j), lane(v[5], j)), ss.back);
      if (st.vertexColours) {
        m.kd = glm::vec4(lane(v[6], j), lane(v[7], j), lane(v[8], j), lane(v[9], j));
        m.ka = glm::vec3(lane(v[10], j), lane(v[11], j), lane(v[12], j));
      }
      const glm::vec3 c = shading::shadePoint(m, st.lights, st.lightCount, st.orthographic, P, N);
      out[0][j] = c.r, out[1][j] = c.g, out[2][j] = c.b, out[3][j] = m.kd.a;
    }
    for (int ch = 0; ch < 4; ch++) rgba[ch] = L::load(out[ch]);
  }

  // text(): the glyph atlas sampled as GL_LINEAR with GL_CLAMP_TO_EDGE (the four texels
  // around the point, weighted by its distance to their centres), times the fill's alpha.
  void glyphColour(ShadeSetup& ss, int px, int py, F4 rgba[4], int lanesNeeded) {
    const DrawState& st = *ss.state;
    F4 uv[2];
    interpolate(ss, px, py, 2, uv);
    const GlyphAtlas& at = *st.atlas;
    float alpha[4] = {};
    for (int j = 0; j < 4; j++) {
      if (!(lanesNeeded >> j & 1)) continue;
      const float s = lane(uv[0], j) * float(at.width) - 0.5f, t = lane(uv[1], j) * float(at.height) - 0.5f;
      const float fs = std::floor(s), ft = std::floor(t);
      if (!std::isfinite(fs) || !std::isfinite(ft)) continue;
      const float a = s - fs, b = t - ft;
      auto texel = [&](float x, float y) {
        const int ix = std::clamp(int(std::clamp(x, -1.0f, 1e6f)), 0, at.width - 1);
        const int iy = std::clamp(int(std::clamp(y, -1.0f, 1e6f)), 0, at.height - 1);
        return float(at.alpha[size_t(iy) * size_t(at.width) + size_t(ix)]) / 255.0f;
      };
      const float top = texel(fs, ft) * (1 - a) + texel(fs + 1, ft) * a;
      const float bottom = texel(fs, ft + 1) * (1 - a) + texel(fs + 1, ft + 1) * a;
      alpha[j] = st.colour.a * (top * (1 - b) + bottom * b);
    }
    for (int ch = 0; ch < 3; ch++) rgba[ch] = L::splat(st.colour[ch]);
    rgba[3] = L::load(alpha);
  }

 private:
  std::vector<float>& planes_;
};

}  // namespace p3d::cpu
