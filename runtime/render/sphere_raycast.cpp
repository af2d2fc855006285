// sphere_raycast.cpp - the fast path for sphere() (see sphere_raycast.h and
// shaders/p3d_raycast.frag).
#include "sphere_raycast.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <unordered_map>
#include <vector>

#include "shader_cache.h"
#include "shaders_embedded.h"

namespace p3d {

namespace {

const char* kHeader = "#version 330 core\n#extension GL_ARB_sample_shading : require\n";

// A sphere mesh for the ray caster: its grid (column directions, ring radii and heights) for
// the shader, and its vertices (RGBA32F, w unused) as the lighting pass's vertex buffer.
struct RayMesh {
  GLuint buffer = 0, vao = 0;
  std::vector<float> columns, rings;
  int vertices = 0, u = 0, v = 0;
  float startRadius = 0;
  bool usable = false;  // the grid gives the mesh's vertices bit for bit; normals equal positions
  long lastUse = 0;
};

// One lit-colour buffer per sphere drawn in a frame: llvmpipe shades fragments at flush, so a
// buffer reused within a frame would feed every draw its last contents.
struct ColourBuffer {
  GLuint buffer = 0, texture = 0;
  size_t bytes = 0;
};

struct RayProgram {
  Program base;
  GLint rect = -1, ndcToObject = -1, objectToClip = -1, viewportSize = -1, u = -1, v = -1, startRadius = -1,
        maxSteps = -1, samplePositions = -1, columns = -1, rings = -1, colours = -1;
};

// The grid of Processing's sphere (as core/mesh.cpp builds it): column k's (cos, sin) and
// ring r's (radius, y). True when every vertex of `m` is (cos * radius, y, sin * radius) bit for
// bit, the poles (0, +-1, 0) and the normals the positions: then the shader's corners are the
// mesh's vertices.
bool sphereGrid(const Mesh& m, std::vector<float>& columns, std::vector<float>& rings) {
  const int U = m.sphereU, V = m.sphereV;
  if (U < 3 || V < 2 || U > 720 || V > 721 || m.vertexCount() != 2 * U + (V - 1) * (U + 1) || m.normals != m.positions)
    return false;
  const float delta = 720.0f / float(U);
  for (int i = 0; i < U; i++) {
    int k = int(float(i) * delta) % 720;
    columns.push_back(cosLUT(k));
    columns.push_back(sinLUT(k));
  }
  const float angleStep = (720.0f * 0.5f) / float(V);
  float angle = angleStep;
  for (int r = 0; r + 1 < V; r++) {
    int k = int(angle) % 720;
    rings.push_back(sinLUT(k));
    rings.push_back(cosLUT(k));
    angle += angleStep;
  }
  auto same = [&](int vertex, float x, float y, float z) {
    const float* p = &m.positions[3 * size_t(vertex)];
    return p[0] == x && p[1] == y && p[2] == z;
  };
  for (int i = 0; i < U; i++)
    if (!same(i, 0, 1, 0) || !same(U + (V - 1) * (U + 1) + i, 0, -1, 0)) return false;
  for (int r = 0; r + 1 < V; r++)
    for (int i = 0; i <= U; i++) {
      int c = i % U;
      float rad = rings[2 * size_t(r)], y = rings[2 * size_t(r) + 1];
      if (!same(U + r * (U + 1) + i, columns[2 * size_t(c)] * rad, y, columns[2 * size_t(c) + 1] * rad)) return false;
    }
  return true;
}

// The smallest distance of a facet plane from the centre: rays within it (in the picture) hit
// the polyhedron near where they hit the sphere.
double inscribedRadius(const Mesh& m) {
  double r = 1.0;
  for (size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
    glm::dvec3 p[3];
    for (int k = 0; k < 3; k++) {
      const float* q = &m.positions[3 * size_t(m.triangles[t + size_t(k)])];
      p[k] = glm::dvec3(q[0], q[1], q[2]);
    }
    glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
    double len = glm::length(n);
    if (!(len > 1e-12)) continue;  // the zero-area seam triangles
    r = std::min(r, std::fabs(glm::dot(n / len, p[0])));
  }
  return r;
}

// The NDC rectangle covering a sphere of eye-space centre c and radius r (wholly in front of
// the near plane), with `pad` NDC units around; false for a projection of another form.
bool screenRect(const glm::mat4& P, glm::vec3 c, float r, glm::vec2 pad, glm::vec4& out) {
  const bool perspective = P[0][3] == 0 && P[1][3] == 0 && P[2][3] == -1 && P[3][3] == 0;
  const bool ortho = P[0][3] == 0 && P[1][3] == 0 && P[2][3] == 0 && P[3][3] == 1 && P[2][0] == 0 && P[2][1] == 0;
  if (P[1][0] != 0 || P[0][1] != 0 || !(perspective || ortho)) return false;
  float lo[2], hi[2];
  for (int a = 0; a < 2; a++) {
    if (ortho) {
      float e0 = P[a][a] * (c[a] - r) + P[3][a], e1 = P[a][a] * (c[a] + r) + P[3][a];
      lo[a] = std::min(e0, e1);
      hi[a] = std::max(e0, e1);
    } else {
      // Tangent lines from the eye in the (axis, z) plane: slopes x / -z = tan(alpha +- beta).
      double x = c[a], z = -c.z, L = std::sqrt(x * x + z * z);
      if (!(z > r) || !(L > r)) return false;
      double alpha = std::atan2(x, z), beta = std::asin(r / L);
      double s0 = std::tan(alpha - beta), s1 = std::tan(alpha + beta);
      float e0 = float(P[a][a] * s0 - P[2][a]), e1 = float(P[a][a] * s1 - P[2][a]);
      lo[a] = std::min(e0, e1);
      hi[a] = std::max(e0, e1);
    }
  }
  out = glm::vec4(std::max(lo[0] - pad.x, -1.0f), std::max(lo[1] - pad.y, -1.0f), std::min(hi[0] + pad.x, 1.0f),
                  std::min(hi[1] + pad.y, 1.0f));
  return out.x < out.z && out.y < out.w && std::isfinite(out.x + out.y + out.z + out.w);
}

}  // namespace

struct SphereRaycaster::Impl {
  int w = 0, h = 0, samples = 1;
  float samplePos[8] = {0.5f, 0.5f};
  GLuint emptyVao = 0;
  std::unordered_map<uint64_t, RayMesh> meshes;
  long clock = 0;
  std::vector<ColourBuffer> colours;
  std::unordered_map<std::string, Program> lighting;  // transform feedback of vertColor
  std::unordered_map<std::string, RayProgram> casters;

