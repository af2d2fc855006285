#!/usr/bin/env bash
# The runtime's guarantees on failure, one group of checks per line of the table in
# docs/failures.md ([F1] ... [F14]), run from the outside as a user would meet them.
# Usage: test_failures.sh BIN_DIR
set -u
bin=$(cd "$1" && pwd)
exe="$bin/hard_failures"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
unset DISPLAY WAYLAND_DISPLAY P3D_BACKEND

passes=0; fails=0
ok()  { passes=$((passes+1)); echo "ok   - $1"; }
bad() { fails=$((fails+1)); echo "FAIL - $1"; }
check() { if eval "$2"; then ok "$1"; else bad "$1"; fi; }
# exactly N lines on stderr, and one of them holds the (fixed) text
says() { [ "$(grep -cF -- "$2" "$1")" -eq 1 ]; }
lines() { [ "$(wc -l < "$1")" -eq "$2" ]; }
# nothing but these names in the directory (hidden ones count: a leftover temporary is hidden)
only() { [ "$(ls -A "$1" | tr '\n' ' ')" = "$2 " ]; }
# a whole PNG (ImageMagick reads it to the end without a complaint)
png_ok() { convert "$1" null: 2>/dev/null; }
asan=0; ldd "$exe" 2>/dev/null | grep -q libasan && asan=1

# ---- [F1][F2] pictures: complete or absent; a failure is one message naming the path ----------
mkdir f2 && cd f2
printf 'old' > keep.png
"$exe" --headless --frames 2 --out keep.png 2>err; rc=$?
check "[F1] --out over an existing file: replaced whole by a valid PNG, nothing else left" '[ $rc -eq 0 ] && png_ok keep.png && only . "err keep.png"'
printf 'old' > ro.png; chmod 444 ro.png
"$exe" --headless --frames 1 --out ro.png 2>err; rc=$?
check "[F2] a read-only --out file: exit 1, one message, not replaced" '[ $rc -eq 1 ] && lines err 1 && says err "cannot write ro.png: the file is read-only (not replaced)" && [ "$(cat ro.png)" = old ]'
"$exe" --headless --frames 1 --out /dev/full 2>err; rc=$?
check "[F2] --out /dev/full: exit 1, one message with the cause" '[ $rc -eq 1 ] && lines err 1 && says err "cannot write /dev/full: No space left on device"'
mkdir adir
"$exe" --headless --frames 1 --out adir 2>err; rc=$?
check "[F2] --out naming a directory: exit 1, one message" '[ $rc -eq 1 ] && lines err 1 && says err "cannot write adir: it is a directory"'
ln -s loop2 loop1; ln -s loop1 loop2
"$exe" --headless --frames 1 --out loop1 2>err; rc=$?
check "[F2] --out through a link loop: exit 1, one message" '[ $rc -eq 1 ] && lines err 1 && says err "cannot write loop1: Too many levels of symbolic links"'
"$exe" --headless --frames 40 --out 'nodir/f-####.png' 2>err; rc=$?
check "[F2] a failing --out pattern: one message (not one per frame), exit 1" '[ $rc -eq 1 ] && lines err 1 && says err "cannot write nodir/f-0001.png: No such file or directory"'
HARD_CASE=saveframe HARD_ARG='nodir/sf-####.png' "$exe" --headless --frames 5 --out sf.png 2>err; rc=$?
check "[F2] a failing saveFrame(): Processing's one message, the sketch goes on (its picture written), exit 1" '[ $rc -eq 1 ] && says err "saveFrame(): cannot write nodir/sf-0001.png" && [ "$(grep -c saveFrame err)" -eq 1 ] && png_ok sf.png'
if [ $asan -eq 0 ]; then
  # size(16384, 16384) under a 2 GB address-space limit (ASan's shadow memory needs more than
  # any limit: skipped in the sanitizer run).
  # The CPU renderer (the headless default) makes its buffers at size(): 3 GB here, so it is
  # size() that fails, with one message. (A read-back that fails is unit Save.*'s.)
  ( ulimit -v 2000000; HARD_CASE=big "$exe" --headless --frames 1 --out big.png 2>err; echo $? >rc )
  check "[F2] buffers that do not fit in memory: exit 1, one message, no picture" '[ "$(cat rc)" = 1 ] && says err "size(16384, 16384): cannot allocate 3072 MB for the 16384x16384 frame" && ! grep -q terminate err && [ ! -e big.png ]'
