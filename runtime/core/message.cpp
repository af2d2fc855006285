#include "message.h"

#include <cstdio>
#include <map>

namespace p3d {

namespace {
std::map<std::string, int>& counts() {
  static std::map<std::string, int> c;
  return c;
}
}  // namespace

bool warnOnce(const std::string& cause, const std::string& text) {
  int& n = counts()[cause];
  ++n;
  if (n > 1) return false;
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
  return true;
}

void notice(const std::string& text) {
  std::fprintf(stderr, "%s\n", text.c_str());
  std::fflush(stderr);
}

int warnCount(const std::string& cause) {
  auto it = counts().find(cause);
  return it == counts().end() ? 0 : it->second;
}

void resetWarnings() { counts().clear(); }

}  // namespace p3d
