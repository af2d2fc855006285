#!/usr/bin/env bash
# docs/architecture.md is true of the code:
#  1. every path it names (`runtime/...`, `tests/...`, ...) exists;
#  2. every function it names after a path ("`runtime/x.cpp`: `f()`, `g()`") appears in that
#     file as a call or definition, f( ;
#  3. each runtime folder includes only the folders its row of "What each folder owns" allows
#     (a file in a subfolder follows that subfolder's row when there is one).
# Usage: test_architecture.sh SOURCE_DIR
set -u
src=${1:?source dir}
cd "$src" || exit 1
doc=docs/architecture.md
[ -f "$doc" ] || { echo "FAIL: $doc is missing"; exit 1; }
fail=0

# 1. Paths.
paths=$(grep -oE '`(runtime|tests|docs|sketches|examples|scripts)/[A-Za-z0-9_./-]*`' "$doc" | tr -d '`' | sort -u)
n=0
for p in $paths; do
  n=$((n + 1))
  [ -e "$p" ] || { echo "FAIL: $doc names $p, which does not exist"; fail=1; }
done
[ "$n" -ge 30 ] || { echo "FAIL: only $n paths found in $doc"; fail=1; }

# 2. Functions named after a path on the same line.
m=0
while IFS= read -r line; do
  # "`path`: `f()`, `g()`" groups: split the line at each path.
  rest=$line
  while [[ $rest =~ \`((runtime|tests)/[A-Za-z0-9_./-]+)\`:([^|]*) ]]; do
    file=${BASH_REMATCH[1]}
    tail=${BASH_REMATCH[3]}
    tail=${tail%%\`runtime/*}  # up to the next path
    for f in $(grep -oE '`[A-Za-z_][A-Za-z0-9_]*\(\)`' <<<"$tail" | tr -d '`()'); do
      m=$((m + 1))
      grep -q "\b$f(" "$file" 2>/dev/null || { echo "FAIL: $doc says $file has $f(); it does not"; fail=1; }
    done
    rest=${rest#*"\`$file\`:"}
  done
done < "$doc"
[ "$m" -ge 20 ] || { echo "FAIL: only $m functions found in $doc"; fail=1; }

# 3. Includes. The rows: | `runtime/x/` | owns | `a` `b` ... |
declare -A allowed
while IFS= read -r line; do
  folder=$(sed -nE 's/^\| `(runtime\/[a-z_/]+)\/` \|.*/\1/p' <<<"$line")
  [ -n "$folder" ] || continue
  may=$(awk -F'|' '{print $(NF-1)}' <<<"$line" | grep -oE '`[a-z_/]+`' | tr -d '`' | tr '\n' ' ')
  allowed[$folder]=" $may "
done < "$doc"
[ "${#allowed[@]}" -ge 7 ] || { echo "FAIL: the folder table has ${#allowed[@]} rows"; fail=1; }
k=0
while IFS= read -r file; do
  dir=$(dirname "$file")
  rule=$dir  # the nearest folder with a row
  while [ -z "${allowed[$rule]+x}" ] && [ "$rule" != runtime ]; do rule=$(dirname "$rule"); done
  [ "$rule" = runtime ] && continue
  top=$(cut -d/ -f2 <<<"$rule")  # runtime/<top>: its own files are always allowed
  while IFS= read -r inc; do
    [ -n "$inc" ] || continue
    k=$((k + 1))
    case $inc in
      ../*) target=$(realpath -m --relative-to=. "$dir/$inc") ;;
      glad/* | KHR/*) target=runtime/third_party ;;
      shaders_embedded.h) continue ;;  # generated from runtime/render's shaders
      *) if [ -e "$dir/$inc" ]; then target=$dir/$inc
         elif [ -e "runtime/include/$inc" ]; then target=runtime/include/$inc
         elif [ -e "runtime/$inc" ]; then target=runtime/$inc
         else echo "FAIL: $file includes \"$inc\", which is not in the runtime"; fail=1; continue; fi ;;
    esac
    to=$(cut -d/ -f2 <<<"$target")
    if [ "$rule" != "runtime/$top" ]; then  # a subfolder with its own row: even its parent counts
      sub=${rule#runtime/}
      [[ $target == "$rule"/* ]] && continue
      [[ ${allowed[$rule]} == *" $to "* ]] || { echo "FAIL: $file includes $target: $sub may include only:${allowed[$rule]}"; fail=1; }
      continue
    fi
    [ "$to" = "$top" ] && continue
    [[ ${allowed[$rule]} == *" $to "* ]] || { echo "FAIL: $file includes $target: $top may include only:${allowed[$rule]}"; fail=1; }
  done < <(sed -nE 's/^[[:space:]]*#[[:space:]]*include[[:space:]]+"([^"]+)".*/\1/p' "$file")
done < <(find runtime -type f \( -name '*.h' -o -name '*.cpp' -o -name '*.c' \) -not -path 'runtime/third_party/*' | sort)
[ "$k" -ge 100 ] || { echo "FAIL: only $k includes checked"; fail=1; }

[ "$fail" -eq 0 ] && echo "ok: $n paths, $m functions, $k includes, ${#allowed[@]} folder rules"
exit $fail
