// software_gl.h - whether a window's GL is a software rasteriser (surface.h: the CPU renderer
// then draws, because it draws these scenes faster, and GL only shows its picture).
#pragma once
#include <algorithm>
#include <cctype>
#include <iterator>
#include <string>

namespace p3d {

// True when a GL_RENDERER string names a software rasteriser (case-insensitive substrings):
// Mesa's llvmpipe and softpipe (and its old swrast), Google's SwiftShader, and WSL's GL, which
// is Mesa's D3D12 driver on the "Microsoft Basic Render Driver" when there is no GPU.
inline bool isSoftwareGl(std::string glRenderer) {
  static const char* const kSoftware[] = {"llvmpipe", "softpipe", "swrast", "swiftshader",
                                          "microsoft basic render driver"};
  for (char& c : glRenderer) c = char(std::tolower(static_cast<unsigned char>(c)));
  return std::any_of(std::begin(kSoftware), std::end(kSoftware),
                     [&](const char* s) { return glRenderer.find(s) != std::string::npos; });
}

}  // namespace p3d
