// batch.cpp - see batch.h.
#include "batch.h"

#include "../../core/depth_sort.h"  // sameUniforms, appendEyeSpace: the GL batch's own rules
#include "../../shading/shade.h"

namespace p3d::cpu {

namespace {

bool affine(const glm::mat4& m) { return m[0][3] == 0 && m[1][3] == 0 && m[2][3] == 0 && m[3][3] == 1; }

constexpr size_t kMaxBatchVertices = 1 << 18;  // beyond, draw and start again

// Empties g but keeps its vectors' memory for the next batch.
void clearKeepingCapacity(ImmediateGeometry& g) {
  for (auto* v : {&g.fill.positions, &g.fill.normals, &g.fill.centroids, &g.colors, &g.ambients, &g.linePositions,
                  &g.lineColors, &g.lineWeights, &g.pointPositions, &g.pointColors, &g.pointWeights})
    v->clear();
  g.fill.triangles.clear(), g.fill.lines.clear();
}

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
    // The last batch's buffers again: a new one a batch grew from empty every frame, and its
    // reallocations and page faults were a third of toroid's API time (measured with perf).
    batch_ = spare_ ? std::move(spare_) : std::make_shared<ImmediateGeometry>();
    clearKeepingCapacity(*batch_);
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
  std::shared_ptr<ImmediateGeometry> keep = batch_;
  call_.immediate = std::move(batch_);
  call_.mesh = call_.material.hasFill ? &call_.immediate->fill : nullptr;
  draw_(call_);  // the vertex stage copies what it needs: nothing holds the geometry after it
  call_ = DrawCall{};
  batch_.reset();
  if (keep.use_count() == 1) spare_ = std::move(keep);
}

}  // namespace p3d::cpu
