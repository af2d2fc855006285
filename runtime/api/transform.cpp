// transform.cpp - the modelview stack, camera() and the projections.
#include <cmath>
#include <initializer_list>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "../core/context.h"
#include "../core/message.h"
#include "modelview.h"
#include "processing.h"

using p3d::ctx;

namespace {
constexpr size_t kMaxStack = 32;  // PGraphics.MATRIX_STACK_DEPTH
glm::mat4& mv() { return ctx().state.modelview; }

std::string args(std::initializer_list<float> v) {
  std::string s;
  for (float f : v) s += (s.empty() ? "" : ", ") + std::to_string(f);
  return s;
}

// A NaN or infinite argument would poison the modelview for the rest of the frame (every
// later shape and light would vanish or turn NaN), so the call is dropped with one message.
bool finiteArgs(const char* call, std::initializer_list<float> v) {
  for (float f : v)
    if (!std::isfinite(f)) {
      p3d::warnOnce(std::string(call) + ":nonfinite",
                    std::string(call) + "(" + args(v) + "): the values must be finite numbers; ignored");
      return false;
    }
  return true;
}
}  // namespace

bool p3d::setModelview(const char* call, const std::string& a, const glm::mat4& m) {
  for (int c = 0; c < 4; c++)
    for (int r = 0; r < 4; r++)
      if (!std::isfinite(m[c][r])) {
        p3d::warnOnce(std::string(call) + ":overflow",
                      std::string(call) + "(" + a + "): the transformation overflows the float range; ignored");
        return false;
      }
  mv() = m;
  return true;
}

void translate(float x, float y, float z) {
  if (!finiteArgs("translate", {x, y, z})) return;
  p3d::setModelview("translate", args({x, y, z}), glm::translate(mv(), glm::vec3(x, y, z)));
}
void rotate(float angle) { rotateZ(angle); }
void rotate(float angle, float x, float y, float z) {
  if (!finiteArgs("rotate", {angle, x, y, z})) return;
  glm::vec3 axis(x, y, z);
  float len = glm::length(axis);
  if (!(len > 0) || !std::isfinite(len)) {
    p3d::warnOnce("rotate:axis", "rotate(): the axis (" + std::to_string(x) + ", " + std::to_string(y) +
                                     ", " + std::to_string(z) + ") has no length; not rotating");
    return;
  }
  p3d::setModelview("rotate", args({angle, x, y, z}), glm::rotate(mv(), angle, axis / len));
}
void rotateX(float angle) {
  if (finiteArgs("rotateX", {angle})) p3d::setModelview("rotateX", args({angle}), glm::rotate(mv(), angle, glm::vec3(1, 0, 0)));
}
void rotateY(float angle) {
  if (finiteArgs("rotateY", {angle})) p3d::setModelview("rotateY", args({angle}), glm::rotate(mv(), angle, glm::vec3(0, 1, 0)));
}
void rotateZ(float angle) {
  if (finiteArgs("rotateZ", {angle})) p3d::setModelview("rotateZ", args({angle}), glm::rotate(mv(), angle, glm::vec3(0, 0, 1)));
}
void scale(float s) { scale(s, s, s); }
// scale(0) and negative scales are legal Processing: a flat or mirrored object (mirrored
// geometry winds the other way on screen, so P3D lights its outside as a back face).
void scale(float x, float y, float z) {
  if (finiteArgs("scale", {x, y, z})) p3d::setModelview("scale", args({x, y, z}), glm::scale(mv(), glm::vec3(x, y, z)));
}

void pushMatrix() {
  auto& st = ctx().state.matrixStack;
  if (st.size() >= kMaxStack) {
    p3d::warnOnce("pushMatrix:overflow", "pushMatrix(): too many calls (more than 32 without popMatrix()); ignored");
    return;
  }
  st.push_back(mv());
}

void popMatrix() {
  auto& st = ctx().state.matrixStack;
  if (st.empty()) {
    p3d::warnOnce("popMatrix:underflow", "popMatrix(): missing a pushMatrix() to go with it; ignored");
    return;
  }
  mv() = st.back();
  st.pop_back();
}

void resetMatrix() { mv() = glm::mat4(1); }

void camera() { ctx().state.setDefaultCamera(); }
void camera(float eyeX, float eyeY, float eyeZ, float centerX, float centerY, float centerZ,
            float upX, float upY, float upZ) {
  if (!finiteArgs("camera", {eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ})) return;
  glm::vec3 eye(eyeX, eyeY, eyeZ), center(centerX, centerY, centerZ), up(upX, upY, upZ);
  glm::vec3 z = eye - center;
  // Both degenerate cases leave no orthonormal frame (a zero axis): the view would collapse.
  if (!(glm::length(z) > 0)) {
    p3d::warnOnce("camera:eye", "camera(): the eye and the centre are the same point (" +
                                    args({eyeX, eyeY, eyeZ}) + "); ignored");
    return;
  }
  if (!(glm::length(glm::cross(up, z / glm::length(z))) > 1e-6f * glm::length(up))) {
    p3d::warnOnce("camera:up", "camera(): the up vector (" + args({upX, upY, upZ}) +
                                   ") has no length or is parallel to the view direction; ignored");
    return;
  }
  ctx().state.setCamera(eye, center, up);
}

void perspective() { ctx().state.setDefaultPerspective(); }
void perspective(float fovy, float aspect, float zNear, float zFar) {
  if (!finiteArgs("perspective", {fovy, aspect, zNear, zFar})) return;
  // A projection needs 0 < fovy < PI, aspect > 0 and 0 < near < far; anything else divides
  // by zero or turns the picture inside out.
  if (!(fovy > 0 && fovy < PI && aspect > 0 && zNear > 0 && zFar > zNear)) {
    p3d::warnOnce("perspective:range", "perspective(" + args({fovy, aspect, zNear, zFar}) +
                                           "): needs 0 < fovy < PI, aspect > 0 and 0 < near < far; ignored");
    return;
  }
  ctx().state.setPerspective(fovy, aspect, zNear, zFar);
}

void ortho() {
  auto& s = ctx().state;
  s.setOrtho(-s.width / 2.0f, s.width / 2.0f, -s.height / 2.0f, s.height / 2.0f, 0, s.cameraZ * 10);
}
void ortho(float left, float right, float bottom, float top) {
  ortho(left, right, bottom, top, 0, ctx().state.cameraZ * 10);
}
void ortho(float left, float right, float bottom, float top, float near, float far) {
  if (!finiteArgs("ortho", {left, right, bottom, top, near, far})) return;
  if (!(right != left && top != bottom && far != near)) {
    p3d::warnOnce("ortho:empty", "ortho(" + args({left, right, bottom, top, near, far}) +
                                     "): left/right, bottom/top and near/far must differ; ignored");
    return;
  }
  ctx().state.setOrtho(left, right, bottom, top, near, far);
}