fi
check "[F1] no temporary file left by any of these" '[ -z "$(ls -A | grep -i tmp)" ]'
cd ..

# ---- [F3] signals: temporaries removed, the process ends by the signal ----------------------------
# The sketch writes a 2400x2400 picture over keep.png; the signal is sent while the file is
# open for writing (its descriptor points at the directory's unnamed temporary, "#NNN").
signal_during_write() {  # SIGNAL -> rc, hit ("1" when the signal landed during the write)
  local sig=$1 dir=$tmp/sig-$1 n=0
  mkdir -p "$dir" && cd "$dir" && printf 'old' > keep.png
  env --default-signal=INT HARD_CASE=slow "$exe" --headless --frames 1 --out keep.png 2>err &
  local pid=$!
  hit=0
  for n in $(seq 1 4000); do
    if ls -l /proc/$pid/fd 2>/dev/null | grep -q "$dir/#"; then kill -s "$sig" $pid; hit=1; break; fi
    kill -0 $pid 2>/dev/null || break
  done
  wait $pid 2>/dev/null; rc=$?
  cd "$tmp"
}
for sig in INT TERM HUP KILL; do
  signal_during_write $sig
  want=$((128 + $(kill -l $sig)))
  check "[F3] SIG$sig during the write (landed: $hit): ends by the signal (status $want), keep.png untouched, nothing left" '[ $hit -eq 1 ] && [ $rc -eq $want ] && [ "$(cat sig-$sig/keep.png)" = old ] && only sig-$sig "err keep.png"'
done
# A named temporary (a file system without O_TMPFILE) of a process that is gone is swept by the
# next run that writes in that directory; one of a live process stays.
mkdir sweep && sh -c 'echo $$' > dead.pid
printf 'x' > "sweep/.keep.png.p3d-tmp-$(cat dead.pid)-0"
printf 'x' > "sweep/.keep.png.p3d-tmp-$$-0"
"$exe" --headless --frames 1 --out sweep/keep.png 2>/dev/null; rc=$?
check "[F3] after a SIGKILL: a dead process's temporary is swept by the next write there, a live one's kept" '[ $rc -eq 0 ] && only sweep ".keep.png.p3d-tmp-$$-0 keep.png"'

# ---- [F4] links, FIFOs and devices ---------------------------------------------------------------
mkdir f4 && cd f4
printf 'old' > target.png; ln -s target.png link.png
"$exe" --headless --frames 1 --out link.png 2>/dev/null; rc=$?
check "[F4] --out through a symbolic link writes its target; the link stays" '[ $rc -eq 0 ] && [ -L link.png ] && png_ok target.png'
mkfifo out.fifo
timeout 20 cat out.fifo > copy.png &
"$exe" --headless --frames 1 --out out.fifo 2>/dev/null; rc=$?
wait
check "[F4] --out onto a FIFO: written through it, still a FIFO" '[ $rc -eq 0 ] && [ -p out.fifo ] && png_ok copy.png'
"$exe" --headless --frames 1 --out /dev/stdout 2>/dev/null | cat > piped.png; rc=${PIPESTATUS[0]}
check "[F4] --out /dev/stdout into a pipe: the PNG comes through" '[ $rc -eq 0 ] && png_ok piped.png'
"$exe" --headless --frames 1 --out /dev/stdout > redirected.png 2>/dev/null; rc=$?
check "[F4] --out /dev/stdout redirected to a file: written in place, /dev/stdout still a link" '[ $rc -eq 0 ] && png_ok redirected.png && [ -L /dev/stdout ]'
cd ..

