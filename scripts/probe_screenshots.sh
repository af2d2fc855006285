#!/usr/bin/env bash
# The pictures of the pixel probe's F1 overlay in the docs: each program in a window under
# Xvfb, the pointer moved to a pixel, F1 pressed, the window captured (the overlay exists
# only in a window: saved frames never contain it, so scripts/screenshots.sh cannot make
# these). Needs xvfb-run, xdotool and ImageMagick (scripts/deps.sh test).
#
#   scripts/probe_screenshots.sh        # after a build in build/
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${BUILD_DIR:-build}/bin
if [ "${P3D_XVFB:-}" != 1 ]; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1 bash "$0" "$@"
fi
# output | program | pointer X Y (sketch pixels) | the program's --mouse
shots=(
  "docs/images/probe-cook-torrance.png fig13_05_cook_torrance_metals 205 150 250,70"
  "docs/images/probe-gouraud.png fig13_09_gouraud_vs_phong 130 115 420,60"
)
for s in "${shots[@]}"; do
  read -r out prog x y mouse <<<"$s"
  "$bin/$prog" --mouse "$mouse" >/dev/null 2>&1 &
  pid=$!
  wid=$(timeout 20 xdotool search --sync --onlyvisible --pid "$pid" | head -n 1)
  sleep 1
  # The sketch's own mouse position first (it sets the light), then the pointer to the pixel
  # with F1 held off until it is there: the overlay follows the pointer.
  xdotool mousemove --window "$wid" "$x" "$y"
  sleep 0.5
  xdotool key --window "$wid" F1
  sleep 1
  import -window "$wid" "$out"
  kill "$pid"
  wait "$pid" 2>/dev/null || true
  echo "wrote $out"
done
