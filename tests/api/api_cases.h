// api_cases.h - the scenes of api_scene.cpp in frame order (frame N draws kApiCases[N - 1]),
// shared with test_api_pixels.cpp, which reads frame N's PNG for case N.
#pragma once
#include <string>

inline const char* const kApiCases[] = {
    "rect_unlit",      "rect_center",     "rect_corners",   "rect_radius",  "rect_lit",
    "square_stroke",   "rect_rounded",    "ellipse_unlit",  "ellipse_lit",  "circle_corner",
    "arc_pie",         "arc_negative",    "triangle",       "quad",         "hsb_fill",
    "rgb1_fill",       "hex_background",  "background_alpha", "hex_fill_alpha", "depth_default",
    "depth_disabled",  "depth_mask",      "pixels_gradient", "pixels_set_get", "bezier_fill",
    "depth_sort",      "depth_unsorted",
};
constexpr int kApiCaseCount = int(sizeof(kApiCases) / sizeof(kApiCases[0]));

inline std::string apiCaseName(int frame) {
  return frame >= 1 && frame <= kApiCaseCount ? kApiCases[frame - 1] : "";
}

inline int apiCaseFrame(const std::string& name) {
  for (int i = 0; i < kApiCaseCount; i++)
    if (name == kApiCases[i]) return i + 1;
  return 0;
}