# ---- [F5] every other write the runtime makes is checked ------------------------------------------
printf '1 key a\n2 mouse 3 4\n' > in.events
"$exe" --headless --frames 2 --stats --out f5.png >/dev/full 2>err; rc=$?
check "[F5] --stats to a full disk: exit 1 naming standard output" '[ $rc -eq 1 ] && says err "cannot write standard output: No space left on device"'
"$exe" --headless --frames 2 --counters --out f5.png >/dev/full 2>err; rc=$?
check "[F5] --counters to a full disk: exit 1 naming standard output" '[ $rc -eq 1 ] && says err "cannot write standard output: No space left on device"'
{ sleep 1; "$exe" --headless --frames 2 --stats --out f5.png 2>err; echo $? > rc; } | true
check "[F5] --stats into a closed pipe: exit 1, the cause named (no SIGPIPE death)" '[ "$(cat rc)" = 1 ] && says err "cannot write standard output: Broken pipe"'
"$exe" --headless --events in.events --record /dev/full --out f5.png 2>err; rc=$?
check "[F5] --record /dev/full: exit 1 naming it" '[ $rc -eq 1 ] && lines err 1 && says err "--record: cannot write /dev/full: No space left on device"'
"$exe" --headless --frames 2 --frame-log /dev/full --out f5.png 2>err; rc=$?
check "[F5] --frame-log /dev/full: exit 1 naming it" '[ $rc -eq 1 ] && says err "--frame-log: cannot write /dev/full: No space left on device"'
printf 'old' > ro.events; chmod 444 ro.events
"$exe" --headless --events in.events --record ro.events --out f5.png 2>err; rc=$?
check "[F5] --record onto a read-only file: exit 1, not replaced" '[ $rc -eq 1 ] && says err "--record: cannot write ro.events: the file is read-only (not replaced)" && [ "$(cat ro.events)" = old ]'
HARD_CASE=println "$exe" --headless --frames 3 --out f5.png >/dev/full 2>err; rc=$?
check "[F5] the sketch's println() to a full disk is dropped, as Java's (exit 0, silent)" '[ $rc -eq 0 ] && ! grep -v "wrote f5.png" err | grep -q .'

# ---- [F6] standard descriptors closed at start ------------------------------------------------------
"$exe" --headless --events in.events --record rec.events --stats --out f6.png >&- 2>err; rc=$?
check "[F6] stdout closed: the stats line fails (exit 1, named), the record holds only events" '[ $rc -eq 1 ] && says err "cannot write standard output: Bad file descriptor" && [ "$(grep -v "^#" rec.events | tr "\n" "|")" = "1 keydown a|1 keyup a|2 mouse 3 4|" ]'
HARD_CASE=println "$exe" --headless --frames 2 --events in.events --record rec2.events --out f6.png >&- <&- 2>err; rc=$?
check "[F6] stdin and stdout closed, the sketch printing: exit 0, its prints dropped, not in the record" '[ $rc -eq 0 ] && ! grep -q frame rec2.events && [ "$(grep -vc "^#" rec2.events)" -eq 3 ]'
"$exe" --headless --frames 1 --out f6b.png 2>&- ; rc=$?
check "[F6] stderr closed: the run still works (exit 0, picture written)" '[ $rc -eq 0 ] && png_ok f6b.png'

# ---- [F7] input files are what they must be ----------------------------------------------------------
"$exe" --headless --events . 2>err; rc=$?
check "[F7] --events . (a directory): exit 2 naming it" '[ $rc -eq 2 ] && lines err 1 && says err ".: cannot read the events file: it is a directory"'
"$exe" --headless --events /proc/self/mem 2>err; rc=$?
check "[F7] --events /proc/self/mem: exit 2 with the read error" '[ $rc -eq 2 ] && says err "/proc/self/mem: cannot read the events file: Input/output error"'
"$exe" --headless --events /dev/zero 2>err; rc=$?
check "[F7] --events /dev/zero (a device): exit 2, never read" '[ $rc -eq 2 ] && says err "/dev/zero: cannot read the events file: it is a device, not a regular file"'
printf '1 key a\n' > noread.events; chmod 000 noread.events
if [ "$(id -u)" -ne 0 ]; then
  "$exe" --headless --events noread.events 2>err; rc=$?
  check "[F7] an unreadable events file: exit 2 naming it" '[ $rc -eq 2 ] && says err "noread.events: cannot read the events file: Permission denied"'
