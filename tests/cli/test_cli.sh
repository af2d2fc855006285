#!/usr/bin/env bash
# Command-line contract of every sketch executable: flags, exit codes, events timing,
# deterministic headless output, atomic PNGs. Usage: test_cli.sh BIN_DIR
set -u
bin=$(cd "$1" && pwd)
fake=${2:-}  # the failing libOSMesa (fake_osmesa), optional
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; passes=0
ok()   { passes=$((passes+1)); echo "ok   - $1"; }
bad()  { fails=$((fails+1)); echo "FAIL - $1"; }
check() { if eval "$2"; then ok "$1"; else bad "$1"; fi; }

cd "$tmp"
unset DISPLAY WAYLAND_DISPLAY

# --help lists the flags and exits 0
out=$("$bin/shininess" --help); rc=$?
check "--help exits 0" '[ $rc -eq 0 ]'
for f in --headless --frames --mouse --out --events --stats; do
  check "--help lists $f" 'grep -q -- "$f" <<<"$out"'
done

# bad usage: exit 2, one line naming the flag
err=$("$bin/shininess" --frames abc 2>&1 >/dev/null); rc=$?
check "bad --frames exits 2" '[ $rc -eq 2 ]'
check "bad --frames message names the flag, one line" '[ "$(wc -l <<<"$err")" -eq 1 ] && grep -q -- "--frames" <<<"$err"'
err=$("$bin/shininess" --mouse 5 2>&1 >/dev/null); rc=$?
check "bad --mouse exits 2 naming it" '[ $rc -eq 2 ] && grep -q -- "--mouse" <<<"$err"'
err=$("$bin/shininess" --wat 2>&1 >/dev/null); rc=$?
check "unknown flag exits 2" '[ $rc -eq 2 ] && grep -q -- "--wat" <<<"$err"'
printf '1 mouse 3 4\n# fine\n2 jump\n' > bad.events
err=$("$bin/shininess" --headless --events bad.events 2>&1 >/dev/null); rc=$?
check "bad events line exits 2 naming file:line" '[ $rc -eq 2 ] && grep -q "bad.events:3:" <<<"$err"'
err=$("$bin/shininess" --headless --events missing.events 2>&1 >/dev/null); rc=$?
check "missing events file exits 2" '[ $rc -eq 2 ] && grep -q "missing.events" <<<"$err"'

# no display: one notice, headless, <name>.png in the current directory
err=$("$bin/shininess" --frames 1 2>&1 >/dev/null); rc=$?
check "no display falls back to headless (exit 0)" '[ $rc -eq 0 ] && [ -s shininess.png ]'
check "fallback notice printed once" '[ "$(grep -c "running headless" <<<"$err")" -eq 1 ]'
check "says where the PNG went" 'grep -q "wrote shininess.png" <<<"$err"'
# PNG IHDR: width and height are big-endian 32-bit at byte 16 and 20
check "PNG is 400x300" '[ "$(od -An -tu1 -j16 -N8 shininess.png | tr -s " ")" = " 0 0 1 144 0 0 1 44" ]'

# unwritable output: exit 1, nothing half written
err=$("$bin/shininess" --headless --frames 1 --out /nonexistent/dir/x.png 2>&1 >/dev/null); rc=$?
check "unwritable --out exits 1 with a message" '[ $rc -eq 1 ] && grep -q "/nonexistent/dir/x.png" <<<"$err"'
check "no temporary files left behind" '[ -z "$(ls -A | grep tmp)" ]'

# deterministic: the same run twice gives the same bytes
"$bin/specular" --headless --frames 2 --mouse 250,120 --out a.png 2>/dev/null
"$bin/specular" --headless --frames 2 --mouse 250,120 --out b.png 2>/dev/null
check "headless output is deterministic" 'cmp -s a.png b.png'
"$bin/specular" --headless --frames 2 --mouse 20,120 --out c.png 2>/dev/null
check "--mouse changes the picture" '[ -s a.png ] && [ -s c.png ] && ! cmp -s a.png c.png'

