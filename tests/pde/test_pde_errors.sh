#!/usr/bin/env bash
# Every sketch of tests/pde/errors has one construct that Java rejects or the port does not
# support, on the line marked "// ERROR: <words of the message>". pde2cpp must fail (exit 1) with
# exactly one error, at that file and line, saying those words.
# Usage: test_pde_errors.sh PDE2CPP ERRORS_DIR WORK_DIR
set -uo pipefail
pde2cpp=$1 dir=$2 work=$3
mkdir -p "$work"
fail=0 n=0
for sketch in "$dir"/*.pde "$dir"/*/; do
  name=$(basename "$sketch" .pde)
  files=("$sketch")
  [ -d "$sketch" ] && files=("$sketch"*)
  mark=$(grep -n '// ERROR: ' "${files[@]}" /dev/null | head -1)
  if [ -z "$mark" ]; then echo "FAIL $name: no // ERROR: line"; fail=1; continue; fi
  file=$(echo "$mark" | cut -d: -f1) line=$(echo "$mark" | cut -d: -f2) words=${mark#*// ERROR: }
  "$pde2cpp" -o "$work/$name.cpp" "$sketch" 2>"$work/$name.err" >/dev/null
  rc=$?
  n=$((n + 1))
  errors=$(grep -c ': error: ' "$work/$name.err")
  first=$(grep -m1 ': error: ' "$work/$name.err")
  if [ $rc -ne 1 ] || [ "$errors" -ne 1 ] || [[ "$first" != "$(realpath "$file"):$line:"* ]] || [[ "$first" != *"$words"* ]]; then
    echo "FAIL $name: expected one error at $(basename "$file"):$line saying '$words'; pde2cpp (exit $rc) said:"
    cat "$work/$name.err"
    fail=1
  fi
done
[ $fail -eq 0 ] && echo "pde_errors: $n sketches, each one message at the right line"
exit $fail