fi
"$exe" --headless --events <(printf '1 key a\n3 save piped.png\n') --out f7.png 2>err; rc=$?
check "[F7] --events from a pipe: streamed, replayed (exit 0, its save written)" '[ $rc -eq 0 ] && png_ok piped.png'
"$exe" --headless --frames 1 --events /dev/null --out f7.png 2>err; rc=$?
check "[F7] --events /dev/null: no events (exit 0)" '[ $rc -eq 0 ]'
mkfifo lib.fifo
P3D_OSMESA_LIBRARY=$tmp/lib.fifo timeout 20 "$exe" --backend osmesa --frames 1 --out f7.png 2>err; rc=$?
check "[F7] P3D_OSMESA_LIBRARY naming a FIFO: never opened (no hang), exit 1 with the reason" '[ $rc -eq 1 ] && says err "cannot load $tmp/lib.fifo (it is a FIFO (a pipe), not a regular file)"'
mkfifo font.fifo
ln -s loop2 "$tmp/loop1"; ln -s loop1 "$tmp/loop2"
for font in "$(printf 'x%.0s' $(seq 1 300))" "$tmp/font.fifo" "$tmp/loop1"; do
  what=$(case $font in *fifo) echo "a FIFO";; *loop1) echo "a link loop";; *) echo "a name too long";; esac)
  P3D_FONT=$font timeout 60 "$bin/materialProperties" --headless --frames 2 --out font.png 2>err; rc=$?
  check "[F7] P3D_FONT naming $what: one 'no font found' message, the sketch goes on" '[ $rc -eq 0 ] && [ "$(grep -c "text(): no font found: P3D_FONT names" err)" -eq 1 ] && ! grep -q "threw" err && png_ok font.png'
done

# ---- [F8] events files are UTF-8; numbers past their range name it ------------------------------------
printf '\xef\xbb\xbf1 mouse 10 10\n' > bom.events
printf '1 key a\n1\0 mouse 10 10\n' > nul.events
printf '1 key a\n2 key \xe9\n' > latin1.events
printf '9223372036854775808 key a\n' > huge.events
printf '9223372036854775807 key a\n' > max.events
for f in bom nul latin1 huge max; do "$exe" --headless --events $f.events 2>$f.err; echo $? > $f.rc; done
check "[F8] a byte-order mark: exit 2, file:line named" '[ "$(cat bom.rc)" = 2 ] && says bom.err "bom.events:1: the file starts with a UTF-8 byte-order mark"'
check "[F8] a NUL byte: exit 2, file:line:column named" '[ "$(cat nul.rc)" = 2 ] && says nul.err "nul.events:2: a NUL byte at column 2"'
check "[F8] Latin-1 bytes: exit 2, file:line:column named" '[ "$(cat latin1.rc)" = 2 ] && says latin1.err "latin1.events:2: not UTF-8: byte 0xE9 at column 7"'
check "[F8] frame 2^63: exit 2 naming the range" '[ "$(cat huge.rc)" = 2 ] && says huge.err "huge.events:1: frame 9223372036854775808 is out of range: frames are 0 to 100000000"'
check "[F8] frame 2^63-1: exit 2 naming the range" '[ "$(cat max.rc)" = 2 ] && says max.err "max.events:1: frame 9223372036854775807 is out of range: frames are 0 to 100000000"'
printf '1 key \xc3\xa9\n' > e.events
out=$(HARD_CASE=keys "$exe" --headless --events e.events --record erec.events --out f8.png 2>err); rc=$?
check "[F8] '1 key é': delivered as its character (key 233, keyCode 0), keyTyped too" '[ $rc -eq 0 ] && grep -q "^keyPressed key=233 keyCode=0$" <<<"$out" && grep -q "^keyTyped key=233$" <<<"$out"'
check "[F8] ... and --record writes it back; the recording replays it" '[ "$(grep -v "^#" erec.events | tr "\n" "|")" = "1 keydown é|1 keyup é|" ] && [ "$(HARD_CASE=keys "$exe" --headless --events erec.events --out f8.png 2>/dev/null)" = "$out" ]'