# every frame with ####
mkdir -p seq && "$bin/emissive" --headless --frames 3 --out 'seq/f-####.png' 2>/dev/null
check "#### saves every frame" '[ -s seq/f-0001.png ] && [ -s seq/f-0002.png ] && [ -s seq/f-0003.png ] && [ ! -e seq/f-0004.png ]'

# --stats line
out=$("$bin/emissive" --headless --frames 5 --stats 2>/dev/null); rc=$?
check "--stats prints the contract line" 'grep -Eq "^stats: frames=5 startup_ms=[0-9.]+ median_ms=[0-9.]+ p90_ms=[0-9.]+$" <<<"$out"'

# event timing, pmouse, millis (timing_probe prints what each draw sees)
cat > t.events <<'EOT'
2 mouse 10 5
2 mouse 20 5
3 press
4 key x
6 save late.png
EOT
out=$("$bin/timing_probe" --headless --events t.events 2>/dev/null); rc=$?
check "events run exits 0" '[ $rc -eq 0 ]'
check "setup sees frameCount 0 and millis 0" 'grep -q "^setup frameCount=0 millis=0" <<<"$out"'
check "draw 1 sees no events yet" 'grep -q "^draw frameCount=1 millis=16 mouseX=0 mouseY=0 pmouseX=0" <<<"$out"'
check "events at frame 2 arrive before draw 2; pmouse does not jump" 'grep -q "^draw frameCount=2 millis=33 mouseX=20 mouseY=5 pmouseX=10" <<<"$out"'
check "draw 3 sees the press and pmouse = previous draw" 'grep -q "^draw frameCount=3 millis=50 mouseX=20 mouseY=5 pmouseX=20 pressed=1" <<<"$out"'
check "press delivered before draw 3" 'grep -q "^mousePressed button=37 x=20 frameCount=2" <<<"$out"'
check "key delivered before draw 4" 'grep -q "^keyPressed key=120 keyCode=88 frameCount=3" <<<"$out"'
check "frameRate(30) makes millis advance by 33.3 per frame" 'grep -q "^draw frameCount=4 millis=83 " <<<"$out" && grep -q "^draw frameCount=5 millis=116 " <<<"$out"'
check "headless run lasts until the last event" '[ "$(grep -c "^draw" <<<"$out")" -eq 6 ] && [ -s late.png ]'

check "saveFrame() in draw writes probe-02.png" '[ -s probe-02.png ]'

printf '2 key n\n5 key r\n8 key g\n' > loop.events
out=$("$bin/timing_probe" --headless --frames 10 --events loop.events 2>/dev/null)
check "noLoop stops draw, redraw draws once, loop resumes" '[ "$(grep "^draw" <<<"$out" | sed "s/ millis.*//" | tr "\n" " ")" = "draw frameCount=1 draw frameCount=2 draw frameCount=3 draw frameCount=4 draw frameCount=5 " ]'

out=$(printf '3 key ESC\n' > esc.events; "$bin/timing_probe" --headless --frames 100 --events esc.events 2>/dev/null); rc=$?
check "ESC ends the sketch before the next draw, exit 0" '[ $rc -eq 0 ] && [ "$(grep -c "^draw" <<<"$out")" -eq 2 ]'

err=$("$bin/throws_in_draw" --headless --frames 5 2>&1 >/dev/null); rc=$?
check "an exception in draw() exits 1 with a message" '[ $rc -eq 1 ] && grep -q "draw() threw an exception: index 7 out of bounds" <<<"$err"'

out=$("$bin/api_tour" --headless --frames 50 2>err.txt); rc=$?
check "api_tour calls every API name, exits 0 via exit() at frame 7" '[ $rc -eq 0 ] && grep -q "^tour ok" <<<"$out" && grep -q "^no input" <<<"$out" && [ -s tour-0007.png ]'
check "api_tour printed no warnings" '[ ! -s err.txt ] || ! grep -v "wrote api_tour.png" err.txt | grep -q .'

