// transform.cpp - the modelview stack, camera() and the projections.
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "../core/context.h"
#include "../core/message.h"
#include "processing.h"

using p3d::ctx;

namespace {
constexpr size_t kMaxStack = 32;  // PGraphics.MATRIX_STACK_DEPTH
glm::mat4& mv() { return ctx().state.modelview; }
}  // namespace

void translate(float x, float y, float z) { mv() = glm::translate(mv(), glm::vec3(x, y, z)); }
void rotate(float angle) { rotateZ(angle); }
void rotate(float angle, float x, float y, float z) {
  glm::vec3 axis(x, y, z);
  float len = glm::length(axis);
  if (!(len > 0) || !std::isfinite(len)) {
    p3d::warnOnce("rotate:axis", "rotate(): the axis (" + std::to_string(x) + ", " + std::to_string(y) +
                                     ", " + std::to_string(z) + ") has no length; not rotating");
    return;
  }
  mv() = glm::rotate(mv(), angle, axis / len);
}
void rotateX(float angle) { mv() = glm::rotate(mv(), angle, glm::vec3(1, 0, 0)); }
void rotateY(float angle) { mv() = glm::rotate(mv(), angle, glm::vec3(0, 1, 0)); }
void rotateZ(float angle) { mv() = glm::rotate(mv(), angle, glm::vec3(0, 0, 1)); }
void scale(float s) { scale(s, s, s); }
void scale(float x, float y, float z) { mv() = glm::scale(mv(), glm::vec3(x, y, z)); }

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
  ctx().state.setCamera({eyeX, eyeY, eyeZ}, {centerX, centerY, centerZ}, {upX, upY, upZ});
}

void perspective() { ctx().state.setDefaultPerspective(); }
void perspective(float fovy, float aspect, float zNear, float zFar) {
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
  ctx().state.setOrtho(left, right, bottom, top, near, far);
}
