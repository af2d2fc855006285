#!/usr/bin/env bash
# Runs the whole test suite again with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/). Only libOSMesa's own leak is suppressed, by name (tests/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DP3D_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$(nproc)"
# use_tls=0: in some runs that load saved program binaries (runtime/render/program_cache.cpp)
# LeakSanitizer's own tracer dies (signal 11) scanning a stale dynamic-TLS entry of the main
# thread ("DTLS 7 at 0x000000000631-0x001800001733" with verbosity=1). Not taking thread-local
# storage as a root can only report more leaks, never hide one; none is reported.
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0:use_tls=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Everything but the window tests with leak checking on.
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j2 -E '^window_' "$@"
# The window tests load the X server's GL driver (libGLX_mesa, DRI), which keeps a few KB
# until exit from frames LeakSanitizer cannot name: leak checks off there, ASan's and UBSan's
# other checks on.
ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure -R '^window_' "$@"
