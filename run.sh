#!/usr/bin/env bash
# Builds the project and runs one sketch: ./run.sh [sketch] [sketch flags...]
# With a working display you get a window; without one the sketch runs headless and writes a PNG.
#
#   ./run.sh shininess                  a sketch of the repository, by name
#   ./run.sh path/to/MySketch           a sketch folder anywhere (MySketch.pde and its tabs, or
#   ./run.sh path/to/MySketch/MySketch.pde   MySketch.cpp), built in build/run/
#   ./run.sh --watch SKETCH [flags]     rebuild when one of the sketch's files is saved and restart
#                                       its window at the same place (Processing's Run button)
set -euo pipefail
caller=$(pwd)  # a sketch path and the sketch's own relative paths (--out x.png) mean what they say here
watch=0 pdecpp=""
if [ "${1:-}" = --watch ]; then watch=1; shift; fi
sketch="${1:-shininess}"; shift || true
# A path (it has a /, ends in .pde/.cpp, or is a folder here) is taken from where run.sh was
# called; any other name is one of the repository's sketches.
ispath=0
if [[ "$sketch" == */* || "$sketch" == *.pde || "$sketch" == *.cpp ]] || [ -d "$sketch" ]; then
  ispath=1
  if [ ! -e "$sketch" ]; then
    echo "run.sh: no sketch at $sketch (give a sketch folder, its main .pde, or a sketch's name)" >&2
    exit 2
  fi
  folder=$(cd "$(dirname "$sketch")" && pwd)/$(basename "$sketch")
  [ -d "$sketch" ] || folder=$(dirname "$folder")
fi
cd "$(dirname "$0")"
root=$(pwd)
scripts/deps.sh build

# A sketch folder anywhere (or a .pde/.cpp file in it): built out of the tree, build/run/NAME.
if [ $ispath -eq 1 ]; then
  folder=${folder%/}
  name=$(basename "$folder")
  if [ ! -f "$folder/$name.pde" ] && [ ! -f "$folder/$name.cpp" ]; then
    echo "run.sh: $folder has no $name.pde (a Processing sketch lives in a folder of its own name)" >&2
    exit 2
  fi
  target="run_$name" exe="$root/build/run/$name" watched=("$folder")
  [ -f "$folder/$name.pde" ] && pdecpp="$root/build/pde/$target/$name.cpp"
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DP3D_SKETCH="$folder" >/dev/null
else
  target=$sketch exe="$root/build/bin/$sketch" watched=()
  for f in sketches/$sketch.cpp sketches/$sketch examples/$sketch tests/sketches/$sketch.cpp; do
    [ -e "$f" ] && watched+=("$f")
  done
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
build() { cmake --build build -j"$(nproc)" --target "$target"; }
rundir=$root  # where the sketch runs: the repository for its own sketches, the caller's folder for a path
[ $ispath -eq 1 ] && rundir=$caller

# --watch rebuilds with the build's own commands for this one sketch (compile_commands.json,
# the target's link.txt): make's walk over the whole project costs more than the compile itself
# (3-5 s of 6-9 s here). 1: no such commands (then the cmake build), 2: the sketch has errors.
quick_build() {
  [ "${RUN_SH_WATCH_CMAKE:-0}" = 1 ] && return 1  # (for tests/pde/bench_watch.sh's comparison)
  [ -f build/compile_commands.json ] && [ -f "build/CMakeFiles/$target.dir/link.txt" ] || return 1
  if [ -n "$pdecpp" ]; then build/bin/pde2cpp -o "$pdecpp" "$folder" || return 2; fi
  local cmds
  cmds=$(grep "\"command\": .*CMakeFiles/$target.dir/" build/compile_commands.json |
         sed 's/^ *"command": "//; s/",\{0,1\}$//; s/\\"/"/g')
  [ -n "$cmds" ] || return 1
  (cd build && while IFS= read -r c; do eval "$c" || exit 2; done <<<"$cmds" && eval "$(cat "CMakeFiles/$target.dir/link.txt")") || return 2
}

if [ $watch -eq 0 ]; then
  build
  cd "$rundir"
  exec "$exe" "$@"
fi

# --watch: poll the sketch's files; on a change rebuild, and only when that works replace the
# running window by the new one, moved to where the old one was (xdotool, when there is one).
[ ${#watched[@]} -gt 0 ] || { echo "run.sh: --watch: no files of '$sketch' to watch" >&2; exit 2; }
state() { find "${watched[@]}" -maxdepth 1 -type f \( -name '*.pde' -o -name '*.cpp' -o -name '*.h' \) -printf '%p %T@\n' | sort; }
window_of() { timeout 5 xdotool search --sync --onlyvisible --pid "$1" 2>/dev/null | head -1; }
pid=""
start() {
  (cd "$rundir" && exec "$exe" "$@") &
  pid=$!
}
stop() { [ -n "$pid" ] && kill "$pid" 2>/dev/null && wait "$pid" 2>/dev/null || true; }
trap 'stop; exit 0' INT TERM
last=$(state)
build && start "$@" || echo "run.sh: --watch: fix the error and save; waiting for a change" >&2
while true; do
  sleep 0.3
  now=$(state)
  [ "$now" = "$last" ] && continue
  last=$now
  echo "run.sh: --watch: a change; rebuilding $target" >&2
  rc=0
  quick_build || rc=$?
  if [ $rc -eq 1 ]; then build && rc=0 || rc=2; fi
  if [ $rc -ne 0 ]; then
    echo "run.sh: --watch: the build failed; the old window stays (fix and save again)" >&2
    continue
  fi
  x="" y=""
  if [ -n "$pid" ] && command -v xdotool >/dev/null && [ -n "${DISPLAY:-}" ]; then
    if wid=$(window_of "$pid") && [ -n "$wid" ]; then eval "$(xdotool getwindowgeometry --shell "$wid" | grep -E '^[XY]=')"; x=$X y=$Y; fi
  fi
  stop
  start "$@"
  if [ -n "$x" ] && wid=$(window_of "$pid") && [ -n "$wid" ]; then xdotool windowmove "$wid" "$x" "$y" 2>/dev/null || true; fi
done
