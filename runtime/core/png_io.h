// png_io.h - PNG files through libpng. Writes are atomic: a PNG is never left half written.
#pragma once
#include <string>

#include "renderer.h"

namespace p3d {

// Writes RGB (alpha dropped: P3D frames are opaque) to path via a temporary file + rename.
// On failure returns false and sets `error`.
bool writePng(const std::string& path, const Image& img, std::string& error);
// Reads any 8-bit PNG as RGBA (tests, tools).
bool readPng(const std::string& path, Image& img, std::string& error);

}  // namespace p3d
