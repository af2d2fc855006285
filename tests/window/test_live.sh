#!/usr/bin/env bash
# test_live.sh - the chapter sketches live in a real X window (Xvfb), driven by xdotool,
# each picture checked against a hand-derived prediction (picture_math.sh) and against a
# headless run with the same input (the headless renderer is checked against the independent
# reference by tests/pixels).
#
#   test_live.sh mouse  [BIN_DIR]  ambient: the lit spot follows the mouse to where the light
#                                  direction puts it; shininess: the highlight stays put and
#                                  shrinks as mouseX raises the shininess, by the predicted area
#   test_live.sh keys   [BIN_DIR]  ambient 'a' and 'l' (with the original's fall-through) and
#                                  emissive 'e' change the pixels as the code says
#   test_live.sh close  [BIN_DIR]  the close button (WM_DELETE_WINDOW) and ESC end the sketch
#                                  with exit code 0, after its exit path (--out, --stats) ran
#   test_live.sh replay [BIN_DIR]  --record in the window, --headless --events replays it:
#                                  the same callbacks in the same frames, the same last picture
#   test_live.sh resize [BIN_DIR]  not resizable by default; resized anyway (2x, and wide),
#                                  mouseX/mouseY stay in sketch pixels, the picture is letterboxed
#   test_live.sh title  [BIN_DIR]  the title shows the frame rate, updated about twice a second
#
# Run by hand it starts itself under xvfb-run; CTest runs one mode per test. Needs xdotool,
# ImageMagick, xprop (x11-utils); `close` also needs BIN_DIR/wm_delete (built with the tests
# when Xlib's headers are there, libx11-dev). A missing tool skips (77), or fails under CI.
set -u
mode=${1:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${2:-$here/../../build/bin}
case $mode in mouse | keys | close | replay | resize | title) ;;
  *) echo "usage: $0 mouse|keys|close|replay|resize|title [BIN_DIR]" >&2; exit 2 ;; esac
source "$here/window_lib.sh"
source "$here/picture_math.sh"
if [ "${P3D_XVFB:-}" != 1 ]; then
  command -v xvfb-run >/dev/null || skip "xvfb-run is not installed (scripts/deps.sh test installs it)"
  exec xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1 bash "${BASH_SOURCE[0]}" "$@"
fi
[ -n "${DISPLAY:-}" ] || { echo "FAIL: P3D_XVFB=1 but DISPLAY is not set" >&2; exit 1; }
for t in xdotool timeout import compare convert identify xprop; do
  command -v "$t" >/dev/null || skip "$t is not installed (scripts/deps.sh test installs it)"
done
if [ "$mode" = close ] && [ ! -x "$bin/wm_delete" ]; then
  skip "$bin/wm_delete is not built (Xlib headers missing: scripts/deps.sh test installs libx11-dev)"
fi
window_init

