// color.cpp - see color.h. Each function follows its Java original line by line.
#include "color.h"

#include <cmath>
#include <limits>

namespace p3d {

namespace {

uint32_t pack(int a, int r, int g, int b) {
  return (uint32_t(a) << 24) | (uint32_t(r) << 16) | (uint32_t(g) << 8) | uint32_t(b);
}

void finish(CalcColor& c) {
  c.argb = pack(javaInt(c.a * 255) & 0xFF, javaInt(255 * c.r) & 0xFF, javaInt(255 * c.g) & 0xFF,
                javaInt(255 * c.b) & 0xFF);
}

float clampTo(float v, float max) {
  if (v > max) v = max;
  if (v < 0) v = 0;
  return v == v ? v : 0;  // NaN: 0
}

}  // namespace

void ColorMode::set(int m, float mx, float my, float mz, float ma) {
  mode = m;
  x = mx, y = my, z = mz, a = ma;
  scale = (ma != 1) || (mx != my) || (my != mz) || (mz != ma);  // PGraphics.colorMode
}

CalcColor colorCalc(const ColorMode& m, float gray, float alpha) {
  gray = clampTo(gray, m.x);
  alpha = clampTo(alpha, m.a);
  CalcColor c;
  c.r = m.scale ? (gray / m.x) : gray;
  c.g = c.r;
  c.b = c.r;
  c.a = m.scale ? (alpha / m.a) : alpha;
  finish(c);
  return c;
}

CalcColor colorCalc(const ColorMode& m, float x, float y, float z, float a) {
  x = clampTo(x, m.x);
  y = clampTo(y, m.y);
  z = clampTo(z, m.z);
  a = clampTo(a, m.a);
  CalcColor c;
  if (m.mode == kHSB) {
    x /= m.x;  // h
    y /= m.y;  // s
    z /= m.z;  // b
    c.a = m.scale ? (a / m.a) : a;
    if (y == 0) {  // saturation 0: grey
      c.r = c.g = c.b = z;
    } else {
      float which = (x - float(int(x))) * 6.0f;
      float f = which - float(int(which));
      float p = z * (1.0f - y);
      float q = z * (1.0f - y * f);
      float t = z * (1.0f - (y * (1.0f - f)));
      switch (int(which)) {
        case 0: c.r = z, c.g = t, c.b = p; break;
        case 1: c.r = q, c.g = z, c.b = p; break;
        case 2: c.r = p, c.g = z, c.b = t; break;
        case 3: c.r = p, c.g = q, c.b = z; break;
        case 4: c.r = t, c.g = p, c.b = z; break;
        case 5: c.r = z, c.g = p, c.b = q; break;
        default: c.r = c.g = c.b = 0; break;  // (h = max gives which = 0: unreachable)
      }
    }
  } else if (m.scale) {
    c.r = x / m.x, c.g = y / m.y, c.b = z / m.z, c.a = a / m.a;
  } else {
    c.r = x, c.g = y, c.b = z, c.a = a;
  }
  finish(c);
  return c;
}

CalcColor colorCalcARGB(const ColorMode& m, uint32_t argb, float alpha) {
  CalcColor c;
  int ai;
  if (alpha == m.a) {
    ai = int(argb >> 24);
    c.argb = argb;
  } else {
    float k = alpha / m.a;
    k = k < 0 ? 0 : (k > 1 ? 1 : (k == k ? k : 0));  // PApplet.constrain (NaN: 0)
    ai = javaInt(float(argb >> 24) * k);
    c.argb = (uint32_t(ai) << 24) | (argb & 0xFFFFFFu);
  }
  c.a = float(ai) / 255.0f;
  c.r = float((argb >> 16) & 0xFF) / 255.0f;
  c.g = float((argb >> 8) & 0xFF) / 255.0f;
  c.b = float(argb & 0xFF) / 255.0f;
  return c;
}

bool wholeIsGray(const ColorMode& m, int32_t rgb) {
  return (uint32_t(rgb) & 0xFF000000u) == 0 && float(rgb) <= m.x;
}

CalcColor colorCalcWhole(const ColorMode& m, int32_t rgb, float alpha) {
  if (wholeIsGray(m, rgb)) return colorCalc(m, float(rgb), alpha);
  return colorCalcARGB(m, uint32_t(rgb), alpha);
}

void rgbToHsb(int r, int g, int b, float hsb[3]) {
  int cmax = (r > g) ? r : g;
  if (b > cmax) cmax = b;
  int cmin = (r < g) ? r : g;
  if (b < cmin) cmin = b;
  float hue, saturation;
  const float brightness = float(cmax) / 255.0f;
  if (cmax != 0) saturation = float(cmax - cmin) / float(cmax);
  else saturation = 0;
  if (saturation == 0) {
    hue = 0;
  } else {
    float redc = float(cmax - r) / float(cmax - cmin);
    float greenc = float(cmax - g) / float(cmax - cmin);
    float bluec = float(cmax - b) / float(cmax - cmin);
    if (r == cmax) hue = bluec - greenc;
    else if (g == cmax) hue = 2.0f + redc - bluec;
    else hue = 4.0f + greenc - redc;
    hue = hue / 6.0f;
    if (hue < 0) hue = hue + 1.0f;
  }
  hsb[0] = hue;
  hsb[1] = saturation;
  hsb[2] = brightness;
}

uint32_t hsbToRgb(float hue, float saturation, float brightness) {
  int r = 0, g = 0, b = 0;
  auto level = [](float v) { return javaInt(v * 255.0f + 0.5f); };
  if (saturation == 0) {
    r = g = b = level(brightness);
  } else {
    float h = (hue - std::floor(hue)) * 6.0f;
    float f = h - std::floor(h);
    float p = brightness * (1.0f - saturation);
    float q = brightness * (1.0f - saturation * f);
    float t = brightness * (1.0f - (saturation * (1.0f - f)));
    switch (javaInt(h)) {
      case 0: r = level(brightness), g = level(t), b = level(p); break;
      case 1: r = level(q), g = level(brightness), b = level(p); break;
      case 2: r = level(p), g = level(brightness), b = level(t); break;
      case 3: r = level(p), g = level(q), b = level(brightness); break;
      case 4: r = level(t), g = level(p), b = level(brightness); break;
      case 5: r = level(brightness), g = level(p), b = level(q); break;
      default: break;
    }
  }
  return 0xFF000000u | (uint32_t(r & 0xFF) << 16) | (uint32_t(g & 0xFF) << 8) | uint32_t(b & 0xFF);
}

int javaInt(float v) {
  if (!(v == v)) return 0;
  if (v >= 2147483647.0f) return std::numeric_limits<int>::max();
  if (v <= -2147483648.0f) return std::numeric_limits<int>::min();
  return int(v);
}

int javaRound(float x) {
  if (!(x == x)) return 0;
  float f = std::floor(x);
  double r = double(f) + ((x - f) >= 0.5f ? 1.0 : 0.0);  // x - floor(x) is exact in float
  if (r >= 2147483647.0) return std::numeric_limits<int>::max();
  if (r <= -2147483648.0) return std::numeric_limits<int>::min();
  return int(r);
}

uint32_t lerpColor(uint32_t c1, uint32_t c2, float amt, int mode) {
  if (amt < 0) amt = 0;
  if (amt > 1) amt = 1;
  if (!(amt == amt)) amt = 0;
  auto ch = [](uint32_t c, int shift) { return float((c >> shift) & 0xFF); };
  auto mix = [&](float a, float b) { return javaRound(a + (b - a) * amt); };
  if (mode == kHSB) {
    float h1[3], h2[3];
    int alfa = mix(ch(c1, 24), ch(c2, 24));
    rgbToHsb(int(ch(c1, 16)), int(ch(c1, 8)), int(ch(c1, 0)), h1);
    rgbToHsb(int(ch(c2, 16)), int(ch(c2, 8)), int(ch(c2, 0)), h2);
    auto lerp = [&](float a, float b) { return a + (b - a) * amt; };  // PApplet.lerp
    uint32_t rgb = hsbToRgb(lerp(h1[0], h2[0]), lerp(h1[1], h2[1]), lerp(h1[2], h2[2]));
    return (uint32_t(alfa) << 24) | (rgb & 0xFFFFFFu);
  }
  return (uint32_t(mix(ch(c1, 24), ch(c2, 24))) << 24) | (uint32_t(mix(ch(c1, 16), ch(c2, 16))) << 16) |
         (uint32_t(mix(ch(c1, 8), ch(c2, 8))) << 8) | uint32_t(mix(ch(c1, 0), ch(c2, 0)));
}

}  // namespace p3d
