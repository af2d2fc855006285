#!/usr/bin/env bash
# test_window.sh - real-window input tests: xdotool drives a sketch in an X window (Xvfb) and
# the test checks that mouse and keys reach it exactly as Processing delivers them.
#
#   test_window.sh input [BIN_DIR]   tests/sketches/input_probe: positions, pmouse, buttons,
#                                    drag, keys, auto-repeat, ESC (reads the probe's log)
#   test_window.sh image [BIN_DIR]   sketches/shininess: the real mouse at two x positions
#                                    changes the highlight; the window's frames (saved with
#                                    --events, and an `import` screenshot) match headless
#                                    runs with the same --mouse
#   test_window.sh all   [BIN_DIR]   both (the default)
#
# BIN_DIR defaults to build-win/bin beside this checkout. CTest runs each mode under
# `xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1`; run by hand, the script starts
# itself that way (P3D_XVFB=1 marks a private X server, so it never drives your desktop).
# Needs xdotool (and ImageMagick's import/compare for `image`); xev is optional (it proves
# that the X server really auto-repeated a held key). A missing tool skips (exit 77), or
# fails when the environment variable CI is set.
# Every wait has a deadline and every child runs under timeout (window_lib.sh).
# KEEP=1 keeps the work directory (logs, frames) even when the test passes.
set -u

mode=${1:-all}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${2:-$here/../../build-win/bin}
case $mode in input | image | all) ;; *) echo "usage: $0 [input|image|all] [BIN_DIR]" >&2; exit 2 ;; esac

source "$here/window_lib.sh"

# Never drive the desktop's own display (xdotool moves the real pointer): unless P3D_XVFB=1
# says this already runs in a private X server, start one.
if [ "${P3D_XVFB:-}" != 1 ]; then
  command -v xvfb-run >/dev/null || skip "xvfb-run is not installed (scripts/deps.sh test installs it)"
  exec xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1 bash "${BASH_SOURCE[0]}" "$@"
fi
[ -n "${DISPLAY:-}" ] || { echo "FAIL: P3D_XVFB=1 but DISPLAY is not set" >&2; exit 1; }
need=(xdotool timeout)
[ "$mode" = input ] || need+=(import compare convert identify)
for t in "${need[@]}"; do
  command -v "$t" >/dev/null || skip "$t is not installed (scripts/deps.sh test installs it)"
done
for exe in input_probe shininess; do
  [ "$mode" = image ] && [ $exe = input_probe ] && continue
  [ "$mode" = input ] && [ $exe = shininess ] && continue
  [ -x "$bin/$exe" ] || { echo "FAIL: $bin/$exe is not built" >&2; exit 1; }
done

window_init

