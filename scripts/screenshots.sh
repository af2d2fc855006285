#!/usr/bin/env bash
# Regenerates every screenshot headless, each rendered by its own program, as listed in
# docs/screenshots.list (output, program, mouse position, keys).
#
#   scripts/screenshots.sh              # all of them
#   scripts/screenshots.sh PATTERN      # only outputs whose path contains PATTERN (e.g. examples/)
#   BUILD_DIR=build-ex scripts/screenshots.sh   # build somewhere other than build/
#
# Headless runs are deterministic, so an unchanged program gives the same PNG; the test
# tests/docs/test_screenshots.sh renders the same list and compares.
set -euo pipefail
cd "$(dirname "$0")/.."
pattern=${1:-}
build=${BUILD_DIR:-build}
list=docs/screenshots.list

entries=()
while read -r out prog mouse keys; do
  [[ -z $out || $out == \#* ]] && continue
  [[ -n $pattern && $out != *"$pattern"* ]] && continue
  entries+=("$out|$prog|$mouse|$keys")
done <"$list"
if [[ ${#entries[@]} -eq 0 ]]; then
  echo "screenshots.sh: nothing in $list matches '$pattern'" >&2
  exit 2
fi
targets=$(for e in "${entries[@]}"; do IFS='|' read -r _ prog _ _ <<<"$e"; echo "$prog"; done | sort -u)

scripts/deps.sh build
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
# shellcheck disable=SC2086
cmake --build "$build" -j"$(nproc)" --target $targets >/dev/null

events=$(mktemp)
trap 'rm -f "$events"' EXIT
n=0
for e in "${entries[@]}"; do
  IFS='|' read -r out prog mouse keys <<<"$e"
  scripts/shot_events.sh $keys >"$events"
  if ! log=$("$build/bin/$prog" --headless --frames 1 --mouse "$mouse" --events "$events" --out "$out" 2>&1); then
    printf '%s\nscreenshots.sh: %s failed\n' "$log" "$prog" >&2
    exit 1
  fi
  n=$((n + 1))
  printf '[%d/%d] %s\n' "$n" "${#entries[@]}" "$out"
done
