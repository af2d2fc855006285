// scene_configs.h - the 87 sphere scenes the renderer comparison draws with both renderers
// (test_renderers.cpp): sphere details from 3 to 200 (and uneven ures x vres), every shading
// method, every specular model, light directions from five mouse positions, sizes and places
// on screen, perspective and ortho. Shared by the test sketch (renderer_scenes.cpp) and the test.
#pragma once
#include <cstdio>
#include <string>

namespace scenes {

struct Config {
  int ures, vres;
  int method;         // 0 flat, 1 Gouraud, 2 Phong (Processing's FLAT_SHADING... order)
  int model;          // specularModel 0..5
  int mouseX, mouseY; // the light direction, as ambient.pde maps the mouse
  float x, y, radius; // where the sphere is
  bool ortho;
};

inline constexpr int kDetails[][2] = {{3, 3},   {4, 4},     {5, 5},   {6, 6},   {7, 7},   {8, 8},
                                      {9, 9},   {10, 10},   {12, 12}, {15, 15}, {16, 16}, {20, 20},
                                      {24, 24}, {30, 30},   {32, 32}, {40, 40}, {50, 50}, {64, 64},
                                      {80, 80}, {100, 100}, {128, 128}, {150, 150}, {200, 200},
                                      {3, 2},   {7, 3},     {40, 12}, {12, 40}, {200, 50}, {17, 90}};
inline constexpr int kDetailCount = int(sizeof kDetails / sizeof kDetails[0]);
inline constexpr int kMice[][2] = {{0, 0}, {399, 0}, {200, 150}, {0, 299}, {399, 299}, {100, 225}};
inline constexpr int kConfigCount = 3 * kDetailCount;  // every detail under every method

inline Config config(int c) {
  Config k{};
  const int d = c % kDetailCount;
  k.ures = kDetails[d][0];
  k.vres = kDetails[d][1];
  k.method = (c / kDetailCount + d) % 3;
  k.model = c % 6;
  const auto& m = kMice[c % 6];
  k.mouseX = m[0];
  k.mouseY = m[1];
  const float places[][3] = {{200, 150, 100}, {100, 150, 60}, {300, 150, 60}, {90, 80, 45}, {320, 220, 70}, {200, 150, 140}};
  const auto& p = places[(c / 2) % 6];
  k.x = p[0];
  k.y = p[1];
  k.radius = p[2];
  k.ortho = c % 7 == 5;
  return k;
}

inline std::string describe(const Config& k) {
  static const char* methods[] = {"FLAT", "GOURAUD", "PHONG"};
  char b[200];
  std::snprintf(b, sizeof b, "sphereDetail(%d, %d) %s specularModel %d mouse (%d,%d) sphere %.0f at (%.0f,%.0f)%s", k.ures,
                k.vres, methods[k.method], k.model, k.mouseX, k.mouseY, k.radius, k.x, k.y, k.ortho ? " ortho" : "");
  return b;
}

}  // namespace scenes
