// gl_immediate.cpp - see gl_immediate.h.
#include "gl_immediate.h"

#include <cstdint>

namespace p3d {

namespace {

// Appends `v` to a byte buffer and returns the offset it starts at.
GLintptr append(std::vector<uint8_t>& buf, const std::vector<float>& v) {
  GLintptr at = GLintptr(buf.size());
  const auto* b = reinterpret_cast<const uint8_t*>(v.data());
  buf.insert(buf.end(), b, b + v.size() * sizeof(float));
  return at;
}

void attrib(GLuint index, GLint size, GLintptr offset) {
  glEnableVertexAttribArray(index);
  glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<void*>(offset));
}

}  // namespace

ImmediateDrawer::~ImmediateDrawer() {
  for (Slot& s : pool_) {
    GLuint bufs[] = {s.vbo, s.ibo};
    glDeleteBuffers(2, bufs);
    glDeleteVertexArrays(1, &s.vao);
  }
}

ImmediateDrawer::Slot& ImmediateDrawer::take() {
  if (next_ == pool_.size()) {
    Slot s;
    glGenVertexArrays(1, &s.vao);
    glGenBuffers(1, &s.vbo);
    glGenBuffers(1, &s.ibo);
    pool_.push_back(s);
  }
  Slot& s = pool_[next_++];
  glBindVertexArray(s.vao);
  glBindBuffer(GL_ARRAY_BUFFER, s.vbo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s.ibo);  // recorded in the VAO
  for (GLuint i = 0; i < 5; i++) glDisableVertexAttribArray(i);  // left on by its last use
  return s;
}

void ImmediateDrawer::draw(const DrawCall& dc, ShaderCache& shaders, FrameCounters& counters, int width,
                           int height) {
  counters.drawCalls++;
  const ImmediateGeometry& g = *dc.immediate;
  if (dc.material.hasFill && dc.mesh && !dc.mesh->triangles.empty()) drawFill(dc, shaders, counters);
  if (g.segmentCount() > 0 || g.pointCount() > 0) {
    const Program& lp = shaders.stroke();
    const Program& pp = shaders.point();
    for (const Program* p : {&lp, &pp}) {
      glUseProgram(p->id);
      p->setLine(dc);  // modelview, projection, the displacement toward the eye
      glUniform2f(p->viewport, float(width), float(height));
    }
    if (g.segmentCount() > 0) {
      glUseProgram(lp.id);
      drawLines(dc, lp, counters);
    }
    if (g.pointCount() > 0) {
      glUseProgram(pp.id);
      glUniform1i(pp.roundPoints, g.roundPoints ? 1 : 0);
      drawPoints(dc, pp, counters);
    }
  }
  glBindVertexArray(0);
}

void ImmediateDrawer::drawFill(const DrawCall& dc, ShaderCache& shaders, FrameCounters& counters) {
  const ImmediateGeometry& g = *dc.immediate;
  const Mesh& m = *dc.mesh;
  const Program& prog = shaders.fill(dc);
  glUseProgram(prog.id);
  prog.setCommon(dc);
  take();
  // One buffer: positions, normals, centroids (flat shading), fill colours, ambients.
  std::vector<uint8_t> buf;
  GLintptr pos = append(buf, m.positions), nrm = append(buf, m.normals);
  GLintptr cen = m.centroids.empty() ? -1 : append(buf, m.centroids);
  GLintptr col = append(buf, g.colors), amb = append(buf, g.ambients);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buf.size()), buf.data(), GL_STREAM_DRAW);
  attrib(0, 3, pos);
  attrib(1, 3, nrm);
  if (cen >= 0) attrib(2, 3, cen);
  else glDisableVertexAttribArray(2);
  attrib(3, 4, col);
  attrib(4, 3, amb);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.triangles.size() * sizeof(uint32_t)), m.triangles.data(),
               GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, GLsizei(m.triangles.size()), GL_UNSIGNED_INT, nullptr);
  counters.triangles += long(m.triangles.size() / 3);
}

void ImmediateDrawer::drawLines(const DrawCall& dc, const Program&, FrameCounters& counters) {
  const ImmediateGeometry& g = *dc.immediate;
  const int segs = g.segmentCount();
  // Four vertices per segment: both ends twice, one per long side. At end B the screen
  // direction is reversed (its `other` is A), so its side signs are swapped to give the
  // corners A+, A-, B+, B- of one quad.
  std::vector<float> pos, other, color, side;
  std::vector<uint32_t> idx;
  pos.reserve(size_t(segs) * 12);
  for (int s = 0; s < segs; s++) {
    const float* a = &g.linePositions[size_t(6 * s)];
    const float* b = a + 3;
    const uint32_t base = uint32_t(pos.size() / 3);
    const float sides[4] = {+1, -1, -1, +1};
    for (int k = 0; k < 4; k++) {
      const bool atA = k < 2;
      const float* p = atA ? a : b;
      const float* o = atA ? b : a;
      const int end = 2 * s + (atA ? 0 : 1);
      pos.insert(pos.end(), {p[0], p[1], p[2]});
      other.insert(other.end(), {o[0], o[1], o[2]});
      color.insert(color.end(), &g.lineColors[size_t(4 * end)], &g.lineColors[size_t(4 * end)] + 4);
      side.insert(side.end(), {sides[k], g.lineWeights[size_t(end)]});
    }
    // corners: 0 = A+, 1 = A-, 2 = B+, 3 = B-
    idx.insert(idx.end(), {base, base + 2, base + 3, base, base + 3, base + 1});
  }
  take();
  std::vector<uint8_t> buf;
  GLintptr p0 = append(buf, pos), o0 = append(buf, other), c0 = append(buf, color), s0 = append(buf, side);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buf.size()), buf.data(), GL_STREAM_DRAW);
  attrib(0, 3, p0);
  attrib(1, 3, o0);
  attrib(2, 4, c0);
  attrib(3, 2, s0);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(), GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
  counters.triangles += 2L * segs;
}

void ImmediateDrawer::drawPoints(const DrawCall& dc, const Program&, FrameCounters& counters) {
  const ImmediateGeometry& g = *dc.immediate;
  const int n = g.pointCount();
  std::vector<float> pos, color, corner;
  std::vector<uint32_t> idx;
  const float cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < n; i++) {
    const uint32_t base = uint32_t(pos.size() / 3);
    for (int k = 0; k < 4; k++) {
      pos.insert(pos.end(), &g.pointPositions[size_t(3 * i)], &g.pointPositions[size_t(3 * i)] + 3);
      color.insert(color.end(), &g.pointColors[size_t(4 * i)], &g.pointColors[size_t(4 * i)] + 4);
      corner.insert(corner.end(), {cx[k], cy[k], g.pointWeights[size_t(i)]});
    }
    idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  take();
  std::vector<uint8_t> buf;
  GLintptr p0 = append(buf, pos), c0 = append(buf, color), k0 = append(buf, corner);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(buf.size()), buf.data(), GL_STREAM_DRAW);
  attrib(0, 3, p0);
  attrib(1, 4, c0);
  attrib(2, 3, k0);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(), GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, GLsizei(idx.size()), GL_UNSIGNED_INT, nullptr);
  counters.triangles += 2L * n;
}

}  // namespace p3d
