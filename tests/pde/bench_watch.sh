#!/usr/bin/env bash
# A benchmark (not a test): how long ./run.sh --watch takes from saving a one-line change of a
# .pde sketch to its new window on screen, under Xvfb. Prints one row per edit and the median.
# Usage: tests/pde/bench_watch.sh [EDITS]   (needs xvfb-run, xdotool; the build done once before)
set -euo pipefail
cd "$(dirname "$0")/../.."
edits=${1:-5}
work=$(mktemp -d)
trap 'kill $watcher 2>/dev/null || true; rm -rf "$work"' EXIT
mkdir -p "$work/Bench"
cat >"$work/Bench/Bench.pde" <<'PDE'
void setup() { size(200, 150, P3D); noStroke(); }
void draw() { background(32); lights(); translate(width / 2, height / 2, 0); sphere(40); }
PDE
./run.sh "$work/Bench" --frames 1 --headless --out "$work/warm.png" >/dev/null 2>&1  # the first build
export DISPLAY_WAIT=1
xvfb-run -a bash -c '
  ./run.sh --watch "'"$work"'/Bench" >"'"$work"'/watch.log" 2>&1 &
  watcher=$!
  until xdotool search --onlyvisible --name Bench >/dev/null 2>&1; do sleep 0.1; done
  printf "edit  seconds from save to the new window\n"
  for i in $(seq 1 '"$edits"'); do
    old=$(xdotool search --onlyvisible --name Bench | head -1)
    t0=$(date +%s.%N)
    sed -i "s/sphere([0-9]*)/sphere($((40 + i)))/" "'"$work"'/Bench/Bench.pde"
    while true; do
      w=$(xdotool search --onlyvisible --name Bench 2>/dev/null | head -1 || true)
      [ -n "$w" ] && [ "$w" != "$old" ] && break
      sleep 0.05
    done
    t1=$(date +%s.%N)
    echo "$i $(echo "$t1 - $t0" | bc)"
    sleep 1
  done | tee "'"$work"'/times.txt"
  echo "median: $(sort -n -k2 "'"$work"'/times.txt" | awk "{a[NR]=\$2} END {print a[int((NR+1)/2)]}") s"
  kill $watcher
'