  ~Impl() {
    for (auto& [k, m] : meshes) release(m);
    for (auto& c : colours) glDeleteBuffers(1, &c.buffer), glDeleteTextures(1, &c.texture);
    glDeleteVertexArrays(1, &emptyVao);
  }
  static void release(RayMesh& m) {
    glDeleteBuffers(1, &m.buffer);
    glDeleteVertexArrays(1, &m.vao);
  }

  RayMesh& mesh(const Mesh& src) {
    auto it = meshes.find(src.key);
    if (it != meshes.end()) {
      it->second.lastUse = ++clock;
      return it->second;
    }
    if (meshes.size() >= kMeshCacheSize) {
      auto oldest = meshes.begin();
      for (auto i = meshes.begin(); i != meshes.end(); ++i)
        if (i->second.lastUse < oldest->second.lastUse) oldest = i;
      release(oldest->second);
      meshes.erase(oldest);
    }
    RayMesh m;
    m.lastUse = ++clock;
    m.vertices = src.vertexCount();
    m.u = src.sphereU;
    m.v = src.sphereV;
    m.usable = sphereGrid(src, m.columns, m.rings);
    m.startRadius = float(0.99 * inscribedRadius(src));
    std::vector<float> texels(size_t(m.vertices) * 4, 0.0f);
    for (int i = 0; i < m.vertices; i++) std::memcpy(&texels[size_t(i) * 4], &src.positions[size_t(i) * 3], 12);
    glGenBuffers(1, &m.buffer);
    glBindBuffer(GL_ARRAY_BUFFER, m.buffer);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(texels.size() * 4), texels.data(), GL_STATIC_DRAW);
    // The lighting pass reads position and normal from the same texels.
    glGenVertexArrays(1, &m.vao);
    glBindVertexArray(m.vao);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 16, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 16, nullptr);
    glVertexAttrib3f(2, 0, 0, 0);
    glBindVertexArray(0);
    return meshes.emplace(src.key, m).first->second;
  }

  ColourBuffer& colourBuffer(int index, size_t bytes) {
    if (size_t(index) >= colours.size()) colours.resize(size_t(index) + 1);
    ColourBuffer& c = colours[size_t(index)];
    if (!c.buffer) glGenBuffers(1, &c.buffer), glGenTextures(1, &c.texture);
    if (c.bytes < bytes) {
      glBindBuffer(GL_ARRAY_BUFFER, c.buffer);
      glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), nullptr, GL_DYNAMIC_COPY);
      glBindTexture(GL_TEXTURE_BUFFER, c.texture);
      glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, c.buffer);
      c.bytes = bytes;
    }
    return c;
  }

  const Program& lightingProgram(const DrawCall& dc) {
    std::string key = variantKey(dc);
    auto it = lighting.find(key);
    if (it != lighting.end()) return it->second;
    std::string vs = litLibrary(dc, "#version 330 core\n") + glsl::p3d_light_vert;
    std::string fs = std::string("#version 330 core\n") + glsl::p3d_color_frag;
    return lighting.emplace(key, buildProgram(vs, fs, "'" + key + "' (lighting pass)", "vertColor")).first->second;
  }

  const RayProgram& caster(const DrawCall& dc) {
    const int samples = this->samples;
    const bool lit = dc.lights.enabled;
    const bool phong = lit && dc.material.shadingMethod == ShadingMethod::Phong;
    std::string key = !lit ? "unlit" : phong ? "phong " + variantKey(dc) : "gouraud";
    auto it = casters.find(key);
    if (it != casters.end()) return it->second;
    std::string fs = phong ? litLibrary(dc, kHeader) + "#define RAYCAST_PHONG 1\n"
                           : std::string(kHeader) + (lit ? "#define RAYCAST_GOURAUD 1\n" : "#define RAYCAST_UNLIT 1\n");
    fs += "#define SAMPLES " + std::to_string(samples) + "\n";
    fs += glsl::p3d_raycast_frag;
    RayProgram p;
    p.base = buildProgram(std::string(kHeader) + glsl::p3d_raycast_vert, fs, "ray caster '" + key + "'");
    auto loc = [&](const char* n) { return glGetUniformLocation(p.base.id, n); };
    p.rect = loc("rect");
    p.ndcToObject = loc("ndcToObject");
    p.objectToClip = loc("objectToClip");
    p.viewportSize = loc("viewportSize");
    p.u = loc("U");
    p.v = loc("V");
    p.startRadius = loc("startRadius");
    p.maxSteps = loc("maxSteps");
    p.samplePositions = loc("samplePositions");
    p.columns = loc("columns");
    p.rings = loc("rings");
    p.colours = loc("vertexColors");
    return casters.emplace(key, p).first->second;
  }
};

