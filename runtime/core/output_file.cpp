// output_file.cpp - see output_file.h.
#include "output_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <mutex>
#include <set>

namespace p3d {

namespace {

std::string errnoText(int e) { return std::strerror(e ? e : EIO); }

std::string dirOf(const std::string& p) {
  size_t slash = p.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : p.substr(0, slash);
}

std::string baseOf(const std::string& p) {
  size_t slash = p.find_last_of('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

// --- the temporaries a signal handler removes --------------------------------------------
// Fixed storage and lock-free flags: the handler may run at any point, so it only reads
// what is fully written (a slot's flag is set after its name, and cleared before reuse).
constexpr int kSlots = 16;
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 a live temporary
  char path[PATH_MAX];
};
Slot gSlots[kSlots];

int registerTemporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kSlots; i++) {
    int expected = 0;
    if (!gSlots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(gSlots[i].path, path.c_str(), path.size() + 1);
    gSlots[i].state.store(2);
    return i;
  }
  return -1;  // more than 16 writes at once: that one is only swept by a later run
}

void unregisterTemporary(int slot) {
  if (slot >= 0) gSlots[slot].state.store(0);
}

const char kTmpMark[] = ".p3d-tmp-";

// ".NAME.p3d-tmp-PID-N" -> PID, or 0 when the name is not one of ours.
long temporaryOwner(const char* name) {
  if (name[0] != '.') return 0;
  const char* mark = std::strstr(name, kTmpMark);
  if (!mark) return 0;
  const char* s = mark + sizeof kTmpMark - 1;
  long pid = 0;
  int digits = 0;
  for (; *s >= '0' && *s <= '9' && digits < 10; s++, digits++) pid = pid * 10 + (*s - '0');
  if (digits == 0 || *s != '-' || s[1] < '0' || s[1] > '9') return 0;
  return pid;
}

// Follows symbolic links the way open() would, to the file that is really written (which may
// not exist yet: a dangling link creates its target).
bool resolveLinks(const std::string& path, std::string& target, std::string& why) {
  std::string p = path;
  for (int hops = 0;; hops++) {
    struct stat st;
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno != ENOENT) {
        why = errnoText(errno);
        return false;
      }
      break;  // a new file
    }
    if (!S_ISLNK(st.st_mode)) break;
    if (hops == 40) {
      why = errnoText(ELOOP);
      return false;
    }
    char buf[PATH_MAX];
    ssize_t n = ::readlink(p.c_str(), buf, sizeof buf);
    if (n < 0 || size_t(n) >= sizeof buf) {
      why = errnoText(n < 0 ? errno : ENAMETOOLONG);
      return false;
    }
    std::string next(buf, size_t(n));
    p = next[0] == '/' ? next : dirOf(p) + "/" + next;
  }
  target = p;
  return true;
}

bool procFdWorks() {
  static const bool works = ::access("/proc/self/fd", X_OK) == 0;
  return works;
}

void sweepOnce(const std::string& dir) {
  static std::mutex m;
  static std::set<std::string> swept;
  std::lock_guard<std::mutex> lock(m);
  if (swept.insert(dir).second) sweepDeadTemporaries(dir);
}

std::string temporaryName(const std::string& dir, const std::string& base) {
  static std::atomic<unsigned> counter{0};
  return dir + "/." + base + kTmpMark + std::to_string(::getpid()) + "-" + std::to_string(counter++);
}

// Writes through the body and flushes; `why` says what failed.
bool writeBody(std::FILE* f, const WriteBody& body, std::string& why) {
  errno = 0;
  bool ok = body(f, why);
  int e = errno;
  if (std::fflush(f) != 0 || std::ferror(f)) {
    if (why.empty()) why = errnoText(errno ? errno : e);
    ok = false;
  }
  if (!ok && why.empty()) why = errnoText(e);
  return ok;
}

}  // namespace

int sweepDeadTemporaries(const std::string& dir) {
  DIR* d = ::opendir(dir.c_str());
  if (!d) return 0;
  int removed = 0;
  while (const dirent* e = ::readdir(d)) {
    long pid = temporaryOwner(e->d_name);
    if (pid <= 0 || pid == long(::getpid())) continue;
    // ESRCH: no such process (EPERM means it runs, as another user: its file stays).
    if (::kill(pid_t(pid), 0) != 0 && errno == ESRCH && ::unlinkat(::dirfd(d), e->d_name, 0) == 0) removed++;
  }
  ::closedir(d);
  return removed;
}

