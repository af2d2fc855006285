// pixel_harness.h - what the pixel tests (test_sketch_pixels.cpp, test_model_pixels.cpp) share:
// a temporary directory for the runs, running a sketch executable headless and loading its
// PNG, and the diagnostics (worst pixels, P3D_PIXELS_KEEP images).
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>

#include "core/png_io.h"
#include "p3d_reference.h"

namespace p3dpixels {

// A fresh directory <tmp>/<prefix>XXXXXX for the whole test program, removed at the end.
// Register one per program: ::testing::AddGlobalTestEnvironment(new TempDir("p3d-pixels-")).
struct TempDir : ::testing::Environment {
  explicit TempDir(std::string prefix) : prefix_(std::move(prefix)) {}
  static std::filesystem::path& path();
  void SetUp() override;
  void TearDown() override;

 private:
  std::string prefix_;
};

// Runs `'executable' --headless <options> --out 'TAG.png' [--events 'TAG.events']` in
// TempDir::path(), its output to TAG.log; the events file (written from `events`) is passed
// only when `events` is not empty. Loads the PNG into img; on failure returns false and sets
// `error` (the command, its status and its log).
bool runSketch(const std::string& executable, const std::string& options, const std::string& events,
               const std::string& tag, p3d::Image& img, std::string& error);

// Whether the pixel (x, y) is exactly gray (r = g = b = gray).
bool isBackground(const p3d::Image& img, int x, int y, int gray);

// The `count` interior pixels with the largest error against the reference's `value`
// (&Pixel::rgb or &Pixel::exact), one line each from `describe`, for diagnosis.
using DescribePixel =
    std::function<std::string(int x, int y, const uint8_t* run, const p3dref::Pixel& ref)>;
std::string worstPixels(const p3d::Image& run, const p3dref::Image& ref, int count,
                        std::array<double, 3> p3dref::Pixel::*value, const DescribePixel& describe);

// With P3D_PIXELS_KEEP=<dir>: writes TAG-run.png, TAG-ref.png and TAG-diff.png
// (|run - ref| * 32) there.
void keepImages(const std::string& tag, const p3d::Image& run, const p3dref::Image& ref);

}  // namespace p3dpixels
