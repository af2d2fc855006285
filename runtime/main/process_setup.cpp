// process_setup.cpp - see process_setup.h.
#include "process_setup.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include "../core/output_file.h"

namespace p3d {

namespace {

void onTerminatingSignal(int sig) {
  const int saved = errno;
  removeTemporaryFiles();  // async-signal-safe: unlink() of fixed names
  // Re-raise with the default action: the process ends by this signal (128 + n), as if no
  // handler had been installed. The signal is blocked while this runs, so it is delivered
  // as the handler returns.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
  errno = saved;
}

}  // namespace

void setUpProcess() {
  for (int fd = 0; fd <= 2; fd++) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // open() takes the lowest free descriptor: this one (the ones below it are open).
    int got = ::open("/dev/null", fd == 0 ? O_WRONLY : O_RDONLY);
    if (got >= 0 && got != fd) ::close(got);  // (cannot happen; never keep a stray one)
  }
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    struct sigaction sa {};
    sa.sa_handler = onTerminatingSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    ::sigaction(sig, &sa, nullptr);
  }
  ::signal(SIGPIPE, SIG_IGN);
}

}  // namespace p3d