SphereRaycaster::SphereRaycaster(Mode mode) : impl_(std::make_unique<Impl>()), mode_(mode) {}
SphereRaycaster::~SphereRaycaster() = default;

SphereRaycaster::Mode SphereRaycaster::modeFromEnvironment() {
  const char* v = std::getenv("P3D_FAST");
  if (v && std::strcmp(v, "0") == 0) return Mode::Off;
  if (v && std::strcmp(v, "1") == 0) return Mode::Always;
  return Mode::Auto;
}

void SphereRaycaster::init(int width, int height, int samples) {
  Impl& s = *impl_;
  s.w = width;
  s.h = height;
  s.samples = std::clamp(samples, 1, 4);
  if (samples > 1) {
    for (int i = 0; i < s.samples; i++) glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), &s.samplePos[2 * i]);
  }
  if (samples > 4) s.samples = 0;  // positions beyond four are not passed: the mesh path draws
  glGenVertexArrays(1, &s.emptyVao);
}

// Gouraud spheres ray-cast per frame at most (each needs its own lit-colour buffer, up to
// 720 x 720 x 16 bytes).
constexpr int kMaxColourBuffers = 32;

// Auto mode: ray-cast a sphere only with more than this many front triangles per covered pixel.
constexpr double kAutoRatio = 1.5;

