#!/usr/bin/env bash
# cmake --install gives a package that a project outside the repository builds sketches with:
# install into a temporary prefix, configure and build tests/pde/consumer (a .pde sketch of two
# tabs and a .cpp sketch) with find_package(p3d), run both headless; then configure the same
# project with FetchContent from this source tree (configure only: it would build everything).
# Usage: test_pde_install.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
# A runtime built with P3D_SANITIZE (scripts/sanitize.sh) is instrumented: what links it needs
# the sanitizers' runtime too.
san=()
if grep -q '^P3D_SANITIZE:BOOL=ON' "$build/CMakeCache.txt"; then
  san=(-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
fi
cmake -S "$src/tests/pde/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release "${san[@]}" >"$work/configure.log"
cmake --build "$work/consumer" -j2 >"$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
(cd "$work" && ./consumer/Orbit --headless --frames 3 --out orbit.png >orbit.out 2>orbit.err)
grep -qx "orbit 60.0" "$work/orbit.out" || { echo "FAIL: Orbit printed: $(cat "$work/orbit.out")"; exit 1; }
(cd "$work" && ./consumer/spin --headless --frames 2 --out spin.png 2>spin.err)
[ -s "$work/orbit.png" ] && [ -s "$work/spin.png" ] || { echo "FAIL: no pictures"; exit 1; }
grep -q "p3d_sketch/Orbit/Orbit.cpp" "$work/consumer/compile_commands.json" 2>/dev/null &&
  grep -q "spin.cpp" "$work/consumer/compile_commands.json" ||
  { echo "FAIL: the project's compile_commands.json does not list its two sketches"; exit 1; }
cmake -S "$src/tests/pde/consumer_fetch" -B "$work/fetch" -DP3D_SOURCE="$src" >"$work/fetch.log" 2>&1 \
  || { tail -20 "$work/fetch.log"; exit 1; }
grep -q "Orbit" "$work/fetch/Makefile" "$work/fetch/build.ninja" 2>/dev/null || { echo "FAIL: FetchContent: no Orbit target"; exit 1; }
echo "pde_install: find_package(p3d) builds and runs a .pde and a .cpp sketch; FetchContent configures"
