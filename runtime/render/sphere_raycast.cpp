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

#include "../core/silhouette.h"
#include "shader_cache.h"
#include "shaders_embedded.h"

namespace p3d {

namespace {

const char* kHeader =
    "#version 330 core\n#extension GL_ARB_sample_shading : require\n";

// The extensions the ray caster's shaders need; without one of them every sphere takes the
// mesh path.
const char* kExtensions[] = {"GL_ARB_sample_shading"};

// A sphere mesh for the ray caster: its vertices (RGBA32F, w unused) as the lighting pass's
// vertex buffer and the Phong variant's positions, and its facet table.
struct RayMesh {
  GLuint buffer = 0, vao = 0, positionTexture = 0, facetBuffer = 0, facetTexture = 0;
  int vertices = 0, u = 0, v = 0;
  // The grid's facets (numbered as Grid::id): corner mesh indices in the mesh's winding, the
  // facet across the edge opposite each corner and that facet's corner off the edge.
  std::vector<int> corner, across, far;
  float startRadius = 0;
  double inscribed = 0;  // the smallest distance of a facet plane from the centre
  bool usable = false;  // the mesh is laid out as the grid says (see sphereGrid)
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
  GLint ndcToObject = -1, viewportSize = -1, u = -1, v = -1, startRadius = -1, maxSteps = -1, samplePositions = -1,
        vertexData = -1, facetData = -1, objectPositions = -1, sampleCount = -1;
};

// Whether `m` is Processing's sphere as core/mesh.cpp builds it, so that the facet table and
// the shader's grid guess describe it: every vertex is (cos * radius, y, sin * radius) of its
// column k's (cos, sin) and ring r's (radius, y) bit for bit, the poles are (0, +-1, 0) and the
// normals are the positions (the Phong variant interpolates positions as normals).
bool sphereGrid(const Mesh& m) {
  std::vector<float> columns, rings;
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

// The facet grid of a U x V sphere, in C++ as in p3d_raycast.frag (corners, neighbour,
// meshIndex there): facet (band b, column i, half h) has id i for the +y cap (b = 0),
// U + 2 ((b - 1) U + i) + h for the bands in between and U + 2 (V - 2) U + i for the -y cap.
struct Grid {
  int U, V;
  int column(int i) const { return i < 0 ? i + U : (i >= U ? i - U : i); }
  int count() const { return 2 * U * (V - 1); }
  int id(int b, int i, int h) const {
    return b == 0 ? i : (b == V - 1 ? U + 2 * (V - 2) * U + i : U + 2 * ((b - 1) * U + i) + h);
  }
  int meshIndex(int ring, int col) const {
    if (ring < 0) return 0;
    if (ring >= V - 1) return U + (V - 1) * (U + 1);
    return U + ring * (U + 1) + column(col);
  }
  // Corners (ring, column) of facet (b, i, h), in the mesh's winding.
  void corners(int b, int i, int h, int r[3], int c[3]) const {
    if (b == 0) { r[0] = 0, c[0] = i, r[1] = -1, c[1] = i, r[2] = 0, c[2] = i + 1; }
    else if (b == V - 1) { r[0] = V - 1, c[0] = i, r[1] = V - 2, c[1] = i, r[2] = V - 2, c[2] = i + 1; }
    else if (h == 0) { r[0] = b, c[0] = i, r[1] = b - 1, c[1] = i, r[2] = b - 1, c[2] = i + 1; }
    else { r[0] = b, c[0] = i, r[1] = b - 1, c[1] = i + 1, r[2] = b, c[2] = i + 1; }
  }
  // The facet across the edge opposite corner k.
  int neighbour(int b, int i, int h, int k) const {
    if (b == 0) {
      if (k == 0) return id(0, column(i + 1), 0);
      if (k == 2) return id(0, column(i - 1), 0);
      return id(1, i, 0);
    }
    if (b == V - 1) {
      if (k == 1) return id(b, column(i + 1), 0);
      if (k == 2) return id(b, column(i - 1), 0);
      return b - 1 == 0 ? id(0, i, 0) : id(b - 1, i, 1);
    }
    if (h == 0) {
      if (k == 1) return id(b, i, 1);
      if (k == 2) return id(b, column(i - 1), 1);
      return b - 1 == 0 ? id(0, i, 0) : id(b - 1, i, 1);
    }
    if (k == 0) return id(b, column(i + 1), 0);
    if (k == 2) return id(b, i, 0);
    return id(b + 1, i, 0);
  }
};

// Fills m's facet tables from the mesh's float vertices.
void buildFacets(RayMesh& m) {
  const Grid g{m.u, m.v};
  const int n = g.count();
  m.corner.assign(size_t(3 * n), 0);
  m.across.assign(size_t(3 * n), 0);
  m.far.assign(size_t(3 * n), 0);
  for (int b = 0; b < g.V; b++)
    for (int i = 0; i < g.U; i++)
      for (int h = 0; h < ((b == 0 || b == g.V - 1) ? 1 : 2); h++) {
        const int f = g.id(b, i, h);
        int r[3], c[3];
        g.corners(b, i, h, r, c);
        for (int k = 0; k < 3; k++) {
          m.corner[size_t(3 * f + k)] = g.meshIndex(r[k], c[k]);
          m.across[size_t(3 * f + k)] = g.neighbour(b, i, h, k);
        }
      }
  // Each neighbour's corner that is not on the shared edge.
  for (int f = 0; f < n; f++)
    for (int k = 0; k < 3; k++) {
      const int e1 = m.corner[size_t(3 * f + (k + 1) % 3)], e2 = m.corner[size_t(3 * f + (k + 2) % 3)];
      const int nb = m.across[size_t(3 * f + k)];
      for (int j = 0; j < 3; j++) {
        const int c = m.corner[size_t(3 * nb + j)];
        if (c != e1 && c != e2) m.far[size_t(3 * f + k)] = c;
      }
    }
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
  std::unordered_map<uint64_t, RayMesh> meshes;
  long clock = 0;
  std::vector<ColourBuffer> colours;
  // The proxy of each sphere ray-cast in a frame, in its own buffers (as the colours).
  struct ProxyBuffers {
    GLuint vao = 0, vertices = 0, indices = 0;
  };
  std::vector<ProxyBuffers> proxies;
  SphereProxy proxy;
  struct VertexPass {
    Program program;
    GLint viewport = -1;  // rayViewport
  };
  std::unordered_map<std::string, VertexPass> lighting;  // the vertex pass (transform feedback)
  std::unordered_map<std::string, RayProgram> casters;
  GLuint readBack = 0, readBackIds = 0;  // vertexPass(): the buffer read back, the vertex ids
  size_t readBackBytes = 0;

  ~Impl() {
    glDeleteBuffers(1, &readBack);
    glDeleteBuffers(1, &readBackIds);
    for (auto& [k, m] : meshes) release(m);
    for (auto& c : colours) glDeleteBuffers(1, &c.buffer), glDeleteTextures(1, &c.texture);
    for (auto& p : proxies) glDeleteVertexArrays(1, &p.vao), glDeleteBuffers(1, &p.vertices), glDeleteBuffers(1, &p.indices);
  }
  static void release(RayMesh& m) {
    glDeleteBuffers(1, &m.buffer);
    glDeleteVertexArrays(1, &m.vao);
    glDeleteTextures(1, &m.positionTexture);
    glDeleteBuffers(1, &m.facetBuffer);
    glDeleteTextures(1, &m.facetTexture);
  }

  RayMesh& mesh(const Mesh& src) {
    auto it = meshes.find(src.key);
    if (it != meshes.end()) {
      it->second.lastUse = ++clock;
      return it->second;
    }
    if (meshes.size() >= kMeshCacheSize) {
      auto oldest = leastRecentlyUsed(meshes, [](const RayMesh& r) { return r.lastUse; });
      release(oldest->second);
      meshes.erase(oldest);
    }
    RayMesh m;
    m.lastUse = ++clock;
    m.vertices = src.vertexCount();
    m.u = src.sphereU;
    m.v = src.sphereV;
    m.usable = sphereGrid(src);
    m.inscribed = inscribedRadius(src);
    m.startRadius = float(0.99 * m.inscribed);
    if (m.usable) buildFacets(m);
    // The mesh's vertices, then the centre (the fan's hub).
    std::vector<float> texels(size_t(m.vertices + 1) * 4, 0.0f);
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
    glGenTextures(1, &m.positionTexture);
    glBindTexture(GL_TEXTURE_BUFFER, m.positionTexture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m.buffer);
    // The facet table: per facet its corners, the facets across its edges, their far corners.
    std::vector<int32_t> table(m.corner.size() / 3 * 12, 0);
    for (size_t f = 0; f < m.corner.size() / 3; f++)
      for (size_t k = 0; k < 3; k++) {
        table[12 * f + k] = m.corner[3 * f + k];
        table[12 * f + 4 + k] = m.across[3 * f + k];
        table[12 * f + 8 + k] = m.far[3 * f + k];
        // Where the far corner sits among its facet's corners (the shader's across()).
        const size_t nb = size_t(m.across[3 * f + k]);
        for (size_t j = 0; j < 3; j++)
          if (m.corner[3 * nb + j] == m.far[3 * f + k]) table[12 * f + 11] |= int32_t(j << (2 * k));
      }
    glGenBuffers(1, &m.facetBuffer);
    glBindBuffer(GL_TEXTURE_BUFFER, m.facetBuffer);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(table.size() * 4), table.data(), GL_STATIC_DRAW);
    glGenTextures(1, &m.facetTexture);
    glBindTexture(GL_TEXTURE_BUFFER, m.facetTexture);
    glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32I, m.facetBuffer);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glBindTexture(GL_TEXTURE_BUFFER, 0);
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

  // The per-vertex pass: the mesh path's own vertex shader (lit for Gouraud, unlit
  // otherwise), its colour and clip position captured for the ray caster.
  const VertexPass& vertexProgram(const DrawCall& dc) {
    const bool gouraud = dc.lights.enabled && dc.material.shadingMethod == ShadingMethod::Gouraud;
    std::string key = gouraud ? variantKey(dc) : "unlit";
    auto it = lighting.find(key);
    if (it != lighting.end()) return it->second;
    // The mesh path's shader as it is, its main() renamed, and a main() that also keeps the
    // window position as the rasteriser will see it: x, y (the shader snaps them), depth, 1/w.
    std::string vs = (gouraud ? litLibrary(dc, "#version 330 core\n#define main meshMain\n")
                              : std::string("#version 330 core\n#define main meshMain\n#define VERTEX_COLORS 0\n")) +
                     (gouraud ? glsl::p3d_light_vert : glsl::p3d_unlit_vert) +
                     "\n#undef main\n"
                     "uniform vec2 rayViewport;\n"
                     "out vec4 rayWindow;\n"
                     "void main() {\n"
                     "  meshMain();\n"
                     "  float iw = 1.0 / gl_Position.w;\n"
                     "  rayWindow = vec4(gl_Position.xy * iw * (0.5 * rayViewport) + 0.5 * rayViewport,\n"
                     "                   gl_Position.z * iw * 0.5 + 0.5, iw);\n"
                     "}\n";
    std::string fs = std::string("#version 330 core\n") + glsl::p3d_color_frag;
    VertexPass p;
    p.program = buildProgram(vs, fs, "'" + key + "' (ray caster's vertex pass)", {"vertColor", "rayWindow"});
    p.viewport = glGetUniformLocation(p.program.id, "rayViewport");
    return lighting.emplace(key, p).first->second;
  }

  // The vertex pass into `buffer`: every vertex of the mesh, or the listed ones in that order
  // (transform feedback keeps the order of the points drawn).
  void feedback(const DrawCall& dc, RayMesh& rm, GLuint buffer, const std::vector<uint32_t>* ids) {
    const VertexPass& vp = vertexProgram(dc);
    glUseProgram(vp.program.id);
    vp.program.setCommon(dc);
    glUniform2f(vp.viewport, float(w), float(h));
    glBindVertexArray(rm.vao);
    glEnable(GL_RASTERIZER_DISCARD);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, buffer);
    glBeginTransformFeedback(GL_POINTS);
    if (ids) {
      if (!readBackIds) glGenBuffers(1, &readBackIds);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, readBackIds);  // (into this VAO: the pass's own)
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(ids->size() * 4), ids->data(), GL_STREAM_DRAW);
      glDrawElements(GL_POINTS, GLsizei(ids->size()), GL_UNSIGNED_INT, nullptr);
    } else {
      glDrawArrays(GL_POINTS, 0, rm.vertices);
    }
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    glBindVertexArray(0);
  }

  // `exact`: the variant that walks every sample to its facet (the rim ring); else the one
  // that looks only at the centre's facet and its three neighbours (the inner polygon).
  const RayProgram& caster(const DrawCall& dc, bool exact) {
    const int samples = this->samples;
    const bool lit = dc.lights.enabled;
    const bool phong = lit && dc.material.shadingMethod == ShadingMethod::Phong;
    std::string key = std::string(exact ? "exact " : "") + (!lit ? "unlit" : phong ? "phong " + variantKey(dc) : "gouraud");
    auto it = casters.find(key);
    if (it != casters.end()) return it->second;
    std::string fs = phong ? litLibrary(dc, kHeader) + "#define RAYCAST_PHONG 1\n"
                           : std::string(kHeader) + (lit ? "#define RAYCAST_GOURAUD 1\n" : "#define RAYCAST_UNLIT 1\n");
    fs += "#define SAMPLES " + std::to_string(samples) + "\n";
    if (exact) fs += "#define RAYCAST_EXACT 1\n";
    fs += glsl::p3d_raycast_frag;
    RayProgram p;
    p.base = buildProgram(std::string(kHeader) + glsl::p3d_raycast_vert, fs, "ray caster '" + key + "'");
    auto loc = [&](const char* n) { return glGetUniformLocation(p.base.id, n); };
    p.ndcToObject = loc("ndcToObject");
    p.viewportSize = loc("viewportSize");
    p.u = loc("U");
    p.v = loc("V");
    p.startRadius = loc("startRadius");
    p.maxSteps = loc("maxSteps");
    p.samplePositions = loc("samplePositions");
    p.sampleCount = loc("sampleCount");
    p.vertexData = loc("vertexData");
    p.facetData = loc("facetData");
    p.objectPositions = loc("objectPositions");
    return casters.emplace(key, p).first->second;
  }
};

