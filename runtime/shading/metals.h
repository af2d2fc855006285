// metals.h - complex refractive indices n + ik of the five metals of the chapter's figure 13.5
// (Fe, Al, Au, Ag, Cu) at 650 / 550 / 450 nm, used as the R, G, B channels.
//
// Sources: Al, Au, Ag, Cu are pbrt-v4's tables
// (src/pbrt/util/spectrum.cpp, metal-X-eta / metal-X-k, linearly interpolated); Fe is Johnson &
// Christy, PRB 9, 5056 (1974) via the refractiveindex.info database (pbrt-v4 has no iron).
// F0 = ((n-1)^2 + k^2) / ((n+1)^2 + k^2) is the reflectance at a single wavelength per channel,
// not a CIE-weighted RGB. Iron data vary strongly with the sample: keep Fe labelled "J&C 1974".
#pragma once

#include <cctype>
#include <string_view>

namespace p3d::brdf {

struct MetalPreset {
  const char* symbol;  // "Fe"
  const char* name;    // "iron"
  const char* source;  // where the numbers come from
  double n[3];         // real part of the index at 650, 550, 450 nm (R, G, B)
  double k[3];         // extinction coefficient at 650, 550, 450 nm
};

inline constexpr double kMetalWavelengthsNm[3] = {650.0, 550.0, 450.0};

inline constexpr MetalPreset kMetals[5] = {
    {"Fe", "iron", "Johnson & Christy 1974", {2.91143, 2.9497, 2.5845}, {3.08929, 2.93182, 2.767}},
    {"Al", "aluminium", "pbrt-v4", {1.47477, 0.958569, 0.617953}, {7.79411, 6.68697, 5.46942}},
    {"Au", "gold", "pbrt-v4", {0.16779, 0.350409, 1.50846}, {3.13782, 2.71406, 1.87885}},
    {"Ag", "silver", "pbrt-v4", {0.13941, 0.124777, 0.151691}, {4.12877, 3.3396, 2.47042}},
    {"Cu", "copper", "pbrt-v4", {0.216561, 0.958162, 1.16581}, {3.63774, 2.57706, 2.39386}},
};

namespace detail {
inline bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}
}  // namespace detail

// The preset whose symbol or English name matches `key`, ignoring case ("Fe", "fe", "IRON",
// "aluminium" or "aluminum", ...); nullptr when there is none.
inline const MetalPreset* findMetal(std::string_view key) {
  for (const MetalPreset& m : kMetals)
    if (detail::equalsIgnoreCase(key, m.symbol) || detail::equalsIgnoreCase(key, m.name))
      return &m;
  if (detail::equalsIgnoreCase(key, "aluminum")) return &kMetals[1];
  return nullptr;
}

}  // namespace p3d::brdf