# ------------------------------------------------------------------------------------------
test_input() {
  LOG=$work/input_probe.log
  # Park the pointer outside where the window will appear, so the sketch starts at (0, 0).
  xdo mousemove 1000 740
  start_sketch "$bin/input_probe"
  MARK=0
  wait_line 'setup width=400 height=300'
  wait_line "$(draw_re frame=3)"
  grep -qEx "$(draw_re frame=1 mouseX=0 mouseY=0 pmouseX=0 pmouseY=0 mouseIsPressed=0 keyIsPressed=0)" "$LOG" ||
    fail "the first draw() should see mouse (0,0), nothing pressed: $(grep -m1 '^draw' "$LOG")"

  # --- positions: exact sketch pixels, pmouse in handlers = previous event ------------------
  # (0,0) and the move back from it are the moves GLFW 3.3 on X11 swallows; see
  # reportIfSwallowed() in platform_glfw.cpp.
  local px=-1 py=-1 x y
  local moves="100,50 250,200 0,0 250,200 399,299 0,0 1,0 0,0 37,263 200,150"
  for xy in $moves; do
    x=${xy%,*} y=${xy#*,}
    mark
    xdo mousemove --window "$WID" "$x" "$y"
    if [ $px -lt 0 ]; then  # the first mouse event sets pmouse = mouse (no jump from 0,0)
      wait_line "mouseMoved mouseX=$x mouseY=$y pmouseX=$x pmouseY=$y"
    else
      wait_line "mouseMoved mouseX=$x mouseY=$y pmouseX=$px pmouseY=$py"
    fi
    wait_line "$(draw_re mouseX=$x mouseY=$y mouseIsPressed=0)"
    [ "$(count_since 'mouse(Moved|Dragged) .*')" = 1 ] || fail "one move to $x,$y gave $(count_since 'mouse(Moved|Dragged) .*') motion callbacks"
    px=$x py=$y
  done
  say "positions: $(wc -w <<<"$moves") moves, each one mouseMoved at the exact pixel, handler pmouse = previous event"

  # A move onto (0,0) and a click right after it (one xdotool run): the press is at (0,0).
  mark
  xdo mousemove --window "$WID" 0 0 click 1
  wait_line "mouseReleased mouseButton=37 mouseX=0 mouseY=0"
  [ "$(since_mark | grep -E '^mouse' | head -n 2 | tr '\n' '|')" = \
    "mouseMoved mouseX=0 mouseY=0 pmouseX=200 pmouseY=150|mousePressed mouseButton=37 mouseX=0 mouseY=0|" ] ||
    fail "move to (0,0) + click: $(since_mark | grep -E '^mouse' | head -n 3 | tr '\n' '|')"
  xdo mousemove --window "$WID" 200 150
  wait_line "mouseMoved mouseX=200 mouseY=150 pmouseX=0 pmouseY=0"

  # --- buttons ---------------------------------------------------------------------------
  local b name code
  for b in 1:LEFT:37 3:RIGHT:39 2:CENTER:3 8:BUTTON8:0; do
    IFS=: read -r b name code <<<"$b"
    mark
    xdo click "$b"
    wait_line "mousePressed mouseButton=$code mouseX=200 mouseY=150"
    wait_line "mouseReleased mouseButton=$code mouseX=200 mouseY=150"
    wait_line "$(draw_re mouseX=200 mouseY=150 mouseIsPressed=0)"
    [ "$(count_since 'mouse(Moved|Dragged) .*')" = 0 ] || fail "a click ($name) produced motion callbacks"
  done
  say "buttons: LEFT=37 RIGHT=39 CENTER=3, X button 8 -> 0 (as PSurfaceJOGL)"

  # --- drag: mouseDragged (not mouseMoved), mouseIsPressed true in every draw -------------------
  mark
  xdo mousemove --window "$WID" 50 60
  wait_line "mouseMoved mouseX=50 mouseY=60 pmouseX=200 pmouseY=150"
  mark
  xdo mousedown 1
  wait_line "mousePressed mouseButton=37 mouseX=50 mouseY=60"
  wait_line "$(draw_re mouseX=50 mouseY=60 mouseIsPressed=1)"
  xdo mousemove --window "$WID" 80 90
  wait_line "mouseDragged mouseX=80 mouseY=90 pmouseX=50 pmouseY=60"
  wait_line "$(draw_re mouseX=80 mouseY=90 pmouseX='-?[0-9]+' mouseIsPressed=1)"
  xdo mousemove --window "$WID" 110 120
  wait_line "mouseDragged mouseX=110 mouseY=120 pmouseX=80 pmouseY=90"
  wait_line "$(draw_re mouseX=110 mouseY=120 mouseIsPressed=1)"
  xdo mouseup 1
  wait_line "mouseReleased mouseButton=37 mouseX=110 mouseY=120"
  wait_line "$(draw_re mouseX=110 mouseY=120 mouseIsPressed=0)"
  # Between the press and the release: no mouseMoved, and every draw saw mouseIsPressed=1.
  local seg
  seg=$(since_mark | sed -n '/^mousePressed/,/^mouseReleased/p')
  ! grep -q '^mouseMoved' <<<"$seg" || fail "mouseMoved during a drag: $(grep '^mouseMoved' <<<"$seg")"
  ! grep -q '^draw .*mouseIsPressed=0' <<<"$seg" || fail "a draw() during the drag saw mouseIsPressed=0"
  mark
  xdo mousemove --window "$WID" 200 150
  wait_line "mouseMoved mouseX=200 mouseY=150 pmouseX=110 pmouseY=120"
  wait_line "$(draw_re mouseX=200 mouseY=150 mouseIsPressed=0)"
  say "drag: $(grep -c '^draw .*mouseIsPressed=1' <<<"$seg") draws with mouseIsPressed=1, mouseDragged with pmouse, release ends it"

  # --- keys (the pointer stays in the window: it holds the focus) --------------------------
  local keys_from
  keys_from=$(wc -l <"$LOG")
  tap() {  # tap XDOTOOL_KEYS KEY KEYCODE: waits for that key's keyReleased
    mark
    xdo key "$1"
    wait_line "keyReleased key=$2 keyCode=$3"
  }
  tap a 97 65
  grep -qx 'keyPressed key=97 keyCode=65' <(since_mark) || fail "'a': no keyPressed key=97 keyCode=65"
  tap shift+a 65 65
  wait_line 'keyPressed key=65535 keyCode=16'
  wait_line 'keyPressed key=65 keyCode=65'
  wait_line 'keyReleased key=65535 keyCode=16'
  tap shift+1 33 49  # the character comes from the layout: '!', keyCode is the key's VK_1
  tap space 32 32
  tap 7 55 55
  local k
  for k in Up:38 Down:40 Left:37 Right:39; do
    tap "${k%:*}" 65535 "${k#*:}"
    grep -qx "keyPressed key=65535 keyCode=${k#*:}" <(since_mark) || fail "${k%:*}: no keyPressed key=CODED keyCode=${k#*:}"
  done
  for k in Return:10 Tab:9 BackSpace:8 Delete:127; do
    tap "${k%:*}" "${k#*:}" "${k#*:}"
    grep -qx "keyPressed key=${k#*:} keyCode=${k#*:}" <(since_mark) || fail "${k%:*}: no keyPressed key=keyCode=${k#*:}"
  done
  say "keys: a, shift+a, shift+1, space, 7, arrows (CODED), Enter/Tab/Backspace/Delete"

  # --- a held key: auto-repeat is dropped (one keyPressed, one keyTyped per physical press) -----
  local xevlog=$work/xev.log xevpid=
  if command -v xev >/dev/null; then
    timeout 30 stdbuf -oL xev -id "$WID" -event keyboard >"$xevlog" 2>&1 &
    xevpid=$!
    pids+=("$xevpid")
    sleep 0.3  # let xev select its events (only the repeat count below depends on it)
  fi
  mark
  local hold_from=$MARK
  xdo keydown b
  wait_line 'keyPressed key=98 keyCode=66'
  wait_line "$(draw_re keyIsPressed=1 key=98)"
  local repeats=unknown start=$SECONDS
  if [ -n "$xevpid" ]; then
    # Hold until the X server has auto-repeated the key (xev sees each repeat as a press).
    until [ "$(grep -c '^KeyPress event' "$xevlog")" -ge 6 ]; do
      ((SECONDS - start >= WAIT)) && fail "the X server never auto-repeated the held key (xev saw $(grep -c '^KeyPress event' "$xevlog") presses)"
      sleep 0.05
    done
  else
    sleep 1.5  # no xev: hold well past the X server's default 660 ms repeat delay
  fi
  mark
  wait_line "$(draw_re keyIsPressed=1 key=98)"  # still held in draw() after the repeats
  xdo keyup b
  wait_line 'keyReleased key=98 keyCode=66'
  wait_line "$(draw_re keyIsPressed=0)"
  [ -n "$xevpid" ] && { kill "$xevpid" 2>/dev/null; wait "$xevpid" 2>/dev/null; repeats=$(($(grep -c '^KeyPress event' "$xevlog") - 1)); }
  MARK=$hold_from
  [ "$(count_since 'keyPressed .*')" = 1 ] || fail "a held key gave $(count_since 'keyPressed .*') keyPressed calls (auto-repeat must be dropped)"
  [ "$(count_since 'keyTyped .*')" = 1 ] || fail "a held key gave $(count_since 'keyTyped .*') keyTyped calls"
  [ "$(count_since 'keyReleased .*')" = 1 ] || fail "a held key gave $(count_since 'keyReleased .*') keyReleased calls"
  say "hold: 1 keyPressed, 1 keyTyped, 1 keyReleased while the X server auto-repeated $repeats times"

  # --- two keys held: keyIsPressed stays true until the last one is up --------------------------
  mark
  xdo keydown shift
  wait_line 'keyPressed key=65535 keyCode=16'
  xdo keydown c
  wait_line 'keyPressed key=67 keyCode=67'
  xdo keyup c
  wait_line 'keyReleased key=67 keyCode=67'
  mark
  wait_line "$(draw_re keyIsPressed=1)"  # shift is still down
  xdo keyup shift
  wait_line 'keyReleased key=65535 keyCode=16'
  wait_line "$(draw_re keyIsPressed=0)"
  say "keyIsPressed: true while shift is still held after C is released"

  # keyTyped: exactly once per printable press, in order, never for coded or control keys.
  local typed expect="97 65 33 32 55 98 67"
  MARK=$keys_from
  typed=$(since_mark | sed -n 's/^keyTyped key=\(-*[0-9]*\) keyCode=-*[0-9]*$/\1/p' | tr '\n' ' ')
  [ "${typed% }" = "$expect" ] || fail "keyTyped keys were '${typed% }', expected '$expect'"
  # Processing (PSurfaceJOGL) posts keyTyped with keyCode 0; report what this runtime does.
  local tcode
  tcode=$(since_mark | sed -n 's/^keyTyped key=[0-9]* keyCode=\(-*[0-9]*\)$/\1/p' | sort -u | tr '\n' ' ')
  [ "$tcode" = "0 " ] || say "note: keyCode inside keyTyped() is ${tcode% } here; Processing's P3D has 0 (input.cpp, see report)"
  say "keyTyped: exactly '$expect'"

  # --- regression: a key press that brings no character (ctrl+a) must not lend its slot -------
  # (platform_glfw.cpp once kept an index into the previous poll's events, so the '1' of a
  # later keypad key landed on xdotool's Num_Lock press: keyPressed key=49 keyCode=282.)
  mark
  xdo key ctrl+a
  wait_line 'keyReleased key=65535 keyCode=17'
  wait_line 'keyReleased key=97 keyCode=65'
  xdo key KP_1
  wait_line 'keyReleased key=-?[0-9]+ keyCode=321'
  ! since_mark | grep -E '^key(Pressed|Typed) key=[0-9]+ keyCode=282$' | grep -vq 'key=65535 ' ||
    fail "a character landed on the wrong key: $(since_mark | grep 'keyCode=282' | head -n 1)"
  if since_mark | grep -q 'keyCode=282$'; then
    say "ctrl+a then KP_1: xdotool's Num_Lock press stays key=CODED (no stray character)"
  else
    say "ctrl+a then KP_1: (xdotool sent no Num_Lock here; the regression check was not exercised)"
  fi

  # --- pmouse in draw(): the previous draw's mouse (the whole log) -----------------------------
  local pm
  pm=$(awk '
    /^mouse/ && !seen { seen = 1; first = 1 }
    /^draw / {
      for (i = 2; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
      if (n && v["frame"] != lastf + 1) { print "frame " v["frame"] " follows frame " lastf; exit }
      ex = (n && !first) ? lastx : v["mouseX"]; ey = (n && !first) ? lasty : v["mouseY"]
      if (v["pmouseX"] != ex || v["pmouseY"] != ey) {
        print "frame " v["frame"] ": pmouse " v["pmouseX"] "," v["pmouseY"] ", expected " ex "," ey; exit
      }
      if (v["pmouseX"] != v["mouseX"] || v["pmouseY"] != v["mouseY"]) moved++
      if (seen) first = 0
      lastx = v["mouseX"]; lasty = v["mouseY"]; lastf = v["frame"]; n++
    }
    END { if (n) print "ok " n " " moved + 0 }' "$LOG")
  case $pm in ok*) ;; *) fail "pmouse in draw(): $pm" ;; esac
  set -- $pm
  [ "$3" -ge 10 ] || fail "only $3 draws saw the mouse move: pmouse was hardly tested"
  say "pmouse in draw(): equals the previous draw's mouse in all $2 draws ($3 with motion); frames consecutive"

  # --- ESC ends the sketch with exit code 0, after keyPressed, before another draw ------------------
  mark
  xdo key Escape
  wait_exit 5
  [ "$RC" = 0 ] || fail "ESC: exit code $RC, expected 0"
  grep -qx 'keyPressed key=27 keyCode=27' <(since_mark) || fail "ESC: no keyPressed key=27 keyCode=27"
  ! since_mark | grep -q '^keyTyped' || fail "ESC: keyTyped was called"
  ! since_mark | sed -n '/^keyPressed key=27/,$p' | grep -q '^draw' || fail "ESC: draw() ran after ESC"
  say "ESC: keyPressed key=27 keyCode=27, exit code 0, ${EXIT_MS} ms after the key"
}

# ------------------------------------------------------------------------------------------
# ae A B: pixels that differ by more than 1% (ImageMagick's AE metric).
ae() { compare -fuzz 1% -metric AE "$1" "$2" null: 2>&1 | sed 's/ .*//'; }
test_image() {
  LOG=$work/shininess.log
  local x1=20 x2=380 y=150 f1=120 f2=360
  local ref1=$work/headless-$x1.png ref2=$work/headless-$x2.png
  for x in $x1 $x2; do
    timeout 60 "$bin/shininess" --headless --mouse "$x,$y" --frames 3 --out "$work/headless-$x.png" \
      >/dev/null 2>"$work/stderr.txt" || fail "headless shininess --mouse $x,$y failed"
  done
  # The saves are frame-numbered: the pointer must be at x1 before frame f1 and at x2 before
  # f2; at 60 fps that leaves 2 s and 4 s to react to the window and to the first saved frame.
  printf '%s save %s\n' $f1 "$work/window-$x1.png" $f2 "$work/window-$x2.png" >"$work/events.txt"
  xdo mousemove 1000 740
  start_sketch "$bin/shininess" --events "$work/events.txt"
  xdo mousemove --window "$WID" $x1 $y
  local start=$SECONDS
  until [ -s "$work/window-$x1.png" ]; do
    ((SECONDS - start >= WAIT)) && fail "shininess never saved frame $f1"
    kill -0 "$PID" 2>/dev/null || fail "shininess ended before frame $f1"
    sleep 0.02
  done
  xdo mousemove --window "$WID" $x2 $y
  start=$SECONDS
  until [ -s "$work/window-$x2.png" ]; do
    ((SECONDS - start >= WAIT)) && fail "shininess never saved frame $f2"
    kill -0 "$PID" 2>/dev/null || fail "shininess ended before frame $f2"
    sleep 0.02
  done
  sleep 0.1  # let the file be written completely and a few more frames be shown
  timeout 20 import -window "$WID" "$work/screenshot-$x2.png" || fail "import -window $WID failed"
  xdo key Escape
  wait_exit 5
  [ "$RC" = 0 ] || fail "shininess: exit code $RC after ESC, expected 0"

  local w1=$work/window-$x1.png w2=$work/window-$x2.png shot=$work/screenshot-$x2.png
  local size
  size=$(identify -format '%wx%h' "$shot")
  [ "$size" = 400x300 ] || fail "the screenshot is $size, expected 400x300"
  local a11 a12 a22 a21 as2 as1 aref box
  a11=$(ae "$w1" "$ref1") a12=$(ae "$w1" "$ref2") a22=$(ae "$w2" "$ref2") a21=$(ae "$w2" "$ref1")
  as2=$(ae "$shot" "$ref2") as1=$(ae "$shot" "$ref1") aref=$(ae "$ref1" "$ref2")
  say "pixels differing >1% (of 120000): window@$x1 vs headless@$x1: $a11, vs headless@$x2: $a12"
  say "  window@$x2 vs headless@$x2: $a22, vs headless@$x1: $a21; screenshot@$x2 vs headless@$x2: $as2, vs @$x1: $as1"
  say "  headless@$x1 vs headless@$x2: $aref; exact RMSE window@$x2 vs headless: $(compare -metric RMSE "$w2" "$ref2" null: 2>&1)"
  # Same renderer (Mesa) both ways: the frames should agree to within a few pixels, and each
  # far better than with the other mouse position.
  local tol=$((aref / 50))
  [ "$aref" -ge 2000 ] || fail "the two mouse positions barely differ headless ($aref pixels)"
  [ "$a11" -le "$tol" ] && [ "$a12" -gt "$tol" ] || fail "window frame at x=$x1 does not match headless --mouse $x1,$y ($a11 px vs $a12)"
  [ "$a22" -le "$tol" ] && [ "$a21" -gt "$tol" ] || fail "window frame at x=$x2 does not match headless --mouse $x2,$y ($a22 px vs $a21)"
  [ "$as2" -le "$tol" ] && [ "$as1" -gt "$tol" ] || fail "screenshot at x=$x2 does not match headless --mouse $x2,$y ($as2 px vs $as1)"
  # The two window frames differ only around the highlight: up and right of the sphere's
  # centre (200,150), as the light shines along (-.5, .5, -1) (from the upper right, front).
  box=$(convert "$w1" "$w2" -compose difference -composite -colorspace gray -threshold 2% -format '%@' info:)
  local bw bh bx by
  IFS='x+' read -r bw bh bx by <<<"$box"
  local cx=$((bx + bw / 2)) cy=$((by + bh / 2))
  say "  window@$x1 vs window@$x2 differ in $box (centre $cx,$cy); the sphere spans 100..300 x 50..250"
  ((bx >= 100 && by >= 50 && bx + bw <= 300 && by + bh <= 250)) || fail "differences outside the sphere: $box"
  ((cx > 200 && cx < 260 && cy > 90 && cy < 150)) || fail "differences not centred on the highlight: $box"
  # Issue 17: Xvfb's GL is llvmpipe, a software rasteriser, so in the window the CPU renderer
  # draws (GL only shows its picture) and the picture is the headless one exactly (the
  # pointer is outside the window: the mouse stays at --mouse); --renderer gl draws with GL.
  local counters
  xdo mousemove 1000 740
  counters=$(timeout 60 "$bin/shininess" --mouse 200,150 --frames 3 --counters --out "$work/window-cpu.png" 2>/dev/null)
  grep -q 'renderer=cpu backend="window (GLFW)"' <<<"$counters" || fail "software GL in a window: not the CPU renderer ($counters)"
  timeout 60 "$bin/shininess" --headless --mouse 200,150 --frames 3 --out "$work/headless-cpu.png" >/dev/null 2>&1
  cmp -s "$work/window-cpu.png" "$work/headless-cpu.png" || fail "the CPU renderer's window frame differs from headless"
  counters=$(timeout 60 "$bin/shininess" --renderer gl --frames 3 --counters --out "$work/window-gl.png" 2>/dev/null)
  grep -q 'renderer=gl backend="window (GLFW)"' <<<"$counters" || fail "--renderer gl in a window: not GL ($counters)"
  say "  window on llvmpipe: renderer=cpu, its frame identical to headless; --renderer gl: renderer=gl"
}

case $mode in
  input) test_input ;;
  image) test_image ;;
  all) test_input; test_image ;;
esac
ok=1
say "PASS ($mode)"