FLOG=/dev/null  # the running sketch's --frame-log
REC=/dev/null   # and its --record file
FMARK=0
fmark() { FMARK=$(wc -l <"$FLOG"); }
# wait_frame ERE: a --frame-log line after the mark matches, then two more frames are shown
# (so a screenshot taken next shows that state, whatever frame the server is painting).
wait_frame() {
  local start=$SECONDS n
  until n=$(tail -n +"$((FMARK + 1))" "$FLOG" | grep -nE -m1 -- "$1" | cut -d: -f1) && [ -n "$n" ]; do
    [ -n "$PID" ] && ! kill -0 "$PID" 2>/dev/null && fail "the sketch ended while waiting for a frame /$1/"
    ((SECONDS - start >= WAIT)) && fail "no frame /$1/ within ${WAIT}s (last: $(tail -n 1 "$FLOG"))"
    sleep 0.02
  done
  local want=$((FMARK + n + 2))
  until [ "$(wc -l <"$FLOG")" -ge $want ]; do
    ((SECONDS - start >= WAIT)) && fail "the sketch stopped drawing"
    sleep 0.02
  done
}
# live EXE ARGS...: start a chapter sketch in the window with a frame log and a --record
# file (REC: tells in which frame a key arrived).
live() {
  local exe=$1
  shift
  LOG=$work/$exe.out FLOG=$work/$exe.frames REC=$work/$exe.rec
  : >"$FLOG"
  FMARK=0
  xdo mousemove 1000 740
  start_sketch "$bin/$exe" --frame-log "$FLOG" --record "$REC" "$@"
  wait_frame 'frame=3 '
}
# press_key K: xdotool taps K; waits until the sketch got its release (REC names the frame
# it arrived in) and that frame and two more are shown.
press_key() {
  local before start=$SECONDS f
  before=$(wc -l <"$REC")
  fmark
  xdo key "$1"
  until f=$(tail -n +"$((before + 1))" "$REC" | sed -n "s/^\([0-9]*\) keyup $1\$/\1/p" | head -n 1) && [ -n "$f" ]; do
    ((SECONDS - start >= WAIT)) && fail "key $1 never reached the sketch (--record: $(tail -n 3 "$REC" | tr '\n' '|'))"
    sleep 0.02
  done
  wait_frame "frame=$f "
}
# point X Y: move the pointer to window pixel (X, Y) and wait until draw() has seen it.
point() {
  fmark
  xdo mousemove --window "$WID" "$1" "$2"
  wait_frame "mouseX=$1 mouseY=$2 "
}
shot() { timeout 20 import -window "$WID" "$1" || fail "import -window $WID failed"; }
quit() {  # ESC, exit code 0
  xdo key Escape
  wait_exit 10
  [ "$RC" = 0 ] || fail "exit code $RC after ESC, expected 0"
}
# headless EXE OUT ARGS...: the same sketch off-screen
headless() {
  local exe=$1 out=$2
  shift 2
  timeout 60 "$bin/$exe" --headless --out "$out" "$@" >/dev/null 2>"$work/headless.err" ||
    fail "headless $exe $* failed: $(cat "$work/headless.err")"
}
ae() { compare -metric AE "$1" "$2" null: 2>&1 | sed 's/ .*//'; }  # pixels that differ at all
near() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; exit !(d <= t && d >= -t) }'; }
within() { awk -v a="$1" -v b="$2" -v lo="$3" -v hi="$4" 'BEGIN { exit !(b > 0 && a / b >= lo && a / b <= hi) }'; }
# same_as_headless SHOT REF WHAT: the window's picture is the headless one
same_as_headless() {
  local d
  d=$(ae "$1" "$2")
  [ "$d" = 0 ] || fail "$3: the window's picture differs from headless in $d pixels ($1 vs $2)"
}