bool SphereRaycaster::draw(const DrawCall& dc, FrameCounters& counters) {
  Impl& s = *impl_;
  const Material& m = dc.material;
  if (s.samples == 0 || !dc.mesh || dc.mesh->sphereU < 3 || !dc.cullBackFaces || !m.hasFill || m.hasStroke ||
      !(m.fill.a >= 1.0f) || (dc.lights.enabled && m.shadingMethod == ShadingMethod::Flat))
    return false;
  // Where the sphere is on screen (its bounding sphere: the mesh is inscribed in radius 1).
  glm::mat3 m3(dc.modelview);
  float stretch = std::sqrt(std::max({glm::dot(m3[0], m3[0]), glm::dot(m3[1], m3[1]), glm::dot(m3[2], m3[2])}));
  glm::vec4 rect;
  glm::vec2 pad(4.0f / float(s.w), 4.0f / float(s.h));  // two pixels
  if (!screenRect(dc.projection, glm::vec3(dc.modelview[3]), stretch * 1.0001f, pad, rect)) return false;
  if (mode_ == Mode::Auto) {
    // Measured on llvmpipe (README "Speed"): the mesh costs ~1 us per front triangle, the ray
    // caster a few times the cost of shading each covered pixel once: it wins only where the
    // sphere has more front triangles than kAutoRatio per pixel it covers.
    double pixels = 0.25 * 3.14159265 * double(rect.z - rect.x) * double(rect.w - rect.y) * 0.25 * s.w * s.h;
    if (!(0.5 * double(dc.mesh->triangleCount()) > kAutoRatio * pixels)) return false;
  }
  RayMesh& rm = s.mesh(*dc.mesh);
  if (!rm.usable) return false;

  GLuint colourTexture = 0;
  const bool gouraud = dc.lights.enabled && m.shadingMethod == ShadingMethod::Gouraud;
  if (gouraud && drawInFrame_ >= kMaxColourBuffers) return false;  // bounded memory: the mesh draws the rest
  if (gouraud) {
    // Light every vertex with the mesh path's own vertex shader, captured.
    ColourBuffer& cb = s.colourBuffer(drawInFrame_++, size_t(rm.vertices) * 16);
    const Program& lp = s.lightingProgram(dc);
    glUseProgram(lp.id);
    lp.setCommon(dc);
    glBindVertexArray(rm.vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, cb.buffer);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, rm.vertices);
    glEndTransformFeedback();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
    glDisable(GL_RASTERIZER_DISCARD);
    colourTexture = cb.texture;
  }

  const RayProgram& rp = s.caster(dc);
  glUseProgram(rp.base.id);
  rp.base.setCommon(dc);
  glm::dmat4 mvp = glm::dmat4(dc.projection) * glm::dmat4(dc.modelview);
  glm::mat4 inv(glm::inverse(mvp));
  glUniform4fv(rp.rect, 1, glm::value_ptr(rect));
  glUniformMatrix4fv(rp.ndcToObject, 1, GL_FALSE, glm::value_ptr(inv));
  glm::mat4 toClip(mvp);
  glUniformMatrix4fv(rp.objectToClip, 1, GL_FALSE, glm::value_ptr(toClip));
  glUniform2f(rp.viewportSize, float(s.w), float(s.h));
  glUniform1i(rp.u, rm.u);
  glUniform1i(rp.v, rm.v);
  glUniform1f(rp.startRadius, rm.startRadius);
  glUniform1i(rp.maxSteps, 2 * (rm.u + rm.v) + 8);
  glUniform2fv(rp.samplePositions, s.samples, s.samplePos);
  glUniform2fv(rp.columns, rm.u, rm.columns.data());
  glUniform2fv(rp.rings, rm.v - 1, rm.rings.data());
  glUniform1i(rp.colours, 0);
  glBindTexture(GL_TEXTURE_BUFFER, colourTexture);
  glBindVertexArray(s.emptyVao);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  counters.triangles += 2;
  return true;
}

}  // namespace p3d
