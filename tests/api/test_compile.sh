#!/usr/bin/env bash
# Ports that use Java's spellings compile as they should: mousePressed, keyPressed and frameRate
# as variables and callbacks (with -Werror: no -Waddress "always true" left), and the callback
# forms that cannot be had here (mouseReleased(MouseEvent e), ...) fail to build with a message
# that says what to write instead. Usage: test_compile.sh CXX INCLUDE_DIR
set -u
cxx=$1
inc=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passes=0; fails=0
ok()  { passes=$((passes+1)); echo "ok   - $1"; }
bad() { fails=$((fails+1)); echo "FAIL - $1"; }
compile() { "$cxx" -std=c++17 -Wall -Wextra -Werror -fsyntax-only -I "$inc" -x c++ "$1" >"$tmp/out" 2>&1; }

cat >"$tmp/literal.cpp" <<'CPP'
#include "processing.h"
int presses = 0;
float spin = 0.0;
void setup() { size(200, 200, P3D); frameRate(30); pixelDensity(displayDensity()); }
void draw() {
  if (!mousePressed) lights();     // the variable
  if (keyPressed && key == 'a') spin += 0.1;
  if (frameRate < 10) println("slow: " + str(frameRate));
  float rate = frameRate();        // the old getter too
  if (pixelDensity * pixelWidth > 0 && focused) presses += 0;
  println(rate, presses);
}
void mousePressed() { presses++; }  // the callback
void keyPressed() { if (mouseIsPressed || keyIsPressed) presses--; }
void mouseWheel(MouseEvent event) { spin += event.getCount(); }
void mouseClicked() { mousePressed(); }
CPP
if compile "$tmp/literal.cpp"; then ok "a literal port with mousePressed/keyPressed/frameRate as variables and callbacks compiles with -Werror"
else bad "the literal port does not compile: $(head -c 600 "$tmp/out")"; fi

# Every unavailable form in one file (the compiler reports each redefinition): one build, and
# each form must fail with its own line saying what to write.
forms='form | the sketch line | what the error must say
mousePressed(MouseEvent)|void mousePressed(MouseEvent e) { }|write void mousePressed() { ... }
mouseReleased(MouseEvent)|void mouseReleased(MouseEvent e) { }|write void mouseReleased() { ... }
mouseClicked(MouseEvent)|void mouseClicked(MouseEvent e) { }|write void mouseClicked() { ... }
mouseDragged(MouseEvent)|void mouseDragged(MouseEvent e) { }|write void mouseDragged() { ... }
mouseMoved(MouseEvent)|void mouseMoved(MouseEvent e) { }|write void mouseMoved() { ... }
keyPressed(KeyEvent)|void keyPressed(KeyEvent e) { }|write void keyPressed() { ... }
keyReleased(KeyEvent)|void keyReleased(KeyEvent e) { }|write void keyReleased() { ... }
keyTyped(KeyEvent)|void keyTyped(KeyEvent e) { }|write void keyTyped() { ... }'
{ printf '#include "processing.h"\nvoid draw() {}\n'; tail -n +2 <<<"$forms" | cut -d'|' -f2; } >"$tmp/forms.cpp"
if compile "$tmp/forms.cpp"; then bad "the unavailable callback forms compile, but the runtime would never call them"
else
  while IFS='|' read -r form line want; do
    n=$(grep -n -F "$line" "$tmp/forms.cpp" | cut -d: -f1)
    # the error at the sketch's line n, and the note quoting processing.h's line that says what to write
    if grep -q "forms.cpp:$n:" "$tmp/out" && grep -qF "$want" "$tmp/out"; then ok "$form fails to build, saying: $want"
    else bad "$form: no error at line $n saying '$want': $(head -c 600 "$tmp/out")"; fi
  done < <(tail -n +2 <<<"$forms")
fi
echo "passed $passes, failed $fails"
[ "$fails" -eq 0 ]
