// processing/PVector.h - Processing's PVector: a 2D or 3D vector of floats.
//
// Included by processing.h; a sketch never includes it itself. Every method and formula is
// PVector.java's (Processing 4), in float arithmetic as there. Two differences from Java:
//   - a PVector is a value, not a reference: `PVector b = a;` copies (Java's `a.copy()`),
//     and passing one to a function passes a copy unless the parameter is `PVector&`;
//   - the static forms are called with `::`: PVector::sub(a, b), PVector::fromAngle(PI).
// Methods that change the vector return it (PVector&), so chains work: v.add(w).mult(2).
#pragma once
#include <string>

class PVector {
 public:
  float x = 0, y = 0, z = 0;

  PVector() = default;
  PVector(float x, float y) : x(x), y(y), z(0) {}
  PVector(float x, float y, float z) : x(x), y(y), z(z) {}

  PVector& set(float x, float y);  // z = 0, as in Java
  PVector& set(float x, float y, float z);
  PVector& set(const PVector& v);
  PVector& set(const float* source, int length);  // the first 2 or 3 numbers
  PVector copy() const { return *this; }
  PVector get() const { return *this; }  // (deprecated in Processing: use copy())

  float mag() const;
  float magSq() const;
  PVector& add(const PVector& v);
  PVector& add(float x, float y);  // z unchanged
  PVector& add(float x, float y, float z);
  PVector& sub(const PVector& v);
  PVector& sub(float x, float y);
  PVector& sub(float x, float y, float z);
  PVector& mult(float n);
  PVector& div(float n);
  float dist(const PVector& v) const;
  float dot(const PVector& v) const;
  float dot(float x, float y, float z) const;
  PVector cross(const PVector& v) const;
  PVector& normalize();                 // a zero vector stays zero
  PVector& normalize(PVector& target) const;  // the unit vector into target; `this` unchanged
  PVector& limit(float max);
  PVector& setMag(float len);
  PVector& setMag(PVector& target, float len) const;  // into target; `this` unchanged
  float heading() const;                // atan2(y, x)
  float heading2D() const { return heading(); }
  PVector& setHeading(float angle);
  PVector& rotate(float theta);         // in the x-y plane
  PVector& lerp(const PVector& v, float amt);
  PVector& lerp(float x, float y, float z, float amt);
  const float* array() const { return &x; }  // x, y, z in a row
  std::string toString() const;         // "[ 1.0, 2.0, 0.0 ]", numbers as Java prints floats
  bool equals(const PVector& v) const { return x == v.x && y == v.y && z == v.z; }
  bool operator==(const PVector& v) const { return equals(v); }
  bool operator!=(const PVector& v) const { return !equals(v); }

  // The static forms (Java: PVector.add(a, b)); the optional target receives the result too.
  static PVector add(const PVector& v1, const PVector& v2);
  static PVector& add(const PVector& v1, const PVector& v2, PVector& target);
  static PVector sub(const PVector& v1, const PVector& v2);
  static PVector& sub(const PVector& v1, const PVector& v2, PVector& target);
  static PVector mult(const PVector& v, float n);
  static PVector& mult(const PVector& v, float n, PVector& target);
  static PVector div(const PVector& v, float n);
  static PVector& div(const PVector& v, float n, PVector& target);
  static float dist(const PVector& v1, const PVector& v2);
  static float dot(const PVector& v1, const PVector& v2);
  static PVector cross(const PVector& v1, const PVector& v2);
  static PVector& cross(const PVector& v1, const PVector& v2, PVector& target);
  static PVector lerp(const PVector& v1, const PVector& v2, float amt);
  static float angleBetween(const PVector& v1, const PVector& v2);  // 0..PI; 0 if either is zero
  static PVector fromAngle(float angle);                    // (cos, sin, 0)
  static PVector& fromAngle(float angle, PVector& target);
  // Unit vectors in random directions, from the sketch's random() (so randomSeed() repeats
  // them; Java's PVector.random2D() without `this` uses Math.random(), which cannot be seeded).
  static PVector random2D();
  static PVector& random2D(PVector& target);
  static PVector random3D();
  static PVector& random3D(PVector& target);
};
