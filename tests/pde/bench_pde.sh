#!/usr/bin/env bash
# A benchmark (not a test): frame times of translated sketches against their C++ ports (the
# same picture), headless, alternating runs. Prints a table of medians (--stats' median_ms).
# Usage: tests/pde/bench_pde.sh [RUNS] [FRAMES]   (after the build)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-3} frames=${2:-300}
bin=$(pwd)/build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
median() { sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }
frame_ms() { (cd "$work" && "$@" --headless --frames "$frames" --stats --out x.png 2>/dev/null | grep -o 'median_ms=[0-9.]*' | cut -d= -f2); }
printf "| sketch | .pde (ms/frame) | C++ port (ms/frame) | ratio |\n|---|---|---|---|\n"
for pair in "SpaceCubes:$bin/pdepixels/SpaceCubes:$bin/pdepixels/SpaceCubes_port" \
            "Particles:$bin/pdepixels/Particles:$bin/pdepixels/Particles_port" \
            "ambient:$bin/pde/ambient:$bin/ambient" "specular:$bin/pde/specular:$bin/specular"; do
  IFS=: read -r name pde port <<<"$pair"
  : >"$work/a" && : >"$work/b"
  for r in $(seq 1 "$runs"); do
    frame_ms "$pde" >>"$work/a"
    frame_ms "$port" >>"$work/b"
  done
  a=$(median <"$work/a") b=$(median <"$work/b")
  awk -v n="$name" -v a="$a" -v b="$b" 'BEGIN { printf "| %s | %.3f | %.3f | %.2f |\n", n, a, b, (b > 0 ? a / b : 0) }'
done
