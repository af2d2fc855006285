// png_io.h - PNG files through libpng, and PFM (float) files for the tests that compare
// colours before they are rounded to 8 bits. Writes are all or nothing (output_file.h): a
// file is never left half written, and a failure says why ("No space left on device").
#pragma once
#include <string>

#include "renderer.h"

namespace p3d {

// Writes RGB (alpha dropped: P3D frames are opaque) to path, all or nothing. On failure
// returns false and sets `error` ("cannot write PATH: WHY"); it prints nothing.
bool writePng(const std::string& path, const Image& img, std::string& error);
// Reads any 8-bit PNG as RGBA (tests, tools).
bool readPng(const std::string& path, Image& img, std::string& error);
// Portable float map (colour, little-endian), rows top to bottom in memory.
bool writePfm(const std::string& path, const FloatImage& img, std::string& error);
bool readPfm(const std::string& path, FloatImage& img, std::string& error);

}  // namespace p3d
