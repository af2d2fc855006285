// cpu_vertex.cpp - p3d_light.vert / p3d_unlit.vert in C++ (see cpu_vertex.h).
//
// The lighting is the shared source's (shading/shade.h, the text the GL shaders compile).
// Float throughout, as the shaders.
#include "cpu_vertex.h"

#include <cmath>

#include "../shading/shade.h"

namespace p3d {

namespace {

using glm::vec3;
using glm::vec4;

// Matrix times vector as the GLSL compiler emits it on llvmpipe: column by column, left to
// right, a product then a sum each (no fused multiply-add: CMake builds this file with
// -ffp-contract=off), so positions match llvmpipe's bit for bit (tests/raycast). For
// `modelview * vec4(position, 1.0)` the compiler drops the product by 1.
vec4 transformPoint(const glm::mat4& m, float x, float y, float z) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * x + m[1][i] * y + m[2][i] * z + m[3][i];
  return r;
}
vec4 transform(const glm::mat4& m, vec4 v) {
  vec4 r;
  for (int i = 0; i < 4; i++) r[i] = m[0][i] * v.x + m[1][i] * v.y + m[2][i] * v.z + m[3][i] * v.w;
  return r;
}
vec3 transform(const glm::mat3& m, const float* v) {
  vec3 r;
  for (int i = 0; i < 3; i++) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
  return r;
}

}  // namespace

bool cpuVertexPassTakes(const DrawCall& dc) {
  return dc.mesh && !dc.immediate && (!dc.lights.enabled || dc.material.shadingMethod == ShadingMethod::Gouraud);
}

void cpuVertexPass(const DrawCall& dc, int width, int height, const std::vector<uint32_t>* ids,
                   std::vector<PassVertex>& out, const ForRanges& forRanges) {
  const Mesh& mesh = *dc.mesh;
  const size_t count = ids ? ids->size() : size_t(mesh.vertexCount());
  out.resize(count);
  const shading::MaterialParams material = shading::materialParams(dc.material);
  shading::LightParams lights[kMaxLights];
  const int lightCount = shading::lightParams(dc.lights, dc.material, lights);
  const bool ortho = dc.projection[2][3] == 0.0f;
  const bool lit = dc.lights.enabled;
  // A sphere's normals are its positions (core/mesh.cpp): one array read instead of two.
  const float* normals = mesh.sphereU >= 3 ? mesh.positions.data() : mesh.normals.data();
  const float halfW = 0.5f * float(width), halfH = 0.5f * float(height);
  auto body = [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; k++) {
      const uint32_t id = ids ? (*ids)[k] : uint32_t(k);
      const float* p = &mesh.positions[size_t(id) * 3];
      // p3d_light.vert: eyePos = modelview * vec4(position, 1); gl_Position = projection * eyePos.
      const vec4 eye = transformPoint(dc.modelview, p[0], p[1], p[2]);
      const vec4 clip = transform(dc.projection, eye);
      // The vertex pass's window position (sphere_raycast.cpp's rayWindow).
      const float iw = 1.0f / clip.w;
      PassVertex& v = out[k];
      v.window = vec4(clip.x * iw * halfW + halfW, clip.y * iw * halfH + halfH, clip.z * iw * 0.5f + 0.5f, iw);
      if (!lit) {
        v.colour = dc.material.fill;  // p3d_unlit.vert
        continue;
      }
      const vec3 ec(eye);
      const vec3 np = shading::safeNormalize(ec);
      // A normal the modelview flattens to nothing has no direction: the one facing the eye
      // (+z for a vertex at the eye).
      const vec3 n = transform(dc.normalMatrix, &normals[size_t(id) * 3]);
      const float len = glm::length(n);
      const vec3 normal = len > 0.0f ? n * (1.0f / len) : (np == vec3(0.0f) ? vec3(0, 0, 1) : -np);
      v.colour = vec4(shading::shadePoint(material, lights, lightCount, ortho, ec, normal), dc.material.fill.a);
    }
  };
  if (forRanges) forRanges(count, body);
  else body(0, count);
}

}  // namespace p3d
