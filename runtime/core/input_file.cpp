// input_file.cpp - see input_file.h.
#include "input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace p3d {

namespace {

bool isNullDevice(const struct stat& st) {
  struct stat null;
  return S_ISCHR(st.st_mode) && ::stat("/dev/null", &null) == 0 && S_ISCHR(null.st_mode) && st.st_rdev == null.st_rdev;
}

const char* kindOf(mode_t m) {
  if (S_ISDIR(m)) return "it is a directory";
  if (S_ISFIFO(m)) return "it is a FIFO (a pipe), not a regular file";
  if (S_ISCHR(m) || S_ISBLK(m)) return "it is a device, not a regular file";
  if (S_ISSOCK(m)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

}  // namespace

bool isReadableRegularFile(const std::string& path, std::string& why) {
  struct stat st;
  if (path.empty()) {
    why = "no file name";
    return false;
  }
  if (::stat(path.c_str(), &st) != 0) {
    why = std::strerror(errno);
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    why = kindOf(st.st_mode);
    return false;
  }
  if (::access(path.c_str(), R_OK) != 0) {
    why = std::strerror(errno);
    return false;
  }
  return true;
}

int openInputFile(const std::string& path, bool allowPipe, std::string& why) {
  struct stat st;
  if (path.empty()) {
    why = "no file name";
    return -1;
  }
  // stat first: a device or FIFO that is not wanted is never opened (opening one can block
  // or have effects of its own).
  if (::stat(path.c_str(), &st) != 0) {
    why = std::strerror(errno);
    return -1;
  }
  const bool pipe = S_ISFIFO(st.st_mode);
  if (!S_ISREG(st.st_mode) && !(pipe && allowPipe) && !isNullDevice(st)) {
    why = kindOf(st.st_mode);
    return -1;
  }
  // A FIFO opens blocking: it waits for its writer, as a streamed input should.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | (pipe ? 0 : O_NONBLOCK));
  if (fd < 0) {
    why = std::strerror(errno);
    return -1;
  }
  struct stat now;
  if (::fstat(fd, &now) != 0 || now.st_mode != st.st_mode || (!pipe && now.st_ino != st.st_ino)) {
    why = "it changed while it was opened";
    ::close(fd);
    return -1;
  }
  if (!pipe) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  return fd;
}

bool readInputFile(const std::string& path, bool allowPipe, size_t maxBytes, std::string& text, std::string& why) {
  text.clear();
  int fd = openInputFile(path, allowPipe, why);
  if (fd < 0) return false;
  char buf[65536];
  bool ok = true;
  for (;;) {
    ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      why = std::strerror(errno);
      ok = false;
      break;
    }
    if (n == 0) break;
    if (text.size() + size_t(n) > maxBytes) {
      why = "it is larger than " + std::to_string(maxBytes >> 20) + " MB";
      ok = false;
      break;
    }
    text.append(buf, size_t(n));
  }
  ::close(fd);
  if (!ok) text.clear();
  return ok;
}

}  // namespace p3d