# headless backends: OSMesa and EGL surfaceless give the same pixels (both llvmpipe here).
# Under the sanitizer run, Mesa's EGL driver keeps ~112 bytes until exit from frames that
# LeakSanitizer cannot name (so no suppression by name is possible): leak checks are off for
# the EGL runs only; ASan's other checks stay on.
egl_env="ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
for s in ambient specular shininess emissive; do
  "$bin/$s" --backend osmesa --frames 2 --mouse 300,100 --out "os-$s.png" 2>/dev/null
  env "$egl_env" P3D_BACKEND=egl "$bin/$s" --frames 2 --mouse 300,100 --out "egl-$s.png" 2>/dev/null
  check "$s: OSMesa and EGL frames are identical" '[ -s "os-$s.png" ] && cmp -s "os-$s.png" "egl-$s.png"'
done
out=$(env "$egl_env" "$bin/emissive" --backend egl --frames 1 --counters --out e.png 2>/dev/null)
check "--backend egl really uses EGL" 'grep -q "backend=\"headless (EGL surfaceless)\"" <<<"$out"'
env "$egl_env" P3D_BACKEND=egl "$bin/emissive" --frames 2 --mouse 300,100 --out egl-mesh-emissive.png 2>/dev/null
# The fallbacks between headless GL backends (--renderer gl: headless GL, whichever library).
err=$(env "$egl_env" P3D_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8 "$bin/emissive" --headless --renderer gl --frames 1 --out fb.png 2>&1 >/dev/null); rc=$?
check "without libOSMesa the default falls back to EGL with one notice" '[ $rc -eq 0 ] && [ -s fb.png ] && [ "$(grep -c "using EGL surfaceless" <<<"$err")" -eq 1 ]'
err=$(P3D_OSMESA_LIBRARY=/no P3D_EGL_LIBRARY=/no "$bin/emissive" --headless --renderer gl --frames 1 --out none.png 2>&1 >/dev/null); rc=$?
check "with neither library: exit 1 and a message, no crash" '[ $rc -eq 1 ] && grep -q "headless rendering is unavailable" <<<"$err" && [ ! -e none.png ]'
err=$("$bin/emissive" --renderer vulkan 2>&1 >/dev/null); rc=$?
check "bad --renderer exits 2 naming the flag" '[ $rc -eq 2 ] && grep -q -- "--renderer must be cpu or gl" <<<"$err"'
out=$("$bin/emissive" --headless --renderer gl --frames 1 --counters --out rgl.png 2>/dev/null)
check "--counters says which renderer ran" 'grep -q "renderer=gl backend=\"headless (OSMesa)\"" <<<"$out"'
out=$("$bin/emissive" --headless --frames 1 --counters --out rcpu.png 2>/dev/null)
check "headless by default: the CPU renderer, no GL context" 'grep -q "renderer=cpu backend=\"headless (no GL)\"" <<<"$out"'
# Issue 17: a headless CPU run never loads a GL library. The dynamic loader names every
# library it maps (LD_DEBUG=files: "file=libGL.so.1 ..."), dlopen()ed ones included; the same
# run with --renderer gl must name some (so this check can fail).
gl_libs='file=[^ ]*lib(GL|GLX|EGL|OSMesa|gallium|GLdispatch|glapi)[-._a-zA-Z0-9]*so'
libs_cpu=$(LD_DEBUG=files "$bin/emissive" --headless --frames 2 --out ld-cpu.png 2>&1 >/dev/null | grep -Eo "$gl_libs" | sort -u)
libs_gl=$(LD_DEBUG=files "$bin/emissive" --headless --renderer gl --frames 2 --out ld-gl.png 2>&1 >/dev/null | grep -Eo "$gl_libs" | sort -u)
check "a headless CPU run loads no GL library (LD_DEBUG=files)" '[ -s ld-cpu.png ] && [ -z "$libs_cpu" ]'
check "... while --renderer gl loads one (the check can see them)" '[ -s ld-gl.png ] && [ -n "$libs_gl" ]'
err=$(P3D_OSMESA_LIBRARY=/no "$bin/emissive" --backend osmesa --frames 1 2>&1 >/dev/null); rc=$?
check "--backend osmesa without the library: exit 1 naming it" '[ $rc -eq 1 ] && grep -q "OSMesa backend is not available" <<<"$err"'
err=$("$bin/emissive" --backend vulkan 2>&1 >/dev/null); rc=$?
check "bad --backend exits 2 naming the flag" '[ $rc -eq 2 ] && grep -q -- "--backend" <<<"$err"'
err=$(P3D_BACKEND=metal "$bin/emissive" --frames 1 2>&1 >/dev/null); rc=$?
check "bad P3D_BACKEND exits 2 naming it" '[ $rc -eq 2 ] && grep -q "P3D_BACKEND" <<<"$err"'
err=$("$bin/emissive" --headless --backend window 2>&1 >/dev/null); rc=$?
check "--headless with --backend window exits 2" '[ $rc -eq 2 ]'

