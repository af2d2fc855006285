#include "png_io.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <new>
#include <vector>

#include "input_file.h"
#include "output_file.h"

namespace p3d {

namespace {

// libpng reports errors through these (not its defaults, which print "libpng error: ..." to
// stderr and then longjmp): the message is kept for the one error the caller prints.
struct PngSink {
  std::FILE* f;
  int writeErrno = 0;    // errno of a failed write: the cause ("No space left on device")
  char message[160] = {0};
};

void pngWrite(png_structp png, png_bytep data, png_size_t n) {
  auto* sink = static_cast<PngSink*>(png_get_io_ptr(png));
  errno = 0;
  if (std::fwrite(data, 1, n, sink->f) != n) {
    sink->writeErrno = errno ? errno : EIO;
    png_error(png, "write failed");
  }
}
void pngFlush(png_structp) {}  // writeFileWhole flushes (and checks) at the end
void pngError(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg);
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}  // (writing RGB8 rows gives none)

// Encodes img (RGB, alpha dropped) into sink->f. libpng's errors longjmp back to the setjmp
// here, across libpng's frames and pngWrite's: none of them, nor this one, holds an object
// with a destructor (a longjmp over one is undefined behaviour), so `row` comes from the
// caller.
bool encodePng(PngSink& sink, const Image& img, uint8_t* row) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &sink, pngWrite, pngFlush);
  png_set_IHDR(png, info, png_uint_32(img.width), png_uint_32(img.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < img.height; y++) {
    const uint8_t* src = &img.rgba[size_t(y) * size_t(img.width) * 4];
    for (int x = 0; x < img.width; x++) std::memcpy(&row[size_t(x) * 3], src + size_t(x) * 4, 3);
    png_write_row(png, row);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

bool validSize(int w, int h, size_t have, size_t channels) {
  return w > 0 && h > 0 && have >= size_t(w) * size_t(h) * channels;
}

}  // namespace

bool writePng(const std::string& path, const Image& img, std::string& error) {
  if (!validSize(img.width, img.height, img.rgba.size(), 4)) {
    error = "cannot write " + path + ": the picture has no pixels";
    return false;
  }
  std::vector<uint8_t> row;
  try {
    row.resize(size_t(img.width) * 3);
  } catch (const std::bad_alloc&) {
    error = "cannot write " + path + ": out of memory";
    return false;
  }
  return writeFileWhole(path, [&](std::FILE* f, std::string& why) {
    PngSink sink{f};
    if (encodePng(sink, img, row.data())) return true;
    if (sink.writeErrno) why = std::strerror(sink.writeErrno);
    else why = std::string("PNG encoding failed") + (sink.message[0] ? std::string(": ") + sink.message : "");
    return false;
  }, error);
}

// PFM: "PF", width and height, a negative scale for little-endian floats, then RGB rows from
// the bottom up.
bool writePfm(const std::string& path, const FloatImage& img, std::string& error) {
  if (!validSize(img.width, img.height, img.rgb.size(), 3)) {
    error = "cannot write " + path + ": the picture has no pixels";
    return false;
  }
  return writeFileWhole(path, [&](std::FILE* f, std::string&) {
    if (std::fprintf(f, "PF\n%d %d\n-1.0\n", img.width, img.height) < 0) return false;
    for (int y = img.height - 1; y >= 0; y--)
      if (std::fwrite(&img.rgb[size_t(y) * size_t(img.width) * 3], sizeof(float), size_t(img.width) * 3, f) !=
          size_t(img.width) * 3)
        return false;
    return true;
  }, error);
}

bool readPfm(const std::string& path, FloatImage& img, std::string& error) {
  std::string why;
  FILE* f = isReadableRegularFile(path, why) ? std::fopen(path.c_str(), "rb") : nullptr;
  if (!f) {
    error = "cannot read " + path + ": " + (why.empty() ? std::strerror(errno) : why);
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
  if (std::string why; !isReadableRegularFile(path, why)) {
    error = "cannot read " + path + ": " + why;
    return false;
  }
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
