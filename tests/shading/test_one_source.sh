#!/usr/bin/env bash
# Each lighting function is defined in exactly one file, runtime/shading/lighting.h, the text
# both renderers compile (the CPU renderer as C++, the GL renderer as GLSL), and no renderer
# reads the double-precision reference runtime/shading/brdf.h.
#
# The functions are the ones lighting.h defines (each definition there starts with INLINE),
# plus the old GLSL names of the per-light sum. A definition is a line that starts, after
# spaces and specifiers (inline, static, INLINE), with a return type and the name, then "(".
# The independent references are not searched: brdf.h (the double reference the tests hold
# lighting.h to) and its tests (tests/brdf), runtime/tools/raycast_reference.cpp (the
# speed-vs-error reference), tests/reference (the pixel tests' reference), nor this test's
# folder; nor the calculator runtime/tools/brdf.cpp, whose table forwards each name to one of
# the two texts.
# Usage: test_one_source.sh SOURCE_DIR
set -u
src=${1:?source dir}
cd "$src" || exit 1
lighting=runtime/shading/lighting.h
names=$(sed -n 's/^INLINE [A-Za-z0-9_]* \([A-Za-z0-9_]*\)(.*/\1/p' "$lighting" | sort -u)
[ "$(echo "$names" | wc -w)" -ge 20 ] || { echo "FAIL: found only: $names"; exit 1; }
# Where each must be: the shared functions in lighting.h; GLSL's shade(), which only reads the
# uniforms and calls shadeLight(), in p3d_shade.glsl; the old per-light code nowhere.
want_of() {
  case $1 in
    shade) echo runtime/render/shaders/p3d_shade.glsl ;;
    lightTerms | slotCode) echo "" ;;
    *) echo "$lighting" ;;
  esac
}
names="$names shade lightTerms slotCode"
files=$(find runtime examples sketches tests -type f | grep -E '\.(h|hpp|cpp|c|glsl|vert|frag)$' |
        grep -v -e '^runtime/shading/brdf\.h$' -e '^runtime/tools/raycast_reference\.' -e '^runtime/tools/brdf\.cpp$' \
                -e '^tests/reference/' -e '^tests/brdf/' -e '^tests/shading/' -e '^runtime/third_party/' | sort)
fail=0
for n in $names; do
  re="^[[:space:]]*((inline|static|INLINE|constexpr)[[:space:]]+)*[A-Za-z_][A-Za-z0-9_:<>]*[[:space:]&*]+$n[[:space:]]*\("
  where=$(grep -nE "$re" $files 2>/dev/null | grep -vE '^[^:]*:[0-9]+:[[:space:]]*(return|else|case)[[:space:]]' |
          cut -d: -f1 | sort -u)
  count=$(echo "$where" | grep -c . )
  want=$(want_of "$n")
  if [ -z "$want" ]; then
    [ "$count" -eq 0 ] || { echo "FAIL: $n() is defined again in: $where"; fail=1; }
  elif [ "$count" -ne 1 ] || [ "$where" != "$want" ]; then
    echo "FAIL: $n() must be defined once, in $want; defined in: ${where:-nowhere}"; fail=1
  fi
done
# The renderers (and the API, the platform, the frame loop) never include the reference.
refs=$(grep -lE '#include.*brdf\.h' $(echo "$files" | grep -E '^runtime/(render|core|api|main|platform|shading)/'))
[ -z "$refs" ] || { echo "FAIL: the double reference brdf.h is included by: $refs"; fail=1; }
[ "$fail" -eq 0 ] && echo "ok: $(echo $names | wc -w) lighting functions, each defined once"
exit $fail
