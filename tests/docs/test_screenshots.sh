#!/usr/bin/env bash
# Every screenshot in docs/screenshots.list exists and still matches what its program renders
# now (headless, same mouse and keys); every sketch and example has one.
# A pixel "differs" when a channel is off by more than 1% (2.55 levels); a few such pixels are
# allowed (MAX_DIFF, default 0.1% of the picture) so that a rounding change in a driver does
# not fail the test, but any change a person could see does.
# Usage: test_screenshots.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unset DISPLAY WAYLAND_DISPLAY
passes=0; fails=0
ok()  { passes=$((passes+1)); echo "ok   - $1"; }
bad() { fails=$((fails+1)); echo "FAIL - $1"; }

listed=()
i=0
while read -r out prog mouse keys; do
  [[ -z $out || $out == \#* ]] && continue
  i=$((i+1)); listed+=("$out")
  if [ ! -s "$src/$out" ]; then bad "$out: missing (run scripts/screenshots.sh)"; continue; fi
  if [ ! -x "$bin/$prog" ]; then bad "$out: the program $prog was not built"; continue; fi
  # shellcheck disable=SC2086
  "$src/scripts/shot_events.sh" $keys >"$tmp/ev$i"
  if ! "$bin/$prog" --headless --frames 1 --mouse "$mouse" --events "$tmp/ev$i" --out "$tmp/$i.png" >/dev/null 2>"$tmp/err$i"; then
    bad "$out: $prog failed: $(head -c 300 "$tmp/err$i")"; continue
  fi
  if [ "$(identify -format '%wx%h' "$src/$out")" != "$(identify -format '%wx%h' "$tmp/$i.png")" ]; then
    bad "$out: size differs from what $prog renders now"; continue
  fi
  n=$(compare -metric AE -fuzz 1% "$src/$out" "$tmp/$i.png" null: 2>&1)
  total=$(identify -format '%[fx:w*h]' "$tmp/$i.png")
  max=$(( total * ${MAX_DIFF_PERMILLE:-1} / 1000 ))
  if [[ $n =~ ^[0-9]+$ ]] && [ "$n" -le "$max" ]; then ok "$out matches $prog (differing pixels: $n of $total, at most $max)"
  else bad "$out no longer matches $prog --mouse $mouse ${keys:+keys $keys} ($n differing pixels of $total; run scripts/screenshots.sh)"; fi
done <"$src/docs/screenshots.list"

# every sketch and every example has a listed screenshot
has() { local x; for x in "${listed[@]}"; do [ "$x" = "$1" ] && return 0; done; return 1; }
for d in "$src"/examples/*/; do
  name=$(basename "$d"); [ -f "$d/$name.cpp" ] || continue
  if has "examples/$name/$name.png"; then ok "example $name has its screenshot listed"; else bad "example $name: no examples/$name/$name.png in docs/screenshots.list"; fi
done
for f in "$src"/sketches/*.cpp "$src"/sketches/*/; do
  [ -e "$f" ] || continue
  name=$(basename "${f%.cpp}")
  # a folder of sketch folders (sketches/pde: the chapter's .pde originals, whose pictures the
  # pde_pixels test holds equal to the C++ ports') is not a sketch of its own
  [ -f "$f" ] || [ -f "$f/$name.cpp" ] || [ -f "$f/$name.pde" ] || continue
  if has "docs/images/$name.png"; then ok "sketch $name has its screenshot listed"; else bad "sketch $name: no docs/images/$name.png in docs/screenshots.list"; fi
done

echo "screenshots: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
