#!/usr/bin/env bash
# run_fuzzers.sh BUILD_DIR SECONDS - runs each libFuzzer target for SECONDS on a copy of its
# seed corpus (in a temp dir: nothing is written into the repository), prints one line per
# target, and exits non-zero if any target crashed (or found a leak, timeout, OOM).
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DP3D_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build-fuzz --target fuzz_events fuzz_api
#   tests/fuzz/run_fuzzers.sh build-fuzz 60
#
# The work dir (corpus grown by the run, crash-* files, full logs) is kept and printed.
set -u
if [ $# -ne 2 ]; then
  echo "usage: $0 BUILD_DIR SECONDS" >&2
  exit 2
fi
build=$1
seconds=$2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/p3d-fuzz.XXXXXX")
status=0
echo "fuzz work dir: $work (crash files, if any: $work/<target>/artifacts/)"

run_one() {  # target corpus-name
  local target=$1 seeds=$2
  local bin=$build/bin/$target
  if [ ! -x "$bin" ]; then
    echo "$target: MISSING ($bin not built; configure with -DP3D_FUZZ=ON and clang)"
    status=1
    return
  fi
  local dir=$work/$target
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp -R "$here/corpus/$seeds/." "$dir/corpus/"
  local log=$dir/log.txt
  "$bin" "$dir/corpus" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" >"$log" 2>&1
  local rc=$?
  local last execs rate cov
  last=$(grep -E '^#[0-9]+' "$log" | tail -1)
  cov=$(echo "$last" | grep -oE 'cov: [0-9]+' | head -1)
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$')
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | grep -oE '[0-9]+$')
  local crashes
  crashes=$(find "$dir/artifacts" -type f | sort)
  if [ $rc -eq 0 ] && [ -z "$crashes" ]; then
    echo "$target: OK  ${execs:-?} execs in ${seconds}s (${rate:-?} exec/s), ${cov:-cov: ?}, corpus $(ls "$dir/corpus" | wc -l) files"
  else
    status=1
    echo "$target: FAILED (rc $rc) after ${execs:-?} execs, ${cov:-cov: ?}; log: $log"
    grep -m3 -E 'ERROR: |INVARIANT VIOLATED|runtime error|SUMMARY' "$log" | sed 's/^/    /'
    if [ -n "$crashes" ]; then
      echo "  crash files written to $dir/artifacts/:"
      echo "$crashes" | sed 's/^/    /'
      echo "  reproduce: $bin <crash file>   (P3D_FUZZ_VERBOSE=1 shows the runtime's warnings)"
    fi
  fi
}

run_one fuzz_events events
run_one fuzz_api api
exit $status