void removeTemporaryFiles() {
  for (Slot& s : gSlots)
    if (s.state.load() == 2) ::unlink(s.path);
}

bool writeChecked(std::FILE* f, const std::string& text, std::string& why) {
  std::clearerr(f);  // an earlier failure of someone else's write (the sketch's println) is not ours
  errno = 0;
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  int e = errno;
  if (std::fflush(f) != 0) ok = false, e = errno;
  if (!ok || std::ferror(f)) {
    why = errnoText(e);
    return false;
  }
  return true;
}

std::FILE* openOutputStream(const std::string& path, std::string& why) {
  struct stat st;
  if (path.empty()) {
    why = "no file name";
    return nullptr;
  }
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      why = "it is a directory";
      return nullptr;
    }
    if (S_ISREG(st.st_mode) && (st.st_mode & 0222) == 0) {
      why = "the file is read-only (not replaced)";
      return nullptr;
    }
  }
  std::FILE* f = std::fopen(path.c_str(), "we");  // e: close-on-exec (the sketch may popen)
  if (!f) why = errnoText(errno);
  return f;
}

bool writeFileWhole(const std::string& path, const WriteBody& body, std::string& error, bool allowUnnamed) {
  std::string why, target;
  auto fail = [&](const std::string& w) {
    error = "cannot write " + path + ": " + w;
    return false;
  };
  if (path.empty()) return fail("no file name");
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) return fail(errnoText(errno));
  if (exists && S_ISDIR(st.st_mode)) return fail("it is a directory");
  // A FIFO or a device, or a descriptor named through /dev or /proc (/dev/stdout, which may
  // be a pipe, a terminal or a file the shell opened): written in place, as the bytes go by.
  const bool stream = path.compare(0, 5, "/dev/") == 0 || path.compare(0, 6, "/proc/") == 0;
  if (exists && (!S_ISREG(st.st_mode) || stream)) {
    int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return fail(errnoText(errno));
    std::FILE* f = ::fdopen(fd, "wb");
    if (!f) {
      ::close(fd);
      return fail(errnoText(errno));
    }
    bool ok = writeBody(f, body, why);
    if (std::fclose(f) != 0 && ok) ok = false, why = errnoText(errno);
    return ok || fail(why);
  }
  if (exists && (st.st_mode & 0222) == 0) return fail("the file is read-only (not replaced)");
  if (exists && ::access(path.c_str(), W_OK) != 0) return fail(errnoText(errno));
  if (!resolveLinks(path, target, why)) return fail(why);  // the file the link names is replaced

  const std::string dir = dirOf(target), base = baseOf(target);
  sweepOnce(dir);
  int fd = -1, slot = -1;
  std::string named;  // the temporary's name, once it has one
#ifdef O_TMPFILE
  if (allowUnnamed && procFdWorks()) fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
#endif
  const bool unnamed = fd >= 0;
  if (!unnamed) {
    named = temporaryName(dir, base);
    slot = registerTemporary(named);  // before it exists: a signal never misses it
    fd = ::open(named.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      int e = errno;
      unregisterTemporary(slot);
      return fail(errnoText(e));
    }
  }
  auto discard = [&]() {
    if (!named.empty()) ::unlink(named.c_str());
    unregisterTemporary(slot);
  };
  if (exists) (void)::fchmod(fd, st.st_mode & 07777);
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    int e = errno;
    ::close(fd);
    discard();
    return fail(errnoText(e));
  }
  bool ok = writeBody(f, body, why);
  if (ok && unnamed) {
    // Give the finished file a name. A new file gets `target` directly (linkat never
    // replaces); an existing one a temporary name first, renamed over it below.
    const std::string self = "/proc/self/fd/" + std::to_string(::fileno(f));
    if (!exists && ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, target.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      std::fclose(f);  // (written and flushed already: nothing left to fail)
      return true;
    }
    named = temporaryName(dir, base);
    slot = registerTemporary(named);
    if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, named.c_str(), AT_SYMLINK_FOLLOW) != 0) {
      ok = false;
      why = errnoText(errno);
      unregisterTemporary(slot);
      named.clear();
    }
  }
  if (std::fclose(f) != 0 && ok) ok = false, why = errnoText(errno);
  if (ok && ::rename(named.c_str(), target.c_str()) != 0) ok = false, why = errnoText(errno);
  if (!ok) {
    discard();
    return fail(why);
  }
  unregisterTemporary(slot);
  return true;
}

}  // namespace p3d