# ------------------------------------------------------------------------------------------
test_mouse() {
  # ambient: the lit spot (red = 255 * N.L, pixels with red >= 240) sits where the light's
  # direction map(mouseX..), map(mouseY..) puts it (predict_lit), and so moves with the mouse.
  live ambient
  local pos m p last_x=-1
  for pos in 40,150 200,150 360,150 200,30 200,270; do
    point "${pos%,*}" "${pos#*,}"
    shot "$work/ambient-$pos.png"
    read -r mn mx my _ <<<"$(red_blob "$work/ambient-$pos.png" 240)"
    read -r pn px py <<<"$(predict_lit "${pos%,*}" "${pos#*,}" 240)"
    say "ambient mouse $pos: lit spot ($mx, $my), $mn px; predicted ($px, $py), $pn px"
    near "$mx" "$px" 1.5 && near "$my" "$py" 1.5 || fail "ambient at $pos: lit spot at ($mx, $my), predicted ($px, $py)"
    within "$mn" "$pn" 0.85 1.15 || fail "ambient at $pos: lit spot of $mn pixels, predicted $pn"
    if [ "${pos#*,}" = 150 ]; then  # along the x sweep the spot moves right, as the mouse does
      awk -v a="$mx" -v b="$last_x" 'BEGIN { exit !(a > b + 50) }' || fail "ambient: the lit spot did not move right with the mouse ($last_x -> $mx)"
      last_x=$mx
    fi
  done
  quit

  # shininess: red = 255 * (N.H)^s, s = map(mouseX, 0, 400, 1, 500): the highlight does not
  # move (the light and eye are fixed), it tightens; its area follows predict_highlight.
  live shininess
  local last_n=999999
  for pos in 20,150 100,150 200,150 380,150; do
    point "${pos%,*}" "${pos#*,}"
    shot "$work/shininess-$pos.png"
    read -r mn mx my _ <<<"$(red_blob "$work/shininess-$pos.png" 128)"
    read -r pn px py <<<"$(predict_highlight "${pos%,*}" 128)"
    say "shininess mouse $pos: highlight ($mx, $my), $mn px; predicted ($px, $py), $pn px"
    near "$mx" "$px" 1.5 && near "$my" "$py" 1.5 || fail "shininess at $pos: highlight at ($mx, $my), predicted ($px, $py)"
    within "$mn" "$pn" 0.75 1.15 || fail "shininess at $pos: highlight of $mn pixels, predicted $pn"
    ((mn < last_n)) || fail "shininess: the highlight did not shrink as mouseX grew ($last_n -> $mn pixels)"
    last_n=$mn
  done
  quit
}

# ------------------------------------------------------------------------------------------
test_keys() {
  # ambient.pde at mouse (399, 299): the light comes from the lower right, so (130, 80) is
  # unlit and shows the ambient term alone: ambientLight(128, 128, 0) * ambient(0, 128, 0)
  # = (0, 64, 0) while the light is on, black when 'l' turns it off. The brightest red is
  # the diffuse 255 * N.L = 255 with the default fill, 128 once 'a' has run fill(128) - and
  # it stays 128: fill persists across frames, and the isAmbient branch never resets it.
  # ambient() ran in the first draw(), so fill(128) no longer sets ambient (P3D's
  # rule): 'a' leaves (130, 80) green. 'l' also toggles isAmbient (the original's
  # missing break), so "a l a l" restores both flags but not the fill.
  live ambient
  point 399 299
  local keys="" k state expect_dark expect_red rgb maxred
  for k in - a l a l; do
    if [ "$k" != - ]; then
      press_key "$k"
      keys+="$k "
    fi
    shot "$work/ambient-keys-$k-${#keys}.png"
    case "$keys" in
      "") expect_dark="0 64 0" expect_red=255 ;;        # light on, ambient(0,128,0)
      "a ") expect_dark="0 64 0" expect_red=128 ;;      # light on, fill(128)
      "a l ") expect_dark="0 0 0" expect_red=128 ;;     # light off, ambient(..) again, fill still 128
      "a l a ") expect_dark="0 0 0" expect_red=128 ;;   # light off, fill(128)
      "a l a l ") expect_dark="0 64 0" expect_red=128 ;; # both flags back, the fill is not
    esac
    rgb=$(rgb_at "$work/ambient-keys-$k-${#keys}.png" 130 80)
    maxred=$(red_blob "$work/ambient-keys-$k-${#keys}.png" 256 | cut -d' ' -f4)
    say "ambient keys [${keys% }]: pixel (130,80) = ($rgb), brightest red $maxred"
    [ "$rgb" = "$expect_dark" ] || fail "ambient keys [${keys% }]: (130,80) is ($rgb), expected ($expect_dark)"
    near "$maxred" "$expect_red" 2 || fail "ambient keys [${keys% }]: brightest red $maxred, expected $expect_red"
    # The same keys headless, one a frame as in the window (a draw() between them: fill(128)
    # must run), after the first draw() (before it, fill(128) would still set ambient: a
    # different picture, which is the point of that surprise).
    : >"$work/keys.events"
    local fr=2
    for key in $keys; do echo "$((fr++)) key $key" >>"$work/keys.events"; done
    headless ambient "$work/ambient-keys-headless-${#keys}.png" --mouse 399,299 --frames $((fr + 1)) --events "$work/keys.events"
    same_as_headless "$work/ambient-keys-$k-${#keys}.png" "$work/ambient-keys-headless-${#keys}.png" "ambient keys [${keys% }]"
  done
  quit

  # emissive.pde at mouseX = 300: emissive(0, map(300, 0, 400, 0, 255) = 191, 0) is added to
  # every pixel of the sphere; (126, 224) is almost unlit (diffuse grey d), so it reads
  # (d, d + 191, d); 'e' turns the emission off: (d, d, d).
  live emissive
  point 300 150
  local on
  for on in 1 0 1; do
    if [ "$on" != 1 ] || [ -e "$work/emissive-0.png" ]; then press_key e; fi
    shot "$work/emissive-$on.png"
    read -r r g b <<<"$(rgb_at "$work/emissive-$on.png" 126 224)"
    say "emissive, emission $on: pixel (126,224) = ($r $g $b)"
    ((r == b && r < 20)) || fail "emissive: (126,224) = ($r $g $b), expected a dark grey plus green"
    if [ $on = 1 ]; then near $((g - r)) 191 1 || fail "emissive on: green excess $((g - r)), expected 191"
    else ((g == r)) || fail "emissive off: (126,224) = ($r $g $b), expected no green excess"; fi
    [ $on = 0 ] && printf '2 key e\n' >"$work/e.events" && headless emissive "$work/emissive-headless-0.png" --mouse 300,150 --frames 3 --events "$work/e.events"
    [ $on = 1 ] && headless emissive "$work/emissive-headless-1.png" --mouse 300,150 --frames 3
    same_as_headless "$work/emissive-$on.png" "$work/emissive-headless-$on.png" "emissive (emission $on)"
  done
  quit
}

