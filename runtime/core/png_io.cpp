#include "png_io.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace p3d {

bool writePng(const std::string& path, const Image& img, std::string& error) {
  // A file is written to a temporary name and renamed, so no reader ever sees half a PNG. A
  // device or pipe (--out /dev/null, /dev/stdout, a FIFO) is written in place: renaming onto
  // it would replace the device node itself (run as root, /dev/null would become a file).
  struct stat st;
  const bool inPlace = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  const std::string tmp = inPlace ? path : path + ".tmp" + std::to_string(getpid());
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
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
  if (std::fclose(f) != 0) ok = false;
  if (ok && !inPlace && std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  if (!ok) {
    if (!inPlace) std::remove(tmp.c_str());
    error = "cannot write " + path + ": PNG encoding failed";
  }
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
