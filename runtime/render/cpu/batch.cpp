// batch.cpp - see batch.h.
#include "batch.h"

#include "../../shading/shade.h"

namespace p3d::cpu {

namespace {

bool sameLight(const Light& a, const Light& b) {
  return a.kind == b.kind && a.position == b.position && a.normal == b.normal && a.ambient == b.ambient &&
         a.diffuse == b.diffuse && a.specular == b.specular && a.falloff == b.falloff && a.spotCos == b.spotCos &&
         a.spotExp == b.spotExp;
}

// What a batch shares: everything but the per-vertex fill and ambient.
bool sameUniforms(const DrawCall& a, const DrawCall& b) {
  const Material &m = a.material, &n = b.material;
  if (m.specular != n.specular || m.emissive != n.emissive || m.shininess != n.shininess ||
      m.roughness != n.roughness || m.iorN != n.iorN || m.iorK != n.iorK || m.specularModel != n.specularModel ||
      m.shadingMethod != n.shadingMethod)
    return false;
  if (a.projection != b.projection || a.lights.enabled != b.lights.enabled ||
      a.lights.count != b.lights.count)
    return false;
  for (int i = 0; i < a.lights.count; i++)
    if (!sameLight(a.lights.light[size_t(i)], b.lights.light[size_t(i)])) return false;
  return a.immediate->roundPoints == b.immediate->roundPoints;
}

bool affine(const glm::mat4& m) { return m[0][3] == 0 && m[1][3] == 0 && m[2][3] == 0 && m[3][3] == 1; }

// Appends g moved to eye space by (mv, nm) to the batch b (glm's products, as the GL path's
// batch computes them: the same eye-space positions, so the same window positions).
void appendEyeSpace(ImmediateGeometry& b, const ImmediateGeometry& g, bool withFill, const glm::mat4& mv,
                    const glm::mat3& nm) {
  auto point = [&](std::vector<float>& out, const std::vector<float>& in) {
    for (size_t i = 0; i + 2 < in.size(); i += 3) {
      glm::vec3 p(mv * glm::vec4(in[i], in[i + 1], in[i + 2], 1.0f));
      out.insert(out.end(), {p.x, p.y, p.z});
    }
  };
  if (withFill) {
    const Mesh& f = g.fill;
    const uint32_t base = uint32_t(b.fill.positions.size() / 3);
    point(b.fill.positions, f.positions);
    for (size_t i = 0; i + 2 < f.normals.size(); i += 3) {
      glm::vec3 n = nm * glm::vec3(f.normals[i], f.normals[i + 1], f.normals[i + 2]);
      b.fill.normals.insert(b.fill.normals.end(), {n.x, n.y, n.z});
    }
    point(b.fill.centroids, f.centroids);
    for (uint32_t t : f.triangles) b.fill.triangles.push_back(base + t);
    b.colors.insert(b.colors.end(), g.colors.begin(), g.colors.end());
    b.ambients.insert(b.ambients.end(), g.ambients.begin(), g.ambients.end());
  }
  point(b.linePositions, g.linePositions);
  b.lineColors.insert(b.lineColors.end(), g.lineColors.begin(), g.lineColors.end());
  b.lineWeights.insert(b.lineWeights.end(), g.lineWeights.begin(), g.lineWeights.end());
  point(b.pointPositions, g.pointPositions);
  b.pointColors.insert(b.pointColors.end(), g.pointColors.begin(), g.pointColors.end());
  b.pointWeights.insert(b.pointWeights.end(), g.pointWeights.begin(), g.pointWeights.end());
  b.roundPoints = g.roundPoints;
}

constexpr size_t kMaxBatchVertices = 1 << 18;  // beyond, draw and start again

}  // namespace

std::string termsKey(const DrawCall& dc) {
  if (!dc.lights.enabled) return "unlit";
  std::string key = "lit";
  for (int i = 0; i < dc.lights.count; i++) key += char('0' + shading::lightFlags(dc.lights.light[size_t(i)], dc.material));
  return key;
}

bool ImmediateBatch::joins(const DrawCall& dc, const std::string& key) const {
  if (!batch_) return false;
  const bool fills = dc.material.hasFill && dc.mesh;
  const bool batchFills = call_.material.hasFill && call_.mesh;
  if (fills && batchFills && key != key_) return false;
  if (batch_->fill.positions.size() / 3 + batch_->linePositions.size() / 3 + batch_->pointPositions.size() / 3 >
      kMaxBatchVertices)
    return false;
  return sameUniforms(dc, call_);
}

void ImmediateBatch::add(const DrawCall& dc, FrameCounters& counters) {
  const ImmediateGeometry& g = *dc.immediate;
  const bool fills = dc.material.hasFill && dc.mesh && !dc.mesh->triangles.empty();
  counters.triangles += long(fills ? dc.mesh->triangles.size() / 3 : 0) + 2L * g.segmentCount() + 2L * g.pointCount();
  if (!affine(dc.modelview)) {  // a projective applyMatrix(): drawn alone, with its own matrix
    flush();
    counters.drawCalls++;
    draw_(dc);
    return;
  }
  const std::string key = fills ? termsKey(dc) : "";
  if (!joins(dc, key)) {
    flush();
    counters.drawCalls++;  // one per batch
    batch_ = std::make_shared<ImmediateGeometry>();
    call_ = dc;
    call_.modelview = glm::mat4(1);
    call_.normalMatrix = glm::mat3(1);
    call_.material.hasFill = false;
    key_.clear();
  }
  if (fills) {
    if (!call_.material.hasFill) {  // the first filled shape decides the fill's terms
      call_.material.hasFill = true;
      call_.material.fill = dc.material.fill;
      call_.material.ambient = dc.material.ambient;
      key_ = key;
    }
    call_.mesh = &batch_->fill;
  }
  appendEyeSpace(*batch_, g, fills, dc.modelview, dc.normalMatrix);
}

void ImmediateBatch::flush() {
  if (!batch_) return;
  call_.immediate = std::move(batch_);
  call_.mesh = call_.material.hasFill ? &call_.immediate->fill : nullptr;
  draw_(call_);
  call_ = DrawCall{};
  batch_.reset();
}

}  // namespace p3d::cpu
