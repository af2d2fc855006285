#!/usr/bin/env bash
# Builds the project and runs one sketch: ./run.sh [sketch] [sketch flags...]
# With a working display you get a window; without one the sketch runs headless and writes a PNG.
set -euo pipefail
cd "$(dirname "$0")"
sketch="${1:-shininess}"; shift || true
scripts/deps.sh build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target "$sketch"
exec "build/bin/$sketch" "$@"
