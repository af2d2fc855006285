#!/usr/bin/env bash
# Prints an --events file delivering the given keys at frame 1; KEY*N repeats a key N times.
#   scripts/shot_events.sh f          ->  1 key f
#   scripts/shot_events.sh UP*3 b     ->  1 key UP (three lines), 1 key b
set -euo pipefail
for k in "$@"; do
  n=1
  if [[ $k == *\** ]]; then n=${k##*\*}; k=${k%\**}; fi
  for ((i = 0; i < n; i++)); do echo "1 key $k"; done
done
