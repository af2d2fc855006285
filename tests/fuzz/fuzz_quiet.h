// fuzz_quiet.h - keeps the runtime's stderr warnings out of a fuzzing run.
//
// The runtime prints its warnings to stderr (message.cpp), and freshSketch-style resets make
// them print again for every input: that is slow and floods the log. Redirecting stderr
// ourselves would also hide libFuzzer's own lines (cov:, exec/s) and the sanitizer reports,
// which go to the same stream. libFuzzer's -close_fd_mask=2 does it right: it closes the
// target's stderr but keeps a duplicate for its own output and for crash reports. So the
// targets add that flag in LLVMFuzzerInitialize (called before libFuzzer parses its flags)
// unless the command line already has a -close_fd_mask or P3D_FUZZ_VERBOSE is set (to see
// the runtime's warnings while reproducing a crash).
#pragma once
#include <cstdlib>
#include <cstring>

inline void p3dFuzzQuietStderr(int* argc, char*** argv) {
  if (std::getenv("P3D_FUZZ_VERBOSE")) return;
  for (int i = 1; i < *argc; i++)
    if (std::strncmp((*argv)[i], "-close_fd_mask", 14) == 0) return;
  // A new argv that lives for the whole run: argv[0], the flag, then the rest as given.
  static char flag[] = "-close_fd_mask=2";
  char** args = new char*[*argc + 2];
  args[0] = (*argv)[0];
  args[1] = flag;
  for (int i = 1; i < *argc; i++) args[i + 1] = (*argv)[i];
  args[*argc + 1] = nullptr;
  *argc += 1;
  *argv = args;
}