SphereRaycaster::SphereRaycaster(Mode mode) : impl_(std::make_unique<Impl>()), mode_(mode) {}
SphereRaycaster::~SphereRaycaster() = default;

SphereRaycaster::Mode SphereRaycaster::modeFromEnvironment() {
  const char* v = std::getenv("P3D_FAST");
  if (v && std::strcmp(v, "0") == 0) return Mode::Off;
  if (v && std::strcmp(v, "1") == 0) return Mode::Always;
  if (v && std::strcmp(v, "cpu") == 0) return Mode::VertexPassOnly;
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
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (const char* want : kExtensions) {
    bool found = false;
    for (GLint i = 0; i < count && !found; i++)
      found = std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i))), want) == 0;
    if (!found) s.samples = 0;
  }
}

// Spheres ray-cast per frame at most (each needs its own vertex-pass buffer, up to
// 720 x 720 x 32 bytes).
constexpr int kMaxColourBuffers = 32;

// Spheres ray-cast per frame at most (each needs its own proxy buffers).
constexpr int kMaxProxies = 256;

// Auto mode: ray-cast a sphere only with more than this many front triangles per covered pixel
// (measured crossover on llvmpipe: `specular` at sphereDetail 40, 1560 front triangles over
// ~12,000 pixels a sphere; README "Speed").
constexpr double kAutoRatio = 0.13;

