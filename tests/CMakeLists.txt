# Tests: unit tests (gtest, no GL), pixel tests against an independent double-precision
# reference, command-line tests, and real-window tests under Xvfb.
find_package(GTest REQUIRED)
