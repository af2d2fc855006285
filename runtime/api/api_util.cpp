// api_util.cpp - see api_util.h.
#include "api_util.h"

#include <cmath>
#include <cstdio>

#include "../core/context.h"
#include "../core/message.h"

namespace p3d::api {

std::string num(float v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", double(v));
  return b;
}

std::string args(std::initializer_list<float> v) {
  std::string s;
  for (float f : v) s += (s.empty() ? "" : ", ") + num(f);
  return s;
}

bool finiteArgs(const char* call, std::initializer_list<float> v) {
  for (float f : v)
    if (!std::isfinite(f)) {
      warnOnce(std::string(call) + ":nonfinite",
               std::string(call) + "(" + args(v) + "): the values must be finite numbers; not drawn");
      return false;
    }
  return true;
}

namespace {

const ColorMode& mode() { return ctx().state.colorMode; }

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", v);
  return b;
}

std::string argText(const GrayOrColor& v) {
  return v.isWhole ? (v.bits < 0 || v.bits > 0xFFFF ? hex(uint32_t(v.bits)) : std::to_string(v.bits)) : num(v.level);
}

void nanCheck(const char* call, std::initializer_list<float> values, const std::string& shown) {
  for (float f : values)
    if (std::isnan(f)) {
      warnOnce(std::string(call) + ":nan",
               std::string(call) + "(" + shown + "): colour values must be numbers; NaN counts as 0");
      return;
    }
}

// The two surprises of Processing's rule for one whole number, said once each.
void wholeCheck(const char* call, const GrayOrColor& v) {
  if (!v.isWhole) return;
  const uint32_t bits = uint32_t(v.bits);
  const bool gray = wholeIsGray(mode(), v.bits);
  if (!gray && (bits & 0xFF000000u) == 0 && !v.isColor)
    warnOnce(std::string(call) + ":packed",
             std::string(call) + "(" + argText(v) + "): a whole number above the colorMode() maximum (" +
                 num(mode().x) + ") is a packed colour " + hex(bits) +
                 " with alpha 0, which draws nothing (Processing's rule); write " + call + "(" +
                 num(float(v.bits)) + ".0) for a grey level, or a hex colour 0xFFRRGGBB");
  if (gray && v.isColor && bits != 0xFF000000u)
    warnOnce(std::string(call) + ":grayColor",
             std::string(call) + "(" + hex(bits) + "): this color has alpha 0, and Processing's rule reads such a "
                 "small value as the grey level " + std::to_string(v.bits) +
                 "; to draw with a transparent colour give the alpha separately, e.g. " + call + "(r, g, b, 0)");
}

}  // namespace

namespace {
CalcColor single(const char* call, const GrayOrColor& v, float alpha, const std::string& shown) {
  nanCheck(call, {v.level, alpha}, shown);
  wholeCheck(call, v);
  if (v.isWhole) return colorCalcWhole(mode(), v.bits, alpha);
  return colorCalc(mode(), v.level, alpha);
}
}  // namespace

CalcColor colorOf(const char* call, GrayOrColor v) { return single(call, v, mode().a, argText(v)); }

CalcColor colorOf(const char* call, GrayOrColor v, float alpha) {
  return single(call, v, alpha, argText(v) + ", " + num(alpha));
}

CalcColor colorOf(const char* call, float v1, float v2, float v3) { return colorOf(call, v1, v2, v3, mode().a); }

CalcColor colorOf(const char* call, float v1, float v2, float v3, float alpha) {
  nanCheck(call, {v1, v2, v3, alpha}, args({v1, v2, v3, alpha}));
  return colorCalc(mode(), v1, v2, v3, alpha);
}

}  // namespace p3d::api
