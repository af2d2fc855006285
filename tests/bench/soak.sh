#!/usr/bin/env bash
# soak.sh [SKETCH] [FRAMES] - a soak run (a benchmark, not a test): FRAMES headless frames
# (default 100000) of a chapter sketch with the mouse sweeping, resident memory sampled from
# /proc while it runs. Memory must stay flat: the table shows it early, midway and at the end.
set -euo pipefail
cd "$(dirname "$0")/../.."
sketch="${1:-emissive}"; frames="${2:-100000}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# The mouse sweeps the window every 400 frames, so every code path the mouse drives runs.
awk -v n="$frames" 'BEGIN { for (f = 1; f <= n; f += 50) printf "%d mouse %d 150\n", f, (f / 50 * 7) % 400 }' > "$tmp/sweep.events"
# No --stats: it keeps every frame's time (8 bytes a frame), which is not what is measured here.
build/bin/"$sketch" --headless --frames "$frames" --events "$tmp/sweep.events" --out "$tmp/last.png" \
  > "$tmp/stats.txt" 2>/dev/null &
pid=$!
samples=()
start=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/VmRSS/ { print $2 }' /proc/$pid/status 2>/dev/null || true)
  [ -n "$rss" ] && samples+=("$(( $(date +%s) - start ))s ${rss}")
  sleep 2
done
wait "$pid"
n=${#samples[@]}
echo "soak: $sketch, $frames frames in $(( $(date +%s) - start )) s"
echo "| sample | time | VmRSS kB |"
echo "|---|---|---|"
for i in 1 $((n / 4)) $((n / 2)) $((3 * n / 4)) $((n - 1)); do
  [ "$i" -ge 0 ] && [ "$i" -lt "$n" ] && echo "| $i | ${samples[$i]% *} | ${samples[$i]#* } |"
done