# An explicit backend is honoured or the run fails (CONTRACTS.md "explicit backend"): exit 1,
# one message naming the flag or the variable, no fallback, no picture. Only the default
# choice falls back (with one notice).
err=$("$bin/emissive" --backend window --frames 1 --out bw1.png 2>&1 >/dev/null); rc=$?
check "--backend window without a display: exit 1, one message naming the flag, no picture" '[ $rc -eq 1 ] && [ "$(wc -l <<<"$err")" -eq 1 ] && grep -qF "emissive: --backend window: cannot open a window: no display (DISPLAY is not set); not falling back to another backend" <<<"$err" && [ ! -e bw1.png ]'
err=$(DISPLAY=:97 "$bin/emissive" --backend window --frames 1 --out bw2.png 2>&1 >/dev/null); rc=$?
check "--backend window with DISPLAY naming no display: exit 1 naming the flag, no picture" '[ $rc -eq 1 ] && [ "$(wc -l <<<"$err")" -eq 1 ] && grep -qF -- "--backend window: cannot open a window: GLFW cannot use the display" <<<"$err" && [ ! -e bw2.png ]'
err=$(DISPLAY=:97 P3D_BACKEND=window "$bin/emissive" --frames 1 --out bw3.png 2>&1 >/dev/null); rc=$?
check "P3D_BACKEND=window with no such display: exit 1 naming the variable" '[ $rc -eq 1 ] && grep -qF "P3D_BACKEND=window: cannot open a window" <<<"$err" && [ ! -e bw3.png ]'
err=$(DISPLAY=:97 "$bin/emissive" --frames 1 --out bw4.png 2>&1 >/dev/null); rc=$?
check "no backend named, no such display: falls back headless with one notice (exit 0)" '[ $rc -eq 0 ] && [ "$(grep -c "running headless" <<<"$err")" -eq 1 ] && [ -s bw4.png ]'
err=$(env "$egl_env" P3D_EGL_LIBRARY=/no "$bin/emissive" --backend egl --frames 1 --out be.png 2>&1 >/dev/null); rc=$?
check "--backend egl without the library: exit 1 naming it, not OSMesa instead" '[ $rc -eq 1 ] && grep -q "EGL backend is not available" <<<"$err" && [ ! -e be.png ]'
err=$(P3D_OSMESA_LIBRARY=/no P3D_BACKEND=osmesa "$bin/emissive" --frames 1 --out bo.png 2>&1 >/dev/null); rc=$?
check "P3D_BACKEND=osmesa without the library: exit 1, not EGL instead" '[ $rc -eq 1 ] && grep -q "OSMesa backend is not available" <<<"$err" && [ ! -e bo.png ]'

