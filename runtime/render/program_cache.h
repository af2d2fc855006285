// program_cache.h - linked GL programs kept on disk between runs (GL_ARB_get_program_binary).
//
// Compiling and linking one program costs llvmpipe about 25 ms even with Mesa's own shader
// cache warm (the GLSL front end still runs, and a process's first compile sets up its
// built-in functions), and a chapter sketch's start-up is mostly that and OSMesa itself. A
// program loaded from its binary skips all of it: `ambient` starts in about 113 ms instead
// of 137 (README "Speed").
//
// One file per program in the directory runtime/main chose ($P3D_CACHE_DIR, else
// $XDG_CACHE_HOME/p3d, else ~/.cache/p3d; none with P3D_PROGRAM_CACHE=0), named by a hash of the backend, the GL's vendor, renderer and version strings and the program's
// sources, so another backend, Mesa or shader gets another file. Files are written
// atomically; one that does not load (another driver build, a damaged file) is replaced by a
// fresh link. At most 1000 files are kept (the oldest go).
#pragma once
#include <glad/gl.h>

#include <cstdint>
#include <string>

namespace p3d {

class ProgramCache {
 public:
  // With the context current: makes `dir` ("" = no cache) and checks that the GL can save
  // programs. `context` names the backend: the window's GL (the system's libGL) and OSMesa
  // are different builds of llvmpipe that report the same strings but refuse each other's
  // binaries.
  void init(const std::string& dir, const std::string& context);
  bool enabled() const { return enabled_; }
  // The identity of a program: its sources.
  std::string key(const std::string& vs, const std::string& fs) const;
  // A linked program from its file, or 0 (none, or it does not load here).
  GLuint load(const std::string& key) const;
  // Saves a linked program (linked with GL_PROGRAM_BINARY_RETRIEVABLE_HINT set); the first
  // save of a run first trims the directory to its limit.
  void store(const std::string& key, GLuint program);
  const std::string& directory() const { return dir_; }

 private:
  std::string path(uint64_t hash) const;
  bool enabled_ = false, trimmed_ = false;
  std::string dir_, gl_;  // gl_: vendor, renderer and version strings
};

}  // namespace p3d
