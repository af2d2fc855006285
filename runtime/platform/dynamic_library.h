// dynamic_library.h - opens a shared library at run time (dlopen), so that a headless
// backend whose library is missing is a message, not a loader error before main().
#pragma once
#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include <string>

#include "../core/input_file.h"

namespace p3d {

class DynamicLibrary {
 public:
  // Tries each name in turn (e.g. "libOSMesa.so.8", "libOSMesa.so"), or only the file named
  // by the environment variable `override` when it is set (a custom Mesa build, or a test
  // of the missing-library path).
  bool open(const char* override, std::initializer_list<const char*> names, std::string& error) {
    std::string tried;
    const char* forced = std::getenv(override);
    std::initializer_list<const char*> only = {forced};
    for (const char* n : (forced && *forced) ? only : names) {
      // A path that exists is checked first (input_file.h): dlopen() of a FIFO would block
      // for ever. (A missing one is dlopen's "cannot load", as before.)
      if (std::string why; std::strchr(n, '/') && ::access(n, F_OK) == 0 && !isReadableRegularFile(n, why)) {
        tried += std::string(tried.empty() ? "" : ", ") + n + " (" + why + ")";
        continue;
      }
      handle_ = dlopen(n, RTLD_NOW | RTLD_LOCAL);
      if (handle_) return true;
      tried += std::string(tried.empty() ? "" : ", ") + n;
    }
    error = "cannot load " + tried;
    return false;
  }
  // Never dlclose(): GL drivers register atexit handlers and threads, and unloading them
  // early crashes at exit; keeping them mapped also lets LeakSanitizer name their frames.
  // Looks a function up by name; false (and `error` set) when it is missing.
  template <class F>
  bool get(F& fn, const char* name, std::string& error) {
    fn = reinterpret_cast<F>(dlsym(handle_, name));
    if (!fn) error = std::string("the library has no ") + name;
    return fn != nullptr;
  }

 private:
  void* handle_ = nullptr;
};

}  // namespace p3d
