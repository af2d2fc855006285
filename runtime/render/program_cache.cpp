// program_cache.cpp - see program_cache.h.
#include "program_cache.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "../core/input_file.h"
#include "../core/output_file.h"

namespace p3d {

namespace {

// FNV-1a, 64 bits, from a given basis: two bases give two independent hashes, one names the
// file and the other is stored in it (a file found under the name must also carry the second).
uint64_t fnv1a(const std::string& s, uint64_t basis) {
  uint64_t h = basis;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}
constexpr uint64_t kNameBasis = 14695981039346656037ull, kCheckBasis = 0x9e3779b97f4a7c15ull;

// File layout: magic, the check hash, the binary format, the binary's length, the binary.
constexpr char kMagic[8] = {'P', '3', 'D', 'P', 'R', 'O', 'G', '1'};
struct Header {
  char magic[8];
  uint64_t check;
  uint32_t format, length;
};

const char* glString(GLenum name) {
  const char* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

// Keeps the directory bounded: past kMaxFiles programs (about 10 kB each), the least recently
// written go. Sketches use a handful of variants, but every change of lights or material
// combination is another, and nothing else would ever remove them.
constexpr size_t kMaxFiles = 1000;
void trim(const std::filesystem::path& dir) {
  std::error_code ec;
  std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".bin") files.emplace_back(e.last_write_time(ec), e.path());
  if (files.size() <= kMaxFiles) return;
  std::sort(files.begin(), files.end());
  for (size_t i = 0; i + kMaxFiles < files.size(); i++) std::filesystem::remove(files[i].second, ec);
}

}  // namespace

void ProgramCache::init(const std::string& dirName, const std::string& context) {
  enabled_ = trimmed_ = false;
  if (dirName.empty()) return;
  if (!GLAD_GL_ARB_get_program_binary) return;
  GLint formats = 0;
  glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &formats);
  if (formats <= 0) return;
  const std::filesystem::path dir = dirName;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || ::access(dir.c_str(), W_OK) != 0) return;  // read-only home: just compile
  dir_ = dir.string();
  gl_ = context + "\n" + glString(GL_VENDOR) + "\n" + glString(GL_RENDERER) + "\n" + glString(GL_VERSION) + "\n" +
        glString(GL_SHADING_LANGUAGE_VERSION) + "\n";
  enabled_ = true;
}

std::string ProgramCache::key(const std::string& vs, const std::string& fs) const {
  std::string k = gl_;
  for (const std::string* part : {&vs, &fs}) {
    k += std::to_string(part->size()) + ":";  // lengths first: no two splits read the same
    k += *part;
  }
  return k;
}

std::string ProgramCache::path(uint64_t hash) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.bin", static_cast<unsigned long long>(hash));
  return (std::filesystem::path(dir_) / name).string();
}

GLuint ProgramCache::load(const std::string& key) const {
  if (!enabled_) return 0;
  // Only a regular file is read: a FIFO (or anything else) under an entry's name would block
  // start-up or never end; it is simply not a cached program (and is replaced on store).
  std::string why;
  const int fd = openInputFile(path(fnv1a(key, kNameBasis)), /*allowPipe=*/false, why);
  FILE* f = fd >= 0 ? ::fdopen(fd, "rb") : nullptr;
  if (!f) {
    if (fd >= 0) ::close(fd);
    return 0;
  }
  Header h{};
  std::vector<char> data;
  bool ok = std::fread(&h, sizeof h, 1, f) == 1 && std::memcmp(h.magic, kMagic, sizeof kMagic) == 0 &&
            h.check == fnv1a(key, kCheckBasis) && h.length > 0 && h.length < (64u << 20);
  if (ok) {
    data.resize(h.length);
    ok = std::fread(data.data(), 1, data.size(), f) == data.size() && std::fgetc(f) == EOF;
  }
  std::fclose(f);
  if (!ok) return 0;
  while (glGetError() != GL_NO_ERROR) {
  }
  GLuint p = glCreateProgram();
  glProgramBinary(p, h.format, data.data(), GLsizei(data.size()));
  GLint linked = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &linked);
  if (!linked || glGetError() != GL_NO_ERROR) {  // another driver build: compile instead
    glDeleteProgram(p);
    return 0;
  }
  return p;
}

void ProgramCache::store(const std::string& key, GLuint program) {
  if (!enabled_) return;
  GLint length = 0;
  glGetProgramiv(program, GL_PROGRAM_BINARY_LENGTH, &length);
  if (length <= 0) return;
  std::vector<char> data(size_t(length), 0);
  GLenum format = 0;
  GLsizei written = 0;
  glGetProgramBinary(program, length, &written, &format, data.data());
  if (glGetError() != GL_NO_ERROR || written <= 0) return;
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.check = fnv1a(key, kCheckBasis);
  h.format = format;
  h.length = uint32_t(written);
  // All or nothing (output_file.h): a reader (another sketch starting) never sees half. A
  // failure only means compiling next time: it is not reported.
  if (!trimmed_) trim(dir_);  // once a run, and only in one that writes (not at every start)
  trimmed_ = true;
  std::string ignored;
  const std::string final = path(fnv1a(key, kNameBasis));
  // Something else under the entry's name (a FIFO would be written in place, blocking for a
  // reader) is removed first: the cache directory is ours.
  std::error_code ec;
  const auto type = std::filesystem::symlink_status(final, ec).type();
  if (!ec && type != std::filesystem::file_type::regular && type != std::filesystem::file_type::directory)
    std::filesystem::remove(final, ec);
  writeFileWhole(final, [&](std::FILE* f, std::string&) {
    return std::fwrite(&h, sizeof h, 1, f) == 1 && std::fwrite(data.data(), 1, size_t(written), f) == size_t(written);
  }, ignored);
}

}  // namespace p3d