const float* SphereRaycaster::samplePositions() const { return impl_->samplePos; }

bool SphereRaycaster::vertexPass(const DrawCall& dc, std::vector<PassVertex>& out, const std::vector<uint32_t>* ids) {
  Impl& s = *impl_;
  if (!dc.mesh || dc.mesh->sphereU < 3) return false;
  RayMesh& rm = s.mesh(*dc.mesh);
  const size_t count = ids ? ids->size() : size_t(rm.vertices);
  if (count == 0) return out.clear(), true;
  const size_t bytes = count * sizeof(PassVertex);
  if (!s.readBack) glGenBuffers(1, &s.readBack);
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, s.readBack);
  if (s.readBackBytes < bytes) {
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(bytes), nullptr, GL_STREAM_READ);
    s.readBackBytes = bytes;
  }
  s.feedback(dc, rm, s.readBack, ids);
  out.resize(count);
  // llvmpipe runs the vertex stage within the draw call: the read-back waits for no pixels.
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(bytes), out.data());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  return glGetError() == GL_NO_ERROR;
}

bool SphereRaycaster::draw(const DrawCall& dc, FrameCounters& counters) {
  Impl& s = *impl_;
  const Material& m = dc.material;
  if (mode_ == Mode::VertexPassOnly) return false;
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
    // On llvmpipe the mesh costs ~1 us per front triangle, the ray caster ~60 ns per covered
    // pixel and ~65 ns per vertex: it wins where the sphere has more front triangles than
    // kAutoRatio per pixel it covers.
    double pixels = 0.25 * 3.14159265 * double(rect.z - rect.x) * double(rect.w - rect.y) * 0.25 * s.w * s.h;
    if (!(0.5 * double(dc.mesh->triangleCount()) > kAutoRatio * pixels)) return false;
  }
  RayMesh& rm = s.mesh(*dc.mesh);
  if (!rm.usable) return false;

  if (drawInFrame_ >= kMaxColourBuffers) return false;  // bounded memory: the mesh draws the rest
  // Every vertex through the mesh path's own vertex shader; its colour and clip position kept.
  ColourBuffer& cb = s.colourBuffer(drawInFrame_++, size_t(rm.vertices) * 32);
  s.feedback(dc, rm, cb.buffer, nullptr);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);

  // The proxy (core/silhouette.h): a 32-gon around the outline and, where the cheap variant is
  // exact, one inside it. The cheap variant takes, for the centre and each sample, the facet
  // the grid guess gives or one next to it; that is the rasteriser's answer where
  //  * the guess is at most a facet off: the mesh's sagitta on screen (1 - inscribed radius:
  //    how far the facets lie inside the sphere the guess assumes) is at most a pixel, and
  //    the pixel is away from the rim by a ring of 3 pixels plus four sagittas (grazing rays
  //    magnify the guess's error near the rim), and
  //  * a sample two facets away (near a corner of the centre's facet) gets the same colour
  //    from the neighbour: facets at least 2 pixels across, or a colour that barely bends
  //    over a facet (its angle under an eighth of the highlight's width: 1 / sqrt(n + 1) for
  //    an exponent n, the roughness for the microfacet models).
  // Elsewhere the exact variant draws everything. Measured by tests/raycast over 87 scenes and
  // the chapter's sketches.
  const glm::dmat4 toObject = glm::inverse(glm::dmat4(dc.modelview));
  const bool ortho = dc.projection[2][3] == 0.0f;
  const glm::dvec3 eye(toObject * (ortho ? glm::dvec4(0, 0, 1, 0) : glm::dvec4(0, 0, 0, 1)));
  const double radiusPx = std::max(1.0, 0.25 * std::min(double(rect.z - rect.x) * s.w, double(rect.w - rect.y) * s.h));
  const double pi = 3.14159265358979;
  const double facetAngle = std::max(2.0 * pi / rm.u, pi / rm.v), facetPx = std::min(2.0 * pi / rm.u, pi / rm.v) * radiusPx;
  const bool microfacet = m.specularModel == SpecularModel::BlinnGaussian ||
                          m.specularModel == SpecularModel::BlinnTrowbridgeReitz ||
                          m.specularModel == SpecularModel::CookTorrance;
  const double highlight = std::min(1.0, microfacet ? double(m.roughness) : 1.0 / std::sqrt(std::max(0.0, double(m.shininess)) + 1.0));
  const double sagittaPx = (1.0 - rm.inscribed) * radiusPx;
  const bool cheapInterior = sagittaPx <= 1.0 && (facetPx >= 2.0 || facetAngle <= highlight / 8.0);
  const double ringPx = 3.0 + 4.0 * sagittaPx;
  constexpr int kSides = 32;
  double inner = cheapInterior ? rm.inscribed * (1.0 - ringPx / radiusPx) : 0.0;
  if (inner < 0.3) inner = 0;
  const double outer = (1.0 + 2.0 / radiusPx) / std::cos(pi / kSides);
  if (!sphereProxy(eye, ortho, inner, outer, kSides, s.proxy)) return false;
  if (size_t(proxyInFrame_) >= s.proxies.size()) {
    Impl::ProxyBuffers b;
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vertices);
    glGenBuffers(1, &b.indices);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vertices);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 12, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);
    glBindVertexArray(0);
    s.proxies.push_back(b);
  }
  const Impl::ProxyBuffers& pb = s.proxies[size_t(proxyInFrame_++)];

  glBindVertexArray(pb.vao);
  glBindBuffer(GL_ARRAY_BUFFER, pb.vertices);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(s.proxy.positions.size() * sizeof(float)), s.proxy.positions.data(),
               GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(s.proxy.indices.size() * sizeof(uint32_t)), s.proxy.indices.data(),
               GL_STREAM_DRAW);
  const glm::dmat4 mvp = glm::dmat4(dc.projection) * glm::dmat4(dc.modelview);
  const glm::mat4 ndcToObject(glm::inverse(mvp));
  // The ring along the rim with the exact program, the inner polygon with the cheap one.
  const size_t ring = s.proxy.innerStart, all = s.proxy.indices.size();
  for (int pass = 0; pass < 2; pass++) {
    const size_t first = pass == 0 ? 0 : ring, count = pass == 0 ? ring : all - ring;
    if (count == 0) continue;
    const RayProgram& rp = s.caster(dc, pass == 0);
    glUseProgram(rp.base.id);
    rp.base.setCommon(dc);
    glUniformMatrix4fv(rp.ndcToObject, 1, GL_FALSE, glm::value_ptr(ndcToObject));
    glUniform2f(rp.viewportSize, float(s.w), float(s.h));
    glUniform1i(rp.u, rm.u);
    glUniform1i(rp.v, rm.v);
    glUniform1f(rp.startRadius, pass == 0 ? rm.startRadius : float(0.5 * (1.0 + rm.inscribed)));
    glUniform1i(rp.maxSteps, 2 * (rm.u + rm.v) + 8);
    glUniform2fv(rp.samplePositions, s.samples, s.samplePos);
    glUniform1i(rp.sampleCount, s.samples);
    glUniform1i(rp.vertexData, 0);
    glUniform1i(rp.facetData, 1);
    glUniform1i(rp.objectPositions, 2);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_BUFFER, rm.positionTexture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, rm.facetTexture);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, cb.texture);
    glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT, reinterpret_cast<const void*>(first * sizeof(uint32_t)));
  }
  glBindVertexArray(0);
  counters.triangles += long(s.proxy.indices.size() / 3);
  counters.raycastSpheres++;
  return true;
}

}  // namespace p3d
