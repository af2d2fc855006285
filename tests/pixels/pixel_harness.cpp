// pixel_harness.cpp - see pixel_harness.h.
#include "pixel_harness.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace p3dpixels {

fs::path& TempDir::path() {
  static fs::path p;
  return p;
}

void TempDir::SetUp() {
  std::string tmpl = (fs::temp_directory_path() / (prefix_ + "XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) FAIL() << "mkdtemp failed";
  path() = tmpl;
}

void TempDir::TearDown() {
  std::error_code ec;
  if (!path().empty()) fs::remove_all(path(), ec);
}

bool runSketch(const std::string& executable, const std::string& options, const std::string& events,
               const std::string& tag, p3d::Image& img, std::string& error) {
  const fs::path dir = TempDir::path();
  const fs::path png = dir / (tag + ".png"), log = dir / (tag + ".log"), ev = dir / (tag + ".events");
  std::string cmd = "'" + executable + "' --headless " + options + " --out '" + png.string() + "'";
  if (!events.empty()) {
    std::ofstream out(ev);
    out << events;
    cmd += " --events '" + ev.string() + "'";
  }
  cmd += " > '" + log.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc == -1 || !WIFEXITED(rc) || WEXITSTATUS(rc) != 0) {
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    error = cmd + " failed (status " + std::to_string(rc) + "): " + text;
    return false;
  }
  return p3d::readPng(png.string(), img, error);
}

bool isBackground(const p3d::Image& img, int x, int y, int gray) {
  const uint8_t* p = &img.rgba[(size_t(y) * img.width + x) * 4];
  return p[0] == gray && p[1] == gray && p[2] == gray;
}

std::string worstPixels(const p3d::Image& run, const p3dref::Image& ref, int count,
                        std::array<double, 3> p3dref::Pixel::*value, const DescribePixel& describe) {
  std::vector<std::pair<double, int>> errs;
  for (int i = 0; i < ref.width * ref.height; i++) {
    if (!ref.pixels[i].interior) continue;
    double e = 0;
    for (int k = 0; k < 3; k++)
      e = std::max(e, std::abs(run.rgba[size_t(i) * 4 + k] - (ref.pixels[i].*value)[k]));
    errs.push_back({e, i});
  }
  std::sort(errs.rbegin(), errs.rend());
  std::string out;
  for (int n = 0; n < count && n < int(errs.size()) && errs[n].first > 0; n++) {
    const int i = errs[n].second;
    out += describe(i % ref.width, i / ref.width, &run.rgba[size_t(i) * 4], ref.pixels[i]);
  }
  return out;
}

void keepImages(const std::string& tag, const p3d::Image& run, const p3dref::Image& ref) {
  const char* keep = std::getenv("P3D_PIXELS_KEEP");
  if (!keep || !*keep) return;
  fs::create_directories(keep);
  p3d::Image refImg = run, diff = run;
  for (size_t i = 0; i < ref.pixels.size(); i++) {
    for (int k = 0; k < 3; k++) {
      refImg.rgba[i * 4 + k] = uint8_t(ref.pixels[i].rgb[k]);
      const double e = std::abs(double(run.rgba[i * 4 + k]) - ref.pixels[i].rgb[k]);
      diff.rgba[i * 4 + k] = uint8_t(std::min(255.0, e * 32));
    }
  }
  std::string err;
  p3d::writePng((fs::path(keep) / (tag + "-run.png")).string(), run, err);
  p3d::writePng((fs::path(keep) / (tag + "-ref.png")).string(), refImg, err);
  p3d::writePng((fs::path(keep) / (tag + "-diff.png")).string(), diff, err);
}

}  // namespace p3dpixels
