#!/usr/bin/env bash
# A benchmark (not a test): how long ./run.sh --watch takes from saving a one-line change of a
# .pde sketch to its new window on screen, in an Xvfb display: its quick rebuild (the build's own
# commands for the one sketch) against the whole cmake build (RUN_SH_WATCH_CMAKE=1), in
# alternating rounds. Prints one row per edit, then the medians.
# Usage: tests/pde/bench_watch.sh [EDITS_PER_ROUND] [ROUNDS]   (needs xvfb-run and xdotool)
set -euo pipefail
cd "$(dirname "$0")/../.."
edits=${1:-3} rounds=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/Bench"
cat >"$work/Bench/Bench.pde" <<'PDE'
void setup() { size(200, 150, P3D); noStroke(); }
void draw() { background(32); lights(); translate(width / 2, height / 2, 0); sphere(40); }
PDE
./run.sh "$work/Bench" --headless --frames 1 --out "$work/warm.png" >/dev/null 2>&1  # configure + first build

cat >"$work/inner.sh" <<'INNER'
set -u
work=$1 edits=$2 rounds=$3 n=0
echo "rebuild  edit  seconds from the save to the new window"
for round in $(seq 1 "$rounds"); do
for mode in quick cmake; do
RUN_SH_WATCH_CMAKE=$([ $mode = cmake ] && echo 1 || echo 0) ./run.sh --watch "$work/Bench" >"$work/watch.log" 2>&1 &
watcher=$!
until xdotool search --onlyvisible --name '^Bench' >/dev/null 2>&1; do sleep 0.1; done
for e in $(seq 1 "$edits"); do
  n=$((n + 1)) i=$n
  # the window's process, not its id (a new client may get the old window's id back)
  old=$(xdotool getwindowpid "$(xdotool search --onlyvisible --name '^Bench' | head -1)")
  t0=$(date +%s%N)
  sed -i "s/sphere([0-9]*)/sphere($((40 + i)))/" "$work/Bench/Bench.pde"
  while true; do
    w=$(xdotool search --onlyvisible --name '^Bench' 2>/dev/null | head -1 || true)
    p=$([ -n "$w" ] && xdotool getwindowpid "$w" 2>/dev/null || true)
    [ -n "$p" ] && [ "$p" != "$old" ] && break
    sleep 0.05
  done
  t1=$(date +%s%N)
  awk -v m="$mode" -v i="$i" -v d="$((t1 - t0))" 'BEGIN { printf "%-7s  %4d  %.2f\n", m, i, d / 1e9 }' | tee -a "$work/times.txt"
  sleep 1
done
kill "$watcher" 2>/dev/null  # run.sh --watch stops its sketch on TERM
wait "$watcher" 2>/dev/null || true
until ! xdotool search --onlyvisible --name '^Bench' >/dev/null 2>&1; do sleep 0.1; done
done
done
for mode in quick cmake; do
  grep "^$mode " "$work/times.txt" | sort -n -k3 |
    awk -v m="$mode" '{ a[NR] = $3 } END { printf "median %-6s %.2f s over %d edits\n", m, a[int((NR + 1) / 2)], NR }'
done
INNER
xvfb-run -a bash "$work/inner.sh" "$work" "$edits" "$rounds"
