// test_cpu_raster.cpp - the CPU rasteriser (runtime/render/cpu_raster.h) on hand-made
// triangles whose answers are worked out by hand: coverage at the 4x sample positions and the
// fill rule on shared edges, the resolve against the background, perspective-correct colour,
// and bad input (NaN colours, positions off the fixed-point range, back faces, no area).
// tests/raycast compares it with llvmpipe's rasteriser on whole spheres.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/mesh.h"
#include "render/cpu_raster.h"

namespace {

using p3d::CpuRaster;
using p3d::PassVertex;
using p3d::PixelRect;

// llvmpipe's 4x positions (what glGetMultisamplefv reports there), within the pixel, y up.
const float kPositions[8] = {0.375f, 0.125f, 0.875f, 0.375f, 0.125f, 0.625f, 0.625f, 0.875f};

PassVertex vert(float x, float y, glm::vec3 colour, float iw = 1.0f) {
  return PassVertex{glm::vec4(colour, 1.0f), glm::vec4(x, y, 0.5f, iw)};
}

// A rectangle as two front (clockwise, y up) triangles, appended to v / t.
void rect(std::vector<PassVertex>& v, std::vector<uint32_t>& t, float x0, float y0, float x1, float y1, glm::vec3 c) {
  const uint32_t b = uint32_t(v.size());
  v.push_back(vert(x0, y0, c));
  v.push_back(vert(x0, y1, c));
  v.push_back(vert(x1, y1, c));
  v.push_back(vert(x1, y0, c));
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) t.push_back(b + i);
}

struct Frame {
  CpuRaster r;
  explicit Frame(bool floats, int samples = 4, int w = 8, int h = 8) {
    r.init(w, h, samples, kPositions, floats);
    r.clear(glm::vec4(0, 0, 0, 1));
  }
  long draw(const std::vector<PassVertex>& v, const std::vector<uint32_t>& t) {
    PixelRect box;
    EXPECT_TRUE(r.bounds(v, box));
    return r.drawConvex(v, t, box);
  }
  // Pixel (x, y) counted in GL rows (y up), as floats.
  glm::vec3 at(int x, int y) const {
    p3d::FloatImage img;
    r.readFloat(img);
    const size_t i = (size_t(img.height - 1 - y) * size_t(img.width) + size_t(x)) * 3;
    return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
  }
  glm::ivec3 at8(int x, int y) const {
    p3d::Image img;
    r.read(img);
    const size_t i = (size_t(img.height - 1 - y) * size_t(img.width) + size_t(x)) * 4;
    return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]};
  }
};

TEST(CpuRaster, AFullyCoveredPixelIsTheFacetColour) {
  Frame f(true);
  std::vector<PassVertex> v;
  std::vector<uint32_t> t;
  rect(v, t, 0, 0, 8, 8, {0.5f, 0.25f, 1.0f});
  EXPECT_EQ(f.draw(v, t), 2);
  EXPECT_EQ(f.at(3, 4), glm::vec3(0.5f, 0.25f, 1.0f));
  Frame g(false);
  g.draw(v, t);
  EXPECT_EQ(g.at8(3, 4), glm::ivec3(128, 64, 255));  // 127.5 and 63.75 to nearest
}

// Two rectangles share the edge x = 1.375, which passes exactly through sample 0 of pixel
// column 1 (x = 1 + 0.375): the sample belongs to the right one, for which it is a left edge
// (GL's fill rule; the left one's is a right edge). Pixel 1: sample x = 1.125 red, 1.375,
// 1.625, 1.875 green: resolved (0.25, 0.75, 0).
TEST(CpuRaster, ASampleOnASharedEdgeBelongsToTheFacetToItsRight) {
  Frame f(true);
  std::vector<PassVertex> v;
  std::vector<uint32_t> t;
  rect(v, t, 0, 0, 1.375f, 8, {1, 0, 0});
  rect(v, t, 1.375f, 0, 8, 8, {0, 1, 0});
  f.draw(v, t);
  EXPECT_EQ(f.at(1, 3), glm::vec3(0.25f, 0.75f, 0.0f));
  EXPECT_EQ(f.at(0, 3), glm::vec3(1, 0, 0));
  EXPECT_EQ(f.at(2, 3), glm::vec3(0, 1, 0));
}