# ---- [F9] exceptions from every sketch function ----------------------------------------------------------
printf '1 mouse 5 5\n2 press\n3 mouse 6 6\n4 release\n5 key a\n' > all.events
for fn in setup draw keyPressed keyReleased keyTyped mousePressed mouseReleased mouseMoved mouseDragged; do
  HARD_CASE=throw_$fn "$exe" --headless --events all.events --out f9-$fn.png 2>err; rc=$?
  check "[F9] an exception in $fn(): exit 1, one message naming it" '[ $rc -eq 1 ] && lines err 1 && says err "hard_failures: $fn() threw an exception: thrown in $fn; stopping" && [ ! -e f9-$fn.png ]'
done

# ---- [F10] an explicit backend is honoured or fails --------------------------------------------------------
# (tests/cli has the whole rule; here the line of the table)
"$exe" --backend window --frames 1 --out f10.png 2>err; rc=$?
check "[F10] --backend window without a display: exit 1 naming the flag, no fallback, no picture" '[ $rc -eq 1 ] && lines err 1 && says err "hard_failures: --backend window: cannot open a window: no display" && [ ! -e f10.png ]'

# ---- [F11] an events save the run never reaches ----------------------------------------------------------
printf '1 key a\n5 save late.png\n' > late.events
"$exe" --headless --frames 3 --events late.events --out f11.png 2>err; rc=$?
check "[F11] a save after the last frame: exit 1 naming the line, not written" '[ $rc -eq 1 ] && says err "late.events:2: save late.png at frame 5 was not reached (the run ended at frame 3); not written" && [ ! -e late.png ]'
printf '2 key ESC\n2 save esc.png\n' > esc.events
"$exe" --headless --frames 10 --events esc.events --out f11.png 2>err; rc=$?
check "[F11] ESC before a save of the same frame: exit 1 naming the line" '[ $rc -eq 1 ] && says err "esc.events:2: save esc.png at frame 2 was not reached" && [ ! -e esc.png ]'

# ---- [F13] bad usage ------------------------------------------------------------------------------------
"$exe" --frames 0 2>err; rc=$?
check "[F13] a bad flag value: exit 2, one line naming the flag" '[ $rc -eq 2 ] && lines err 1 && grep -q -- "--frames" err'

# ---- [F14] millis() past 2^31 ms wraps as Java's (int) -------------------------------------------------------
# frameRate(0.001f): a period of 1000 / 0.0010000000474974513 ms (the float's value); draw k
# sees k periods (setup()'s frame counts one). Java: (int) of the long count keeps its low 32
# bits (JLS 5.1.3), re-derived here in awk (+-2 ms: the runtime sums the periods).
out=$(HARD_CASE=millis "$exe" --headless --frames 3000 --out f14.png 2>/dev/null); rc=$?
java_int() { awk -v k="$1" 'BEGIN { p = 1000 / 0.0010000000474974513; v = int(k * p); v = v % 4294967296; if (v >= 2147483648) v -= 4294967296; print v }'; }
near() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a - b <= 2 && b - a <= 2) }'; }
got() { sed -n "s/^frame=$1 millis=//p" <<<"$out"; }
check "[F14] millis() at frame 2147 (2^31 - 1e5 ms): $(got 2147), Java $(java_int 2147)" '[ $rc -eq 0 ] && near "$(got 2147)" "$(java_int 2147)"'
check "[F14] millis() at frame 2148 wraps negative: $(got 2148), Java $(java_int 2148)" 'near "$(got 2148)" "$(java_int 2148)"'
check "[F14] millis() at frame 3000: $(got 3000), Java $(java_int 3000)" 'near "$(got 3000)" "$(java_int 3000)"'

echo "hardcases_failures: $passes passed, $fails failed"
[ $fails -eq 0 ]
