#!/usr/bin/env bash
# The pictures of each .pde sketch against its C++ port, with the same mouse and keys (an events
# file, headless), compared byte for byte: the corpus's pixel sketches against their hand ports,
# and the chapter's four sketches (build/bin/pde/NAME) against sketches/NAME.cpp.
# Usage: test_pde_pixels.sh BIN_DIR PIXELS_DIR WORK_DIR
set -uo pipefail
bin=$1 dir=$2 work=$3
events="$dir/input.events"
rm -rf "$work" && mkdir -p "$work"
fail=0 n=0
compare() {  # name, pde executable, port executable
  local name=$1 pde=$2 port=$3
  mkdir -p "$work/$name/pde" "$work/$name/port"
  for side in pde port; do
    local exe=$pde
    [ $side = port ] && exe=$port
    if ! (cd "$work/$name/$side" && "$exe" --headless --events "$events" --out last.png >out.txt 2>err.txt); then
      echo "FAIL $name: $side exited $?: $(cat "$work/$name/$side/err.txt")"
      fail=1
      return
    fi
  done
  for png in "$work/$name/port"/*.png; do
    local f=$(basename "$png")
    n=$((n + 1))
    if ! cmp -s "$png" "$work/$name/pde/$f"; then
      echo "FAIL $name: $f differs from the C++ port's"
      fail=1
    fi
  done
}
for sketch in "$dir"/*/; do
  name=$(basename "$sketch")
  compare "$name" "$bin/pdepixels/$name" "$bin/pdepixels/${name}_port"
done
for name in ambient specular shininess emissive; do
  compare "chapter-$name" "$bin/pde/$name" "$bin/$name"
done
[ $fail -eq 0 ] && echo "pde_pixels: $n pictures equal to their C++ ports' (pde and chapter sketches)"
exit $fail
