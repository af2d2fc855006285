// shapes.cpp - sphere(), sphereDetail(), box().
//
// A shape becomes one DrawCall carrying what P3D captures at call time: the modelview,
// the material and the lights. Meshes are built once per detail (core/mesh.cpp) and the
// renderer keeps them on the GPU.
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "../core/auto_detail.h"
#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

namespace {

// Back faces of a closed convex shape are always hidden behind its front faces when the eye
// is outside it and nothing of it is clipped by the near plane; then culling them changes no
// pixel (up to depth ties on the silhouette) and halves the triangles the rasteriser sets up.
bool backFacesHidden(const glm::mat4& objectToEye, float boundRadius, bool isBox) {
  const auto& s = ctx().state;
  glm::mat3 m3(objectToEye);
  float det = glm::determinant(m3);
  if (!(det > 0)) return false;  // mirrored or flat: the winding flips, keep both sides
  // Bounding sphere in eye space and the near plane (row 3 + row 2 of the projection).
  glm::vec3 c(objectToEye[3]);
  float stretch = std::sqrt(std::fmax(glm::dot(m3[0], m3[0]), std::fmax(glm::dot(m3[1], m3[1]), glm::dot(m3[2], m3[2]))));
  float r = boundRadius * stretch;
  glm::mat4 pt = glm::transpose(s.projection);
  glm::vec4 nearPlane = pt[3] + pt[2];
  float nlen = glm::length(glm::vec3(nearPlane));
  if (!(nlen > 0)) return false;
  float dist = (glm::dot(glm::vec3(nearPlane), c) + nearPlane.w) / nlen;
  if (!(dist > r * 1.001f)) return false;
  if (s.orthographic) return true;  // parallel rays: the front faces always cover the back
  glm::vec3 eye = glm::vec3(glm::inverse(objectToEye) * glm::vec4(0, 0, 0, 1));
  if (isBox) return std::fmax(std::fabs(eye.x), std::fmax(std::fabs(eye.y), std::fabs(eye.z))) > 0.5001f;
  return glm::length(eye) > 1.0001f;  // the mesh is inscribed in the unit sphere
}

void submit(const p3d::Mesh& mesh, const glm::mat4& objectToEye, const glm::mat3& normals,
            float boundRadius, bool isBox) {
  auto& c = ctx();
  const auto& m = c.state.material;
  if (!m.hasFill && !m.hasStroke) return;
  p3d::DrawCall dc;
  dc.mesh = m.shadingMethod == p3d::ShadingMethod::Flat ? &p3d::flatMesh(mesh) : &mesh;
  dc.strokeMesh = &mesh;
  dc.modelview = objectToEye;
  dc.normalMatrix = normals;
  dc.projection = c.state.projection;
  dc.material = m;
  dc.lights = c.state.lights;
  dc.cullBackFaces = m.hasFill && m.fill.a >= 1 && backFacesHidden(objectToEye, boundRadius, isBox);
  dc.depthTest = c.state.depthTest;
  dc.depthWrite = c.state.depthMask;
  c.draw(dc);
}

}  // namespace

void sphereDetail(int res) { sphereDetail(res, res); }
void sphereDetail(int ures, int vres) {
  // Processing clamps silently to ures >= 3, vres >= 2. Above 720 the 0.5-degree table has no
  // new angles (columns repeat, triangles degenerate), and the mesh grows as ures * vres.
  constexpr int kMaxDetail = 720;
  p3d::SphereDetail d = p3d::clampSphereDetail(ures, vres);
  if (d.u > kMaxDetail || d.v > kMaxDetail) {
    p3d::warnOnce("sphereDetail:max", "sphereDetail(" + std::to_string(ures) + ", " + std::to_string(vres) +
                                          "): more than 720 gives no new angles; using " +
                                          std::to_string(std::min(d.u, kMaxDetail)) + ", " +
                                          std::to_string(std::min(d.v, kMaxDetail)));
    d.u = std::min(d.u, kMaxDetail);
    d.v = std::min(d.v, kMaxDetail);
  }
  ctx().state.sphereU = d.u;
  ctx().state.sphereV = d.v;
  ctx().state.sphereAutoTarget = 0;  // a fixed detail ends sphereDetailAuto()
}

void sphere(float r) {
  auto& s = ctx().state;
  const bool autoDetail = s.sphereAutoTarget > 0;
  if (!autoDetail && (s.sphereU < 3 || s.sphereV < 2)) sphereDetail(30);  // Processing's lazy default
  if (!std::isfinite(r)) {
    p3d::warnOnce("sphere:radius", "sphere(" + std::to_string(r) + "): the radius must be a finite number; not drawn");
    return;
  }
  if (r == 0) return;  // every vertex at the centre: nothing to see
  int u = s.sphereU, v = s.sphereV;
  if (autoDetail) {  // extension: see sphere_auto.cpp
    u = v = p3d::sphereAutoDetailFor(r);
    p3d::setLastAutoSphereDetail(u);
  }
  const p3d::Mesh& mesh = p3d::sphereMesh(u, v);
  // Positions scale by r; normals use the modelview alone (Processing sets them unscaled, so a
  // negative radius mirrors the mesh and its winding and the lit side stays outside).
  glm::mat4 objectToEye = glm::scale(s.modelview, glm::vec3(r));
  submit(mesh, objectToEye, p3d::normalMatrix(s.modelview), 1.0f, false);
}

void box(float size) { box(size, size, size); }
void box(float w, float h, float d) {
  auto& s = ctx().state;
  if (!std::isfinite(w) || !std::isfinite(h) || !std::isfinite(d)) {
    p3d::warnOnce("box:size", "box(): the size must be finite numbers; not drawn");
    return;
  }
  glm::mat4 objectToEye = glm::scale(s.modelview, glm::vec3(w, h, d));
  // addBox flips each face normal by the sign of its dimension, so normals point outwards.
  auto sgn = [](float v) { return v < 0 ? -1.0f : 1.0f; };
  glm::mat3 normals = p3d::normalMatrix(s.modelview) * glm::mat3(glm::scale(glm::mat4(1), glm::vec3(sgn(w), sgn(h), sgn(d))));
  submit(p3d::boxMesh(), objectToEye, normals, 0.8660254f, true);
}
