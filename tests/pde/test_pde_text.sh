#!/usr/bin/env bash
# The printed output of each text sketch's C++ port against a real Java run of the same .pde
# (tests/pde/java/PdeRun.java): the same lines, and the same Java exception at the same line.
# Usage: test_pde_text.sh BIN_DIR CORPUS_DIR JAVA_DIR WORK_DIR
set -uo pipefail
bin=$1 corpus=$2 java=$3 work=$4
if ! command -v javac >/dev/null || ! command -v java >/dev/null; then
  echo "pde_text: no javac/java here (Debian: openjdk-17-jdk-headless; scripts/deps.sh test installs it): skipped"
  exit 77
fi
rm -rf "$work" && mkdir -p "$work/classes" "$work/cpp"
javac -d "$work/classes" "$java"/*.java || { echo "pde_text: the Java harness does not compile"; exit 1; }
sketches=("$corpus"/*/)
java -cp "$work/classes" PdeRun "$work/java" 1 "${sketches[@]}" || { echo "pde_text: the Java run failed"; exit 1; }
fail=0 n=0
for dir in "${sketches[@]}"; do
  name=$(basename "$dir")
  frames=$(grep -ho '// frames: [0-9]*' "$dir"/*.pde | head -1 | grep -o '[0-9]*$')
  out="$work/cpp/$name"
  "$bin/$name" --headless --frames "${frames:-1}" --out "$work/cpp/$name.png" >"$out.out" 2>"$out.err"
  rc=$?
  n=$((n + 1))
  if ! cmp -s "$work/java/$name.out" "$out.out"; then
    echo "FAIL $name: printed output differs from Java's (< Java, > C++):"
    diff "$work/java/$name.out" "$out.out" | head -20
    fail=1
  fi
  if [ -f "$work/java/$name.exc" ]; then
    IFS='|' read -r cls msg tab line <"$work/java/$name.exc"
    err=$(cat "$out.err")
    if [ $rc -ne 1 ] || [[ "$err" != *"$cls"* ]] || [[ "$err" != *"$tab:$line "* ]]; then
      echo "FAIL $name: Java stops with $cls at $tab:$line; the C++ port (exit $rc) said: $err"
      fail=1
    fi
    # Java 17's NullPointerException and ClassCastException messages name its own classes
    if [ "$cls" != NullPointerException ] && [ "$cls" != ClassCastException ] && [ -n "$msg" ] && [[ "$err" != *"$cls: $msg ("* ]]; then
      echo "FAIL $name: Java's message is '$cls: $msg'; the C++ port said: $err"
      fail=1
    fi
  elif [ $rc -ne 0 ]; then
    echo "FAIL $name: exit $rc where Java ran to the end: $(cat "$out.err")"
    fail=1
  fi
done
[ $fail -eq 0 ] && echo "pde_text: $n sketches print what Java prints"
exit $fail
