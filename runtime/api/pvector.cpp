// pvector.cpp - PVector (Processing's "Math: PVector"), PVector.java's formulas in float
// arithmetic in the same order (Math.sqrt/atan2/acos in double where Java uses them).
#include <cmath>
#include <string>

#include "processing.h"

PVector& PVector::set(float nx, float ny) { x = nx, y = ny, z = 0; return *this; }
PVector& PVector::set(float nx, float ny, float nz) { x = nx, y = ny, z = nz; return *this; }
PVector& PVector::set(const PVector& v) { return set(v.x, v.y, v.z); }
PVector& PVector::set(const float* s, int length) {
  if (length >= 2) x = s[0], y = s[1];
  z = length >= 3 ? s[2] : 0;
  return *this;
}

float PVector::mag() const { return float(std::sqrt(double(x * x + y * y + z * z))); }
float PVector::magSq() const { return x * x + y * y + z * z; }
PVector& PVector::add(const PVector& v) { x += v.x, y += v.y, z += v.z; return *this; }
PVector& PVector::add(float dx, float dy) { x += dx, y += dy; return *this; }
PVector& PVector::add(float dx, float dy, float dz) { x += dx, y += dy, z += dz; return *this; }
PVector& PVector::sub(const PVector& v) { x -= v.x, y -= v.y, z -= v.z; return *this; }
PVector& PVector::sub(float dx, float dy) { x -= dx, y -= dy; return *this; }
PVector& PVector::sub(float dx, float dy, float dz) { x -= dx, y -= dy, z -= dz; return *this; }
PVector& PVector::mult(float n) { x *= n, y *= n, z *= n; return *this; }
PVector& PVector::div(float n) { x /= n, y /= n, z /= n; return *this; }
float PVector::dist(const PVector& v) const { return PVector::dist(*this, v); }
float PVector::dot(const PVector& v) const { return x * v.x + y * v.y + z * v.z; }
float PVector::dot(float vx, float vy, float vz) const { return x * vx + y * vy + z * vz; }
PVector PVector::cross(const PVector& v) const { return PVector::cross(*this, v); }

PVector& PVector::normalize() {
  float m = mag();
  if (m != 0 && m != 1) div(m);
  return *this;
}

PVector& PVector::normalize(PVector& target) const {
  float m = mag();
  if (m > 0) target.set(x / m, y / m, z / m);
  else target.set(x, y, z);
  return target;
}

PVector& PVector::limit(float max) {
  if (magSq() > max * max) {
    normalize();
    mult(max);
  }
  return *this;
}

PVector& PVector::setMag(float len) {
  normalize();
  return mult(len);
}

PVector& PVector::setMag(PVector& target, float len) const {
  normalize(target);
  return target.mult(len);
}

float PVector::heading() const { return float(std::atan2(double(y), double(x))); }

PVector& PVector::setHeading(float angle) {
  float m = mag();
  x = float(double(m) * std::cos(double(angle)));
  y = float(double(m) * std::sin(double(angle)));
  return *this;
}

PVector& PVector::rotate(float theta) {
  // PApplet.cos/sin: (float) Math.cos/sin of the float angle.
  const float c = float(std::cos(double(theta))), s = float(std::sin(double(theta)));
  float temp = x;
  x = x * c - y * s;
  y = temp * s + y * c;
  return *this;
}

PVector& PVector::lerp(const PVector& v, float amt) { return lerp(v.x, v.y, v.z, amt); }
PVector& PVector::lerp(float vx, float vy, float vz, float amt) {
  x = ::lerp(x, vx, amt);
  y = ::lerp(y, vy, amt);
  z = ::lerp(z, vz, amt);
  return *this;
}

std::string PVector::toString() const { return "[ " + str(x) + ", " + str(y) + ", " + str(z) + " ]"; }

PVector PVector::add(const PVector& a, const PVector& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
PVector& PVector::add(const PVector& a, const PVector& b, PVector& t) { return t.set(a.x + b.x, a.y + b.y, a.z + b.z); }
PVector PVector::sub(const PVector& a, const PVector& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
PVector& PVector::sub(const PVector& a, const PVector& b, PVector& t) { return t.set(a.x - b.x, a.y - b.y, a.z - b.z); }
PVector PVector::mult(const PVector& v, float n) { return {v.x * n, v.y * n, v.z * n}; }
PVector& PVector::mult(const PVector& v, float n, PVector& t) { return t.set(v.x * n, v.y * n, v.z * n); }
PVector PVector::div(const PVector& v, float n) { return {v.x / n, v.y / n, v.z / n}; }
PVector& PVector::div(const PVector& v, float n, PVector& t) { return t.set(v.x / n, v.y / n, v.z / n); }

float PVector::dist(const PVector& a, const PVector& b) {
  float dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return float(std::sqrt(double(dx * dx + dy * dy + dz * dz)));
}

float PVector::dot(const PVector& a, const PVector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

PVector PVector::cross(const PVector& a, const PVector& b) {
  PVector t;
  return cross(a, b, t);
}

PVector& PVector::cross(const PVector& a, const PVector& b, PVector& t) {
  float cx = a.y * b.z - b.y * a.z;
  float cy = a.z * b.x - b.z * a.x;
  float cz = a.x * b.y - b.x * a.y;
  return t.set(cx, cy, cz);
}

PVector PVector::lerp(const PVector& a, const PVector& b, float amt) {
  PVector v = a;
  v.lerp(b, amt);
  return v;
}

float PVector::angleBetween(const PVector& a, const PVector& b) {
  // Zero vectors give 0 rather than NaN; rounding can push the cosine past +-1.
  if (a.x == 0 && a.y == 0 && a.z == 0) return 0.0f;
  if (b.x == 0 && b.y == 0 && b.z == 0) return 0.0f;
  double dot = a.x * b.x + a.y * b.y + a.z * b.z;  // float products and sums, as in Java
  double amag = std::sqrt(double(a.x * a.x + a.y * a.y + a.z * a.z));
  double bmag = std::sqrt(double(b.x * b.x + b.y * b.y + b.z * b.z));
  double amt = dot / (amag * bmag);
  if (amt <= -1) return PI;
  if (amt >= 1) return 0;
  return float(std::acos(amt));
}

PVector PVector::fromAngle(float angle) {
  PVector t;
  return fromAngle(angle, t);
}
PVector& PVector::fromAngle(float angle, PVector& t) {
  return t.set(float(std::cos(double(angle))), float(std::sin(double(angle))), 0);
}

// PVector.random2D(target, parent) / random3D(target, parent) with the sketch as the parent.
PVector PVector::random2D() {
  PVector t;
  return random2D(t);
}
PVector& PVector::random2D(PVector& t) { return fromAngle(random(TAU), t); }
PVector PVector::random3D() {
  PVector t;
  return random3D(t);
}
PVector& PVector::random3D(PVector& t) {
  float angle = random(TWO_PI);
  float vz = random(-1, 1);
  float vx = float(std::sqrt(double(1 - vz * vz)) * std::cos(double(angle)));
  float vy = float(std::sqrt(double(1 - vz * vz)) * std::sin(double(angle)));
  return t.set(vx, vy, vz);
}