// A horizontal edge y = 2.625 through sample 2 of row 2 (y = 2 + 0.625): it belongs to the
// facet below (a top edge in GL's y-up window: the inside lies under it). Row 2: samples at
// y = 2.125, 2.375, 2.625 below-blue, 2.875 above-red: (0.25, 0, 0.75).
TEST(CpuRaster, ASampleOnAHorizontalEdgeBelongsToTheFacetBelow) {
  Frame f(true);
  std::vector<PassVertex> v;
  std::vector<uint32_t> t;
  rect(v, t, 0, 0, 8, 2.625f, {0, 0, 1});
  rect(v, t, 0, 2.625f, 8, 8, {1, 0, 0});
  f.draw(v, t);
  EXPECT_EQ(f.at(4, 2), glm::vec3(0.25f, 0.0f, 0.75f));
}

// Uncovered samples are the background: a rectangle ending at x = 2.5 leaves pixel 2 with its
// two samples left of it covered (x = 2.125, 2.375): half white over a grey background.
TEST(CpuRaster, TheResolveAveragesCoveredSamplesWithTheBackground) {
  Frame f(true);
  f.r.clear(glm::vec4(0.2f, 0.2f, 0.2f, 1));
  std::vector<PassVertex> v;
  std::vector<uint32_t> t;
  rect(v, t, 0, 0, 2.5f, 8, {1, 1, 1});
  f.draw(v, t);
  EXPECT_FLOAT_EQ(f.at(2, 5).r, (2 * 1.0f + 2 * 0.2f) / 4);
  EXPECT_FLOAT_EQ(f.at(3, 5).g, 0.2f);
  // A clear to the same colour refills what was drawn.
  f.r.clear(glm::vec4(0.2f, 0.2f, 0.2f, 1));
  EXPECT_FLOAT_EQ(f.at(1, 5).b, 0.2f);
  // Single-sampled: the pixel centre decides (x = 2.5 lies on the right edge: not covered).
  Frame one(true, 1);
  one.draw(v, t);
  EXPECT_EQ(one.at(1, 5), glm::vec3(1, 1, 1));
  EXPECT_EQ(one.at(2, 5), glm::vec3(0, 0, 0));
}

// Perspective-correct: colour = sum l_i w_i^-1 c_i / sum l_i w_i^-1 at the pixel centre, with l
// the screen-space barycentrics. Triangle (0,0) (0,8) (8,0), red at the first corner with
// 1/w = 1, green at the others with 1/w = 0.25; pixel (1, 1), centre (1.5, 1.5):
// l = (1 - 1.5/8 - 1.5/8, 1.5/8, 1.5/8) = (0.625, 0.1875, 0.1875); weights (0.625, 0.046875,
// 0.046875) / 0.71875: red 0.869565..., green 0.130434....
TEST(CpuRaster, ColourIsInterpolatedPerspectiveCorrectAtThePixelCentre) {
  Frame f(true);
  std::vector<PassVertex> v = {vert(0, 0, {1, 0, 0}, 1.0f), vert(0, 8, {0, 1, 0}, 0.25f), vert(8, 0, {0, 1, 0}, 0.25f)};
  f.draw(v, {0, 1, 2});
  const glm::vec3 c = f.at(1, 1);
  EXPECT_NEAR(c.r, 0.625 / 0.71875, 1e-6);
  EXPECT_NEAR(c.g, 0.09375 / 0.71875, 1e-6);
  EXPECT_EQ(c.b, 0.0f);
}