# ------------------------------------------------------------------------------------------
test_close() {
  # The close button: a window manager sends WM_PROTOCOLS / WM_DELETE_WINDOW; Xvfb has none,
  # so wm_delete sends it. The exit path: the loop ends, --out saves the last frame, --stats
  # prints its line, exit code 0.
  local how
  for how in close esc; do
    live specular --out "$work/specular-$how.png" --stats
    point 200 150
    if [ $how = close ]; then
      timeout 10 "$bin/wm_delete" "$WID" >/dev/null || fail "wm_delete $WID failed (rc $?)"
    else
      xdo key Escape
    fi
    wait_exit 10
    [ "$RC" = 0 ] || fail "$how: exit code $RC, expected 0 ($(cat "$work/stderr.txt"))"
    grep -qE '^stats: frames=[0-9]+ ' "$LOG" || fail "$how: the exit path did not print --stats"
    [ -s "$work/specular-$how.png" ] || fail "$how: the exit path did not save --out"
    grep -q "wrote $work/specular-$how.png" "$work/stderr.txt" || fail "$how: no 'wrote' notice"
    ! timeout 5 xdotool search --onlyvisible --name '^specular' >/dev/null 2>&1 || fail "$how: the window is still there"
    # The last frame is the picture at the mouse (200, 150): headless agrees.
    headless specular "$work/specular-headless.png" --mouse 200,150 --frames 2
    same_as_headless "$work/specular-$how.png" "$work/specular-headless.png" "specular after $how"
    say "$how: exit code 0 $EXIT_MS ms later; --stats printed, --out written ($(grep '^stats' "$LOG"))"
  done
}

