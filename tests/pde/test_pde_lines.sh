#!/usr/bin/env bash
# A C++ compiler error in a translated sketch names the .pde tab and line (the #line directives):
# each call of a function is made to fail to compile (a deleted template overload after the
# includes, which fits the call's arguments exactly), and g++ must report every failing place at
# the .pde line of that call.
# Usage: test_pde_lines.sh BUILD_DIR SKETCH_DIR TARGET
set -uo pipefail
build=$1 dir=$2 target=$3
name=$(basename "$dir")
cpp="$build/pde/$target/$name.cpp"
cmd=$(grep "\"command\": .*CMakeFiles/$target.dir/" "$build/compile_commands.json" | head -1 |
      sed 's/^ *"command": "//; s/",\{0,1\}$//; s/\\"/"/g; s/ -o [^ ]*//; s/ -include [^ ]*cmake_pch.hxx//; s/ -c [^ ]*$//')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
[ -n "$cmd" ] || { echo "FAIL: no compile command for $target"; exit 1; }
fail=0 n=0
for fn in sphere translate background; do
  want=$(grep -Hn "\b$fn(" "$dir"/*.pde | sed 's|^\([^:]*\):\([0-9]*\):.*|\1:\2|' | sort -u)
  sed "s|^#include \"pde/java.h\"|&\ntemplate <class... T> void $fn(T...) = delete;|" "$cpp" >"$work/$fn.cpp"
  got=$(cd "$build" && eval "$cmd -fsyntax-only -c $work/$fn.cpp" 2>&1 |
        grep -o '[^ ]*\.pde:[0-9]*:[0-9]*: error' | sed 's|:[0-9]*: error||' | sort -u)
  n=$((n + 1))
  if [ "$want" != "$got" ]; then
    echo "FAIL $fn: calls at"; echo "$want"; echo "errors reported at"; echo "$got"
    fail=1
  fi
done
[ $fail -eq 0 ] && echo "pde_lines: $n functions, each error at the .pde line of its call"
exit $fail