TEST(CpuRaster, BackFacesAndFacetsWithoutAreaAreNotDrawn) {
  Frame f(true);
  std::vector<PassVertex> v = {vert(0, 0, {1, 1, 1}), vert(8, 0, {1, 1, 1}), vert(0, 8, {1, 1, 1}),  // counter-clockwise
                               vert(1, 1, {1, 1, 1}), vert(3, 3, {1, 1, 1}), vert(5, 5, {1, 1, 1})};  // a line
  EXPECT_EQ(f.draw(v, {0, 1, 2, 3, 4, 5}), 0);
  EXPECT_EQ(f.at(1, 1), glm::vec3(0, 0, 0));
}

TEST(CpuRaster, BadNumbersNeverBecomeNaNPixels) {
  Frame f(true);
  const float nan = std::nanf("");
  std::vector<PassVertex> v;
  std::vector<uint32_t> t;
  rect(v, t, 0, 0, 8, 8, {nan, 2.0f, -1.0f});  // lit colours can leave [0, 1]; NaN is 0
  f.draw(v, t);
  EXPECT_EQ(f.at(4, 4), glm::vec3(0, 1, 0));
  // Positions the fixed-point edge functions cannot take are refused (the caller uses GL).
  PixelRect box;
  EXPECT_FALSE(f.r.bounds({vert(nan, 0, {1, 1, 1})}, box));
  EXPECT_FALSE(f.r.bounds({vert(1e6f, 0, {1, 1, 1})}, box));
  EXPECT_FALSE(f.r.bounds({}, box));
}

// Every facet of a sphere that faces the eye on screen is among those FrontFacets keeps (its
// object-space test has a margin), and they use only the vertices it lists.
TEST(FrontFacets, KeepsEveryFacetThatFacesTheEye) {
  const p3d::Mesh& mesh = p3d::sphereMesh(40, 40);
  for (glm::vec3 eye : {glm::vec3(0, 0, 4), glm::vec3(1.5f, -2, 1.2f), glm::vec3(0, 1.05f, 0)}) {
    p3d::FrontFacets facets;
    const p3d::FrontFacets::Selection& front = facets.select(mesh, eye, false);
    std::vector<bool> kept(mesh.triangles.size() / 3, false);
    // Which mesh facets were kept: match the kept triangles' vertex ids back.
    std::vector<std::array<uint32_t, 3>> keptIds;
    for (size_t i = 0; i + 2 < front.triangles.size(); i += 3)
      keptIds.push_back({front.vertices[front.triangles[i]], front.vertices[front.triangles[i + 1]],
                         front.vertices[front.triangles[i + 2]]});
    size_t facing = 0, found = 0;
    for (size_t tri = 0; tri < mesh.triangles.size() / 3; tri++) {
      glm::vec3 p[3];
      for (int k = 0; k < 3; k++) {
        const uint32_t id = mesh.triangles[3 * tri + size_t(k)];
        p[k] = glm::vec3(mesh.positions[3 * id], mesh.positions[3 * id + 1], mesh.positions[3 * id + 2]);
      }
      const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
      const glm::vec3 outward = glm::dot(n, p[0] + p[1] + p[2]) < 0 ? -n : n;
      if (!(glm::dot(outward, eye - p[0]) > 0)) continue;  // hidden from the eye
      facing++;
      const std::array<uint32_t, 3> ids = {mesh.triangles[3 * tri], mesh.triangles[3 * tri + 1], mesh.triangles[3 * tri + 2]};
      found += std::find(keptIds.begin(), keptIds.end(), ids) != keptIds.end();
    }
    EXPECT_GT(facing, 0u);
    EXPECT_EQ(found, facing) << "eye " << eye.x << "," << eye.y << "," << eye.z;
    EXPECT_LT(front.triangles.size() / 3, mesh.triangles.size() / 3) << "the hidden side is skipped";
    for (uint32_t slot : front.triangles) EXPECT_LT(slot, front.vertices.size());
  }
}

}  // namespace