# Processing's insertFrame rule (PApplet.insertFrame) for --out, events saves and saveFrame():
# a lone '#' is kept; otherwise the span from the first '#' to the last becomes the frame.
mkdir -p 'run#1'
"$bin/emissive" --headless --frames 2 --out 'run#1/x.png' 2>/dev/null; rc=$?
check "--out 'run#1/x.png': a lone '#' is part of the name (one picture, at the end)" '[ $rc -eq 0 ] && [ -s "run#1/x.png" ] && [ "$(ls "run#1")" = x.png ]'
"$bin/emissive" --headless --frames 2 --out 'span#x#.png' 2>/dev/null
check "--out 'span#x#.png': the span '#x#' becomes the frame, 3 digits" '[ -s span001.png ] && [ -s span002.png ] && [ ! -e "span#x#.png" ]'
printf '2 save lone#1.png
2 save pair##.png
' > hash.events
"$bin/emissive" --headless --events hash.events 2>/dev/null; rc=$?
check "events 'save a#1.png' keeps the lone '#', 'save pair##.png' numbers the frame" '[ $rc -eq 0 ] && [ -s "lone#1.png" ] && [ -s pair02.png ]'

# a context that cannot be created: a libOSMesa that loads but fails late (tests/cli/fake_osmesa.cpp)
if [ -n "$fake" ]; then
  for m in nocontext nocurrent noprocs oldgl; do
    msg=$(case $m in nocontext) echo "OSMesa could not create a GL 3.3 core context";;
      nocurrent) echo "OSMesa could not make the context current";;
      noprocs) echo "could not load the OpenGL functions";; oldgl) echo "OpenGL 3.3 is needed, the context has 2.1";; esac)
    err=$(FAKE_OSMESA=$m P3D_OSMESA_LIBRARY=$fake "$bin/emissive" --backend osmesa --frames 1 --out "ctx-$m.png" 2>&1 >/dev/null); rc=$?
    check "--backend osmesa, $m: exit 1, one message ($msg), no picture" '[ $rc -eq 1 ] && [ "$(grep -cF "$msg" <<<"$err")" -eq 1 ] && [ ! -e ctx-$m.png ]'
    err=$(env "$egl_env" FAKE_OSMESA=$m P3D_OSMESA_LIBRARY=$fake "$bin/emissive" --headless --renderer gl --frames 2 --mouse 300,100 --out "ctxfb-$m.png" 2>&1 >/dev/null); rc=$?
    check "default backend, $m: falls back to EGL with one notice, same picture" '[ $rc -eq 0 ] && [ "$(grep -cF "$msg; using EGL surfaceless" <<<"$err")" -eq 1 ] && cmp -s ctxfb-$m.png egl-mesh-emissive.png'
  done
  err=$(FAKE_OSMESA=nocontext P3D_OSMESA_LIBRARY=$fake P3D_EGL_LIBRARY=/no "$bin/emissive" --headless --renderer gl --frames 1 --out none2.png 2>&1 >/dev/null); rc=$?
  check "no context anywhere: exit 1 naming the OSMesa failure, no picture" '[ $rc -eq 1 ] && grep -qF "OSMesa could not create a GL 3.3 core context" <<<"$err" && [ ! -e none2.png ]'
fi

# --record / --frame-log (issue 6): a headless run records the scripted input; replaying the
# recording gives the same picture; bad paths are one message and exit 1.
printf '2 mouse 300 100\n3 key l\n4 press RIGHT\n5 release RIGHT\n6 key a\n7 save rec-a.png\n' >rec-in.events
"$bin/ambient" --headless --events rec-in.events --record rec.events --frame-log rec.frames 2>/dev/null; rc=$?
check "--record writes the input with its frames (no save lines)" '[ $rc -eq 0 ] && [ "$(grep -v "^#" rec.events | tr "\n" "|")" = "2 mouse 300 100|3 keydown l|3 keyup l|4 press RIGHT|5 release RIGHT|6 keydown a|6 keyup a|" ]'
check "--frame-log: one line per frame with the mouse and two times" '[ "$(grep -cE "^frame=[0-9]+ mouseX=-?[0-9]+ mouseY=-?[0-9]+ start_ns=[0-9]+ end_ns=[0-9]+$" rec.frames)" -eq 7 ] && grep -q "^frame=7 mouseX=300 mouseY=100 " rec.frames'
printf '7 save rec-b.png\n' >>rec.events
"$bin/ambient" --headless --events rec.events 2>/dev/null
check "replaying a recording gives the same picture" '[ -s rec-a.png ] && cmp -s rec-a.png rec-b.png'
err=$("$bin/ambient" --headless --frames 1 --record /nonexistent/dir/r.events 2>&1 >/dev/null); rc=$?
check "unwritable --record exits 1 naming it" '[ $rc -eq 1 ] && [ "$(wc -l <<<"$err")" -eq 1 ] && grep -q -- "--record" <<<"$err"'
err=$("$bin/ambient" --headless --frames 1 --frame-log /nonexistent/dir/f.log 2>&1 >/dev/null); rc=$?
check "unwritable --frame-log exits 1 naming it" '[ $rc -eq 1 ] && grep -q -- "--frame-log" <<<"$err"'
err=$("$bin/ambient" --record 2>&1 >/dev/null); rc=$?
check "--record without a file exits 2" '[ $rc -eq 2 ] && grep -q -- "--record" <<<"$err"'

