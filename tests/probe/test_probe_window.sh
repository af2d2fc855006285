#!/bin/bash
# test_probe_window.sh - F1, the pixel probe's overlay, in a real (Xvfb) window:
#  * F1 shows the overlay at the pointer (the shown picture changes around it) and F1 again
#    hides it (the picture is the sketch's again);
#  * no sketch receives F1 (input_probe logs every callback: no key event with F1's code) and
#    --record never writes it, while an ordinary key still arrives and is recorded.
# Usage: test_probe_window.sh BIN_DIR (input_probe's directory).
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${1:-$here/../../build/bin}
source "$here/../window/window_lib.sh"
if [ "${P3D_XVFB:-}" != 1 ]; then
  command -v xvfb-run >/dev/null || skip "xvfb-run is not installed (scripts/deps.sh test installs it)"
  exec xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1 bash "${BASH_SOURCE[0]}" "$@"
fi
for t in xdotool timeout import compare; do
  command -v "$t" >/dev/null || skip "$t is not installed (scripts/deps.sh test installs it)"
done
window_init
LOG=$work/log.txt
# The CPU renderer in the window (Xvfb's GL is llvmpipe, so it is the default there too).
start_sketch "$bin/input_probe" --renderer cpu --record "$work/rec.txt"
wait_line "$(draw_re)"
xdo mousemove --window "$WID" 200 150
wait_line "$(draw_re mouseX=200 mouseY=150)"
sleep 0.3
import -window "$WID" "$work/off.png" || fail "import failed"

mark
xdo key --window "$WID" F1
xdo key --window "$WID" a
wait_line "keyReleased key=97 keyCode=65"
wait_line "$(draw_re)"
sleep 0.5
import -window "$WID" "$work/on.png" || fail "import failed"
changed=$(compare -metric AE "$work/off.png" "$work/on.png" null: 2>&1 | cut -d' ' -f1)
say "F1 on: $changed pixels differ from the picture without the overlay"
[ "${changed%.*}" -gt 2000 ] 2>/dev/null || fail "F1 showed no overlay ($changed pixels changed)"
# The overlay is to the right of and below the pointer: the picture there darkened, left of it not.
left=$(compare -metric AE -extract 150x100+0+0 "$work/off.png" "$work/on.png" null: 2>&1 | cut -d' ' -f1)
[ "${left%.*}" -lt 50 ] 2>/dev/null || fail "the overlay is not beside the pointer ($left pixels changed top left)"

mark
xdo key --window "$WID" F1
sleep 0.5
wait_line "$(draw_re)"
sleep 0.3
import -window "$WID" "$work/off2.png" || fail "import failed"
back=$(compare -metric AE "$work/off.png" "$work/off2.png" null: 2>&1 | cut -d' ' -f1)
say "F1 off: $back pixels differ from the first picture"
[ "${back%.*}" -lt 50 ] 2>/dev/null || fail "F1 again did not hide the overlay ($back pixels differ)"

# (ESC ends the sketch on its press: the window may be gone before xdotool sends the release.)
timeout 10 xdotool key --window "$WID" Escape 2>/dev/null
wait_exit 10
grep -E "^key(Pressed|Released|Typed) .*keyCode=290$" "$LOG" && fail "the sketch received F1"
grep -q "keyPressed key=97 keyCode=65" "$LOG" || fail "the key a did not arrive"
grep -qi "f1\|290" "$work/rec.txt" && fail "--record wrote F1: $(grep -i 'f1\|290' "$work/rec.txt")"
grep -q " a$" "$work/rec.txt" || fail "--record did not write the key a: $(cat "$work/rec.txt")"

# With the GL renderer: F1 says once that the probe reads the CPU renderer; the sketch goes on.
LOG=$work/log-gl.txt
start_sketch "$bin/input_probe" --renderer gl
wait_line "$(draw_re)"
mark
xdo key --window "$WID" F1
xdo key --window "$WID" F1
xdo key --window "$WID" a
wait_line "keyReleased key=97 keyCode=65"
wait_line "$(draw_re)"
n=$(grep -c "F1: the probe reads the CPU renderer" "$work/stderr.txt")
[ "$n" = 1 ] || fail "with --renderer gl, F1 gave $n messages (want 1): $(cat "$work/stderr.txt")"
grep -E "^key(Pressed|Released|Typed) .*keyCode=290$" "$LOG" && fail "the GL sketch received F1"
timeout 10 xdotool key --window "$WID" Escape 2>/dev/null
wait_exit 10
say "ok: F1 shows and hides the overlay; the sketch and --record never see it; with GL one message"
ok=1
