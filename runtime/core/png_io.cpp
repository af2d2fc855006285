#include "png_io.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace p3d {

namespace {

// Writes a file through `body` under a temporary name and renames it, so no reader ever sees
// half a picture. A device or pipe (--out /dev/null, /dev/stdout, a FIFO) is written in
// place: renaming onto it would replace the device node itself (run as root, /dev/null
// would become a file).
template <class Body>
bool writeAtomically(const std::string& path, const char* format, std::string& error, Body body) {
  struct stat st;
  const bool inPlace = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  const std::string tmp = inPlace ? path : path + ".tmp" + std::to_string(getpid());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  bool ok = body(f);
  if (std::fclose(f) != 0) ok = false;
  if (ok && !inPlace && std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  if (!ok) {
    if (!inPlace) std::remove(tmp.c_str());
    error = "cannot write " + path + ": " + format + " encoding failed";
  }
  return ok;
}

}  // namespace

bool writePng(const std::string& path, const Image& img, std::string& error) {
  return writeAtomically(path, "PNG", error, [&](FILE* f) {
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    volatile bool ok = png && info;  // volatile: survives png's longjmp
    if (ok && setjmp(png_jmpbuf(png))) ok = false;
    if (ok) {
      png_init_io(png, f);
      png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                   PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
      png_write_info(png, info);
      std::vector<uint8_t> row(size_t(img.width) * 3);
      for (int y = 0; y < img.height; y++) {
        const uint8_t* src = &img.rgba[size_t(y) * img.width * 4];
        for (int x = 0; x < img.width; x++) std::memcpy(&row[size_t(x) * 3], src + size_t(x) * 4, 3);
        png_write_row(png, row.data());
      }
      png_write_end(png, nullptr);
    }
    png_destroy_write_struct(&png, &info);
    return bool(ok);
  });
}

// PFM: "PF", width and height, a negative scale for little-endian floats, then RGB rows from
// the bottom up.
bool writePfm(const std::string& path, const FloatImage& img, std::string& error) {
  return writeAtomically(path, "PFM", error, [&](FILE* f) {
    if (std::fprintf(f, "PF\n%d %d\n-1.0\n", img.width, img.height) < 0) return false;
    for (int y = img.height - 1; y >= 0; y--)
      if (std::fwrite(&img.rgb[size_t(y) * size_t(img.width) * 3], sizeof(float), size_t(img.width) * 3, f) !=
          size_t(img.width) * 3)
        return false;
    return true;
  });
}

bool readPfm(const std::string& path, FloatImage& img, std::string& error) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) {
    error = "cannot read " + path + ": " + std::strerror(errno);
    return false;
  }
  char magic[3] = {0, 0, 0};
  float scale = 0;
  bool ok = std::fscanf(f, "%2s %d %d %f", magic, &img.width, &img.height, &scale) == 4 &&
            std::string(magic) == "PF" && scale < 0 && img.width > 0 && img.height > 0 && std::fgetc(f) != EOF;
  if (ok) {
    img.rgb.assign(size_t(img.width) * size_t(img.height) * 3, 0.0f);
    for (int y = img.height - 1; ok && y >= 0; y--)
      ok = std::fread(&img.rgb[size_t(y) * size_t(img.width) * 3], sizeof(float), size_t(img.width) * 3, f) ==
           size_t(img.width) * 3;
  }
  std::fclose(f);
  if (!ok) error = "cannot read " + path + ": not a little-endian colour PFM";
  return ok;
}

bool readPng(const std::string& path, Image& img, std::string& error) {
  png_image pi;
  std::memset(&pi, 0, sizeof pi);
  pi.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&pi, path.c_str())) {
    error = "cannot read " + path + ": " + pi.message;
    return false;
  }
  pi.format = PNG_FORMAT_RGBA;
  img.width = int(pi.width);
  img.height = int(pi.height);
  img.rgba.assign(PNG_IMAGE_SIZE(pi), 0);
  if (!png_image_finish_read(&pi, nullptr, img.rgba.data(), 0, nullptr)) {
    error = "cannot read " + path + ": " + pi.message;
    png_image_free(&pi);
    return false;
  }
  return true;
}

}  // namespace p3d
