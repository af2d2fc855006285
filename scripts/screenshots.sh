#!/usr/bin/env bash
# Regenerates every screenshot headless, each rendered by its own program:
#   the README's sketch screenshots   docs/images/<sketch>.png
#   the examples' screenshots         examples/<name>/<name>.png
#
#   scripts/screenshots.sh             # both
#   scripts/screenshots.sh sketches    # only docs/images/
#   scripts/screenshots.sh examples    # only examples/
#   BUILD_DIR=build-ex scripts/screenshots.sh   # build somewhere other than build/
#
# The mouse position of each shot is listed below: it is the light direction (or the
# parameter) that shows the lesson. Headless runs are deterministic, so an unchanged
# program gives the same PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
build=${BUILD_DIR:-build}

# sketch       mouse X,Y
sketches=(
  "ambient     300,100"
  "specular    250,150"
  "shininess   120,150"
  "emissive    280,150"
  "materialProperties 0,0"   # the mouse only acts while dragging
)
# example                         mouse X,Y (the light comes from the mouse's side)
examples=(
  "fig13_03_phong                 220,80"
  "fig13_04_blinn                 220,80"
  "fig13_05_cook_torrance_metals  250,70"
  "fig13_06_constant_vs_smooth    200,90"
  "fig13_09_gouraud_vs_phong      420,60"
  "all_models                     200,110"
)

targets=()
[[ $what == all || $what == sketches ]] && for s in "${sketches[@]}"; do targets+=("${s%% *}"); done
[[ $what == all || $what == examples ]] && for e in "${examples[@]}"; do targets+=("${e%% *}"); done
if [[ ${#targets[@]} -eq 0 ]]; then
  echo "usage: $0 [all|sketches|examples]" >&2
  exit 2
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" >/dev/null

# shot NAME X,Y OUT.png (the program's own output is shown only when it fails)
shot() {
  local log
  if ! log=$("$build"/bin/"$1" --headless --frames 1 --mouse "$2" --out "$3" 2>&1); then
    printf '%s\nscreenshots.sh: %s failed\n' "$log" "$1" >&2
    return 1
  fi
  echo "$3"
}

if [[ $what == all || $what == sketches ]]; then
  for s in "${sketches[@]}"; do
    read -r name mouse <<<"$s"
    shot "$name" "$mouse" "docs/images/$name.png"
  done
fi
if [[ $what == all || $what == examples ]]; then
  for e in "${examples[@]}"; do
    read -r name mouse <<<"$e"
    shot "$name" "$mouse" "examples/$name/$name.png"
  done
fi
