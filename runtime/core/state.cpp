#include "state.h"

#include <algorithm>
#include <cmath>

namespace p3d {

float quantize8(float v) { return colorCalc(ColorMode{}, v, 255).r8(); }

float lightChannel(float v) { return colorCalc(ColorMode{}, v, 255).r; }

void State::resize(int w, int h) {
  width = w;
  height = h;
  setDefaultPerspective();
  setDefaultCamera();
  modelview = camera;
}

void State::beginFrame() {
  modelview = camera;
  matrixStack.clear();
  lights = LightSet{};
  currentFalloff = {1, 0, 0};
  currentLightSpecular = {0, 0, 0};
  normal = {0, 0, 1};     // PGraphicsOpenGL.setGLSettings
  shape.reset();  // a beginShape() left open by the last frame is dropped
}

void State::setCamera(glm::vec3 eye, glm::vec3 center, glm::vec3 up) {
  // PGraphicsOpenGL.camera(9 args): z = normalize(eye - center), x = up x z, y = z x x.
  glm::vec3 z = eye - center;
  float zl = glm::length(z);
  if (zl > 0) z /= zl;
  glm::vec3 x = glm::cross(up, z);
  float xl = glm::length(x);
  if (xl > 0) x /= xl;
  glm::vec3 y = glm::cross(z, x);
  glm::mat4 m(1);
  // rows x, y, z (glm is column-major: m[col][row])
  for (int c = 0; c < 3; c++) {
    m[c][0] = x[c];
    m[c][1] = y[c];
    m[c][2] = z[c];
  }
  m = m * glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                    glm::vec4(-eye, 1));
  camera = m;
  modelview = m;
}

void State::setDefaultCamera() {
  setCamera({width / 2.0f, height / 2.0f, cameraZ}, {width / 2.0f, height / 2.0f, 0}, {0, 1, 0});
}

void State::setPerspective(float fovy, float aspect, float zNear, float zFar) {
  // frustum(-ymax*a, ymax*a, -ymax, ymax, n, f) with ymax = n * tan(fov/2); y flipped.
  float ymax = zNear * std::tan(fovy / 2.0f);
  float ymin = -ymax, xmin = ymin * aspect, xmax = ymax * aspect;
  float n2 = 2 * zNear, w = xmax - xmin, h = ymax - ymin, d = zFar - zNear;
  glm::mat4 p(0);
  p[0][0] = n2 / w;
  p[1][1] = -n2 / h;  // the only difference from glFrustum: world y-down shows y-down
  p[2][0] = (xmax + xmin) / w;
  p[2][1] = (ymax + ymin) / h;
  p[2][2] = -(zFar + zNear) / d;
  p[2][3] = -1;
  p[3][2] = -(n2 * zFar) / d;
  projection = p;
  orthographic = false;
}

void State::setDefaultPerspective() {
  cameraFov = 60 * (float(3.14159265358979323846) / 180.0f);
  cameraZ = (height / 2.0f) / std::tan(cameraFov / 2.0f);
  cameraNear = cameraZ / 10.0f;
  cameraFar = cameraZ * 10.0f;
  setPerspective(cameraFov, float(width) / float(height), cameraNear, cameraFar);
}

void State::setOrtho(float l, float r, float b, float t, float n, float f) {
  float w = r - l, h = t - b, d = f - n;
  glm::mat4 p(1);
  p[0][0] = 2 / w;
  p[1][1] = -2 / h;  // y flipped, as in PGraphicsOpenGL.ortho
  p[2][2] = -2 / d;
  p[3][0] = -(r + l) / w;
  p[3][1] = -(t + b) / h;
  p[3][2] = -(f + n) / d;
  projection = p;
  orthographic = true;
}

bool State::addLight(const Light& light) {
  if (lights.count >= kMaxLights) return false;
  lights.light[lights.count++] = light;
  lights.enabled = true;
  return true;
}

glm::mat3 normalMatrix(const glm::mat4& m) {
  glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  // cof(A) = det(A) * A^-T; its columns are c1 x c2, c2 x c0, c0 x c1.
  glm::mat3 cof(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
  float det = glm::dot(c0, glm::cross(c1, c2));
  return det < 0 ? -cof : cof;
}

}  // namespace p3d
