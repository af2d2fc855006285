#!/usr/bin/env bash
# Runs the whole test suite again with AddressSanitizer and UndefinedBehaviorSanitizer
# (build-asan/). Only libOSMesa's own leak is suppressed, by name (tests/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh test
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DP3D_SANITIZE=ON >/dev/null
cmake --build build-asan -j"$(nproc)"
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Everything but the window tests with leak checking on.
ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-asan --output-on-failure -j2 -E '^window_' "$@"
# The window tests load the X server's GL driver (libGLX_mesa, DRI), which keeps a few KB
# until exit from frames LeakSanitizer cannot name: leak checks off there, ASan's and UBSan's
# other checks on.
ASAN_OPTIONS=detect_leaks=0 ctest --test-dir build-asan --output-on-failure -R '^window_' "$@"