# ------------------------------------------------------------------------------------------
test_replay() {
  # input_probe logs every callback and every draw() (with frameCount and the input state):
  # replaying the window's --record headless must give the same log, line for line, and the
  # same last picture (--out), pixel for pixel.
  LOG=$work/probe-window.log FLOG=$work/probe.frames
  : >"$FLOG"
  xdo mousemove 1000 740
  start_sketch "$bin/input_probe" --record "$work/rec.events" --out "$work/probe-window.png" --frame-log "$FLOG"
  wait_frame 'frame=3 '
  point 100 50
  point 250 200
  fmark; xdo click 1; wait_frame 'frame='
  point 60 70
  fmark; xdo mousedown 3; wait_frame 'frame='
  point 90 120
  point 140 160
  fmark; xdo mouseup 3; wait_frame 'frame='
  fmark; xdo key a shift+b space Up; wait_frame 'frame='
  fmark; xdo keydown x; wait_frame 'frame='
  point 330 40
  quit  # ESC while x is held: the last picture shows keyIsPressed
  grep -c . "$work/rec.events" >/dev/null
  say "recorded $(grep -vc '^#' "$work/rec.events") events; first and last: $(grep -v '^#' "$work/rec.events" | sed -n '1p;$p' | tr '\n' '|')"
  ! grep -q '^# key' "$work/rec.events" || fail "the recording has events it could not write: $(grep '^# key' "$work/rec.events")"
  timeout 60 "$bin/input_probe" --headless --events "$work/rec.events" --out "$work/probe-headless.png" \
    >"$work/probe-headless.log" 2>"$work/headless.err" || fail "headless replay failed: $(cat "$work/headless.err")"
  local diffs
  diffs=$(diff "$work/probe-window.log" "$work/probe-headless.log" | head -n 10)
  [ -z "$diffs" ] || fail "the headless replay's log differs from the window's:
$diffs"
  local draws
  draws=$(grep -c '^draw' "$work/probe-window.log")
  same_as_headless "$work/probe-window.png" "$work/probe-headless.png" "replay of the last frame"
  grep -q 'mouseIsPressed=0 keyIsPressed=1' <(grep '^draw' "$work/probe-window.log" | tail -n 1) ||
    fail "the last frame should show x held: $(grep '^draw' "$work/probe-window.log" | tail -n 1)"
  say "replay: $draws draw() lines and $(grep -vc '^draw' "$work/probe-window.log") callback lines identical; last picture identical"
}

