#!/usr/bin/env bash
# Prints an --events file delivering the given keys at frame 1; KEY*N repeats a key N times;
# press:BUTTON holds a mouse button down from frame 1 on.
#   scripts/shot_events.sh f          ->  1 key f
#   scripts/shot_events.sh UP*3 b     ->  1 key UP (three lines), 1 key b
#   scripts/shot_events.sh press:LEFT ->  1 press LEFT
set -euo pipefail
for k in "$@"; do
  if [[ $k == press:* ]]; then echo "1 press ${k#press:}"; continue; fi
  n=1
  if [[ $k == *\** ]]; then n=${k##*\*}; k=${k%\**}; fi
  for ((i = 0; i < n; i++)); do echo "1 key $k"; done
done
