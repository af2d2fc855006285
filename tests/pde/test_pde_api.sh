#!/usr/bin/env bash
# pde2cpp's tables against the headers: api_sketch writes a sketch that calls every entry (each
# function, variable, constant and library member, with parameters of its Java types), pde2cpp
# translates it, and the port must compile against processing.h and pde/java.h with the flags of
# a translated sketch (a wrong or missing C++ spelling is an error at the entry's generated line,
# under a comment that names it).
# Usage: test_pde_api.sh API_SKETCH PDE2CPP BUILD_DIR WORK_DIR
set -uo pipefail
gen=$1 pde2cpp=$2 build=$3 work=$4
rm -rf "$work" && mkdir -p "$work/ApiCalls"
"$gen" "$work/ApiCalls" || exit 1
"$pde2cpp" -o "$work/ApiCalls.cpp" "$work/ApiCalls" || { echo "FAIL: pde2cpp rejected a table entry (above)"; exit 1; }
# the compile command of a translated sketch, without its precompiled header and output
cmd=$(grep "\"command\": .*CMakeFiles/pde_ambient.dir/" "$build/compile_commands.json" | head -1 |
      sed 's/^ *"command": "//; s/",\{0,1\}$//; s/\\"/"/g; s/ -o [^ ]*//; s/ -include [^ ]*cmake_pch.hxx//; s/ -c [^ ]*$//')
[ -n "$cmd" ] || { echo "FAIL: no compile command for pde_ambient in $build/compile_commands.json"; exit 1; }
if ! (cd "$build" && eval "$cmd -fsyntax-only -Werror -Wno-unused-variable -Wno-unused-but-set-variable -c $work/ApiCalls.cpp") \
      >"$work/compile.log" 2>&1; then
  grep -B2 -A3 ': error' "$work/compile.log" | head -60
  echo "FAIL: a table entry's C++ does not compile (the .pde line above; the entry is named in the comment over it)"
  exit 1
fi
echo "pde_api: every entry of pde2cpp's tables compiles against processing.h and pde/java.h"