# --out onto a pipe or device is written in place, never replaced by a renamed file (renaming
# onto /dev/null as root turned it into a plain file)
mkfifo out.fifo
timeout 20 cat out.fifo >fifo-copy.png &  # never blocks the suite, even if the fix is undone
"$bin/emissive" --headless --frames 1 --out out.fifo 2>/dev/null; rc=$?
wait
check "--out onto a FIFO: written through it, still a FIFO" '[ $rc -eq 0 ] && [ -p out.fifo ] && [ "$(od -An -c -N4 fifo-copy.png | tr -d " ")" = "211PNG" ]'
check "--out /dev/null leaves /dev/null a device" '"$bin/emissive" --headless --frames 1 --out /dev/null 2>/dev/null && [ -c /dev/null ]'

# The program cache (runtime/render/program_cache.h): a first run saves the linked programs, a
# second loads them and draws the same picture; damaged files are replaced, not trusted; off
# with P3D_PROGRAM_CACHE=0; an unusable directory only means compiling. (`all_models` on GL:
# one program per specular model.)
pc() { "$bin/all_models" --headless --renderer gl --frames "$@" 2>/dev/null >/dev/null; }
P3D_PROGRAM_CACHE=0 pc 2 --out pc-none.png
P3D_CACHE_DIR=$tmp/pc pc 2 --out pc-first.png; rc1=$?
nfiles=$(ls "$tmp/pc"/*.bin 2>/dev/null | wc -l)
P3D_CACHE_DIR=$tmp/pc pc 2 --out pc-second.png; rc2=$?
check "program cache: a first run saves its programs ($nfiles files)" '[ $rc1 -eq 0 ] && [ "$nfiles" -ge 2 ]'
check "program cache: the run that loads them draws the same picture" '[ $rc2 -eq 0 ] && cmp -s pc-none.png pc-first.png && cmp -s pc-none.png pc-second.png'
for f in "$tmp/pc"/*.bin; do head -c 100 "$f" > "$f.cut"; mv "$f.cut" "$f"; done           # truncated
f1=$(ls "$tmp/pc"/*.bin | head -n 1); printf 'P3DPROG1 garbage garbage garbage' > "$f1"        # lying header
P3D_CACHE_DIR=$tmp/pc pc 2 --out pc-damaged.png; rc=$?
big=$(find "$tmp/pc" -name '*.bin' -size +1k | wc -l)
check "program cache: damaged files are recompiled and rewritten, same picture" '[ $rc -eq 0 ] && cmp -s pc-none.png pc-damaged.png && [ "$big" -eq "$nfiles" ]'
P3D_PROGRAM_CACHE=0 P3D_CACHE_DIR=$tmp/pc-off pc 1 --out pc-off.png
check "program cache: P3D_PROGRAM_CACHE=0 writes nothing" '[ ! -e "$tmp/pc-off" ]'
: > not-a-dir
err=$(P3D_CACHE_DIR=$tmp/not-a-dir/pc "$bin/all_models" --headless --renderer gl --frames 2 --out pc-nodir.png 2>&1 >/dev/null); rc=$?
check "program cache: an unusable directory only means compiling (silent, same picture)" '[ $rc -eq 0 ] && [ -z "$(grep -v ": wrote " <<<"$err")" ] && cmp -s pc-none.png pc-nodir.png'
env -u P3D_CACHE_DIR XDG_CACHE_HOME=$tmp/xdg "$bin/all_models" --headless --renderer gl --frames 1 --out pc-xdg.png >/dev/null 2>&1
check "program cache: in \$XDG_CACHE_HOME/p3d when P3D_CACHE_DIR is unset" '[ "$(ls "$tmp/xdg/p3d"/*.bin 2>/dev/null | wc -l)" -ge 2 ]'

# Two backends (different builds of llvmpipe that refuse each other's binaries) keep their own
# files: alternating them rewrites nothing.
P3D_CACHE_DIR=$tmp/pc-two "$bin/emissive" --backend osmesa --frames 1 --out two-a.png 2>/dev/null
before=$(cd "$tmp/pc-two" && ls -l --time-style=+%s.%N *.bin | awk '{print $6, $7}')
sleep 0.05
env "$egl_env" P3D_CACHE_DIR=$tmp/pc-two "$bin/emissive" --backend egl --frames 1 --out two-b.png 2>/dev/null
P3D_CACHE_DIR=$tmp/pc-two "$bin/emissive" --backend osmesa --frames 1 --out two-c.png 2>/dev/null
after=$(cd "$tmp/pc-two" && ls -l --time-style=+%s.%N *.bin | awk '{print $6, $7}' | grep -F -x -f <(echo "$before") | sort)
check "program cache: another backend's programs get their own files; none rewritten" '[ -n "$before" ] && [ "$after" = "$(sort <<<"$before")" ] && [ "$(ls "$tmp/pc-two"/*.bin | wc -l)" -eq $((2 * $(wc -l <<<"$before"))) ] && cmp -s two-a.png two-c.png'
# A FIFO under an entry's name (or anything not a regular file) is not a cached program: it
# is never opened (it would block start-up), and it is replaced by the program on store.
rm -rf "$tmp/pc-fifo" && mkdir -p "$tmp/pc-fifo"
P3D_CACHE_DIR=$tmp/pc-fifo pc 1 --out pc-fifo1.png
for f in "$tmp/pc-fifo"/*.bin; do rm "$f"; mkfifo "$f"; done
start=$(date +%s%N)
P3D_CACHE_DIR=$tmp/pc-fifo timeout 20 "$bin/all_models" --headless --renderer gl --frames 1 --out pc-fifo2.png >/dev/null 2>&1; rc=$?
secs=$(( ($(date +%s%N) - start) / 1000000000 ))
check "program cache: FIFOs under the entries' names: no hang ($secs s), same picture, entries regular again" '[ $rc -eq 0 ] && cmp -s pc-fifo1.png pc-fifo2.png && [ -z "$(find "$tmp/pc-fifo" -name "*.bin" ! -type f)" ] && [ "$(find "$tmp/pc-fifo" -name "*.bin" -type f | wc -l)" -ge 2 ]'
mkdir -p "$tmp/pc-full"
(cd "$tmp/pc-full" && for i in $(seq 1 1005); do : > "old$i.bin"; done && touch -d 2000-01-01 old*.bin && touch -d 2001-01-01 old1000.bin old1001.bin old1002.bin old1003.bin old1004.bin old1005.bin)
P3D_CACHE_DIR=$tmp/pc-full pc 1 --out pc-full.png; rc=$?
left=$(ls "$tmp/pc-full"/old*.bin | wc -l); own=$(ls "$tmp/pc-full"/*.bin | grep -vc '/old')
check "program cache: kept to 1000 files, the oldest removed ($left old, $own new)" '[ $rc -eq 0 ] && [ "$left" -eq 1000 ] && [ -e "$tmp/pc-full/old1005.bin" ] && [ "$own" -ge 2 ]'

echo "cli: $passes passed, $fails failed"
[ $fails -eq 0 ]