# ------------------------------------------------------------------------------------------
test_resize() {
  LOG=$work/probe.log FLOG=$work/probe.frames
  : >"$FLOG"
  xdo mousemove 1000 740
  start_sketch "$bin/input_probe" --frame-log "$FLOG"
  wait_frame 'frame=3 '
  # Processing's window is not resizable: GLFW says so to the window manager (min = max).
  local hints
  hints=$(xprop -id "$WID" WM_NORMAL_HINTS)
  grep -q 'minimum size: 400 by 300' <<<"$hints" && grep -q 'maximum size: 400 by 300' <<<"$hints" ||
    fail "the window should not be resizable (WM_NORMAL_HINTS min = max = 400x300): $hints"
  headless input_probe "$work/probe-ref.png" --mouse 37,263 --frames 2
  # No window manager enforces those hints: a resize goes through. 2x: (2x, 2y) is (x, y).
  xdo windowsize "$WID" 800 600
  local geo start=$SECONDS
  until geo=$(xdotool getwindowgeometry "$WID") && grep -q 'Geometry: 800x600' <<<"$geo"; do
    ((SECONDS - start >= WAIT)) && fail "the window never became 800x600: $geo"
    sleep 0.05
  done
  local xy x y
  for xy in 37,263 100,50 399,299 0,0 200,150; do
    x=${xy%,*} y=${xy#*,}
    fmark
    xdo mousemove --window "$WID" $((2 * x)) $((2 * y))
    wait_frame "mouseX=$x mouseY=$y "
  done
  fmark; xdo mousemove --window "$WID" $((2 * 37 + 1)) $((2 * 263 + 1)); wait_frame "mouseX=37 mouseY=263 "
  say "2x: window (2x+0|1, 2y+0|1) -> mouseX=x, mouseY=y for 5 positions"
  # The picture fills the 800x600 window, scaled: compare with the headless frame scaled 2x
  # (the window uses GL_LINEAR, ImageMagick a box filter: only edges differ, a little).
  fmark; xdo mousemove --window "$WID" 74 526; wait_frame "mouseX=37 mouseY=263 "
  shot "$work/probe-2x.png"
  [ "$(identify -format '%wx%h' "$work/probe-2x.png")" = 800x600 ] || fail "the 2x screenshot is not 800x600"
  convert "$work/probe-ref.png" -filter box -resize 800x600 "$work/probe-ref-2x.png"
  local rmse
  rmse=$(compare -metric RMSE "$work/probe-2x.png" "$work/probe-ref-2x.png" null: 2>&1 | sed 's/.*(\(.*\))/\1/')
  say "2x picture vs headless scaled 2x: normalised RMSE $rmse"
  awk -v r="$rmse" 'BEGIN { exit !(r < 0.02) }' || fail "the 2x window does not show the sketch scaled (RMSE $rmse)"
  # Wide (1000x300): letterboxed, the 400x300 picture in the middle, bars 300 px each side.
  xdo windowsize "$WID" 1000 300
  start=$SECONDS
  until geo=$(xdotool getwindowgeometry "$WID") && grep -q 'Geometry: 1000x300' <<<"$geo"; do
    ((SECONDS - start >= WAIT)) && fail "the window never became 1000x300: $geo"
    sleep 0.05
  done
  fmark; xdo mousemove --window "$WID" $((300 + 37)) 263; wait_frame "mouseX=37 mouseY=263 "
  fmark; xdo mousemove --window "$WID" 299 10; wait_frame "mouseX=-1 mouseY=10 "
  fmark; xdo mousemove --window "$WID" $((300 + 37)) 263; wait_frame "mouseX=37 mouseY=263 "
  shot "$work/probe-wide.png"
  convert "$work/probe-wide.png" -crop 400x300+300+0 +repage "$work/probe-wide-mid.png"
  same_as_headless "$work/probe-wide-mid.png" "$work/probe-ref.png" "letterboxed 1000x300, the middle"
  [ "$(rgb_at "$work/probe-wide.png" 150 150)" = "0 0 0" ] && [ "$(rgb_at "$work/probe-wide.png" 850 150)" = "0 0 0" ] ||
    fail "the letterbox bars are not black: $(rgb_at "$work/probe-wide.png" 150 150) / $(rgb_at "$work/probe-wide.png" 850 150)"
  say "1000x300: letterboxed (black bars of 300 px, the middle = headless exactly); mouse 337 -> 37, 299 -> -1"
  quit
}

# ------------------------------------------------------------------------------------------
test_title() {
  LOG=$work/probe.log FLOG=$work/probe.frames
  : >"$FLOG"
  start_sketch "$bin/input_probe" --frame-log "$FLOG"
  local name start=$SECONDS re='^_NET_WM_NAME\(UTF8_STRING\) = "input_probe — [0-9]+\.[0-9] fps"$'
  until name=$(xprop -id "$WID" _NET_WM_NAME) && grep -qE "$re" <<<"$name"; do
    ((SECONDS - start >= WAIT)) && fail "the title never showed the frame rate: $name"
    sleep 0.1
  done
  say "title: $name"
  local fps
  fps=$(sed 's/.*— \([0-9.]*\) fps.*/\1/' <<<"$name")
  awk -v f="$fps" 'BEGIN { exit !(f > 1 && f < 61) }' || fail "the title's rate $fps is not a frame rate"
  # Twice a second, not every frame: count the title's changes in 4 s.
  timeout 4 xprop -spy -id "$WID" _NET_WM_NAME >"$work/spy.txt" 2>/dev/null
  local changes frames0 frames1
  changes=$(($(grep -c fps "$work/spy.txt") - 1))  # -spy prints the current value first
  say "title: $changes updates in 4 s (the frame log grew by $(wc -l <"$FLOG") frames in all)"
  ((changes >= 3 && changes <= 12)) || fail "the title changed $changes times in 4 s, expected about 8 (twice a second)"
  quit
}

test_"$mode"
ok=1
say "PASS ($mode)"
