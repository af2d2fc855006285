#!/usr/bin/env bash
# sketches_vs_gl.sh - every sketch and example headless, as a user runs it (the default: the
# CPU renderer), beside the same program with --renderer gl (llvmpipe here) and, for the
# chapter's four sketches, beside another build of the project (--baseline DIR: its bin/, for
# example main's build), in one run. A benchmark: it prints a table and asserts nothing.
#
#   tests/bench/sketches_vs_gl.sh [--runs N] [--frames N] [--bin DIR] [--baseline DIR] [NAME...]
#   (or: cmake --build build --target bench_sketches_vs_gl)
#
# Each cell is the median over the runs of each run's --stats median frame time (ms) and
# start-up (process start to the end of the first frame, ms); the runs alternate between the
# columns so that the machine's drift hits all of them. The chapter sketches run at three
# mouse positions (their pictures change with the mouse), the rest at the mouse position of
# their screenshot (docs/screenshots.list). "ratio" is GL's frame time over the default's
# (above 1: the default is faster); "vs baseline" the baseline's over the default's.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=3 frames=120 bin=$root/build/bin baseline=
names=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --baseline) baseline=$2; shift 2 ;;
    -h | --help) sed -n '2,16p' "$0"; exit 0 ;;
    *) names+=("$1"); shift ;;
  esac
done
chapter=(ambient specular shininess emissive)
if [ ${#names[@]} -eq 0 ]; then
  names=("${chapter[@]}" materialProperties)
  for d in "$root"/examples/*/; do names+=("$(basename "$d")"); done
fi
is_chapter() { local c; for c in "${chapter[@]}"; do [ "$c" = "$1" ] && return 0; done; return 1; }

# The mouse positions a program runs at.
mice() {
  if is_chapter "$1"; then echo "100,80 200,150 399,299"; return; fi
  local m
  m=$(awk -v p="$1" '$2 == p { print $3; exit }' "$root/docs/screenshots.list" 2>/dev/null)
  echo "${m:-200,150}"
}

# One run: prints "median startup" or nothing (the program failed or is missing).
run() {
  local exe=$1 mouse=$2 text
  shift 2
  [ -x "$exe" ] || return 0
  text=$("$exe" --headless --frames "$frames" --mouse "$mouse" --stats "$@" --out /dev/null 2>/dev/null) || return 0
  sed -n 's/^stats: .*startup_ms=\([0-9.]*\) median_ms=\([0-9.]*\).*/\2 \1/p' <<<"$text"
}
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "-" || b == "-" || b <= 0) print "-"; else printf "%.2f", a / b }'; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "Headless, $runs runs x $frames frames each, alternating; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "default: $bin${baseline:+; baseline: $baseline}"
echo
echo "| program | mouse | default ms/frame | default start-up ms | --renderer gl ms/frame | ratio | baseline ms/frame | vs baseline |"
echo "|---|---|---|---|---|---|---|---|"
for n in "${names[@]}"; do
  for m in $(mice "$n"); do
    : >"$work/cpu" && : >"$work/gl" && : >"$work/base"
    for ((r = 0; r < runs; r++)); do
      run "$bin/$n" "$m" >>"$work/cpu"
      run "$bin/$n" "$m" --renderer gl >>"$work/gl"
      if [ -n "$baseline" ] && is_chapter "$n"; then run "$baseline/$n" "$m" >>"$work/base"; fi
    done
    cm=$(awk '{ print $1 }' "$work/cpu" | median) cs=$(awk '{ print $2 }' "$work/cpu" | median)
    gm=$(awk '{ print $1 }' "$work/gl" | median) bm=$(awk '{ print $1 }' "$work/base" | median)
    echo "| $n | $m | $cm | $cs | $gm | $(ratio "$gm" "$cm") | $bm | $(ratio "$bm" "$cm") |"
  done
done
echo
echo "ratio = --renderer gl ms/frame / default ms/frame; vs baseline = baseline ms/frame / default ms/frame (above 1: faster now)."
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
