#!/usr/bin/env bash
# vs_processing_js.sh - the bench scenes (tests/bench/scenes: each a .pde for processing.js and
# a .cpp for this runtime, the same sketch) in this runtime and in processing.js in headless
# Chromium, in the same run, side by side. A benchmark: it prints a table and asserts nothing.
#
#   tests/bench/vs_processing_js.sh [--runs N] [--frames N] [--mouse X,Y] [--bin DIR] [SCENE...]
#   (or: cmake --build build --target bench_vs_pjs)
#
# processing.js comes from npm (processing-js 1.6.6) and Chromium from Debian (chromium),
# both installed on demand outside the repository: npm into $XDG_CACHE_HOME/p3d-bench (else
# ~/.cache/p3d-bench), Chromium with apt-get (as root, or through sudo).
#
# How each side is timed, the same way:
#  * processing.js: the page builds the sketch (new Processing(canvas, source): compile and
#    setup()), stops its timer loop (noLoop()), and then draws every frame itself, one
#    redraw() after the other, each followed by a 1-pixel gl.readPixels, which waits until the
#    GPU (SwiftShader: Chromium runs with --disable-gpu) has finished the frame, as this
#    runtime's GL renderer finishes each frame with glFinish. No requestAnimationFrame or
#    setInterval is involved, so nothing waits for a display. 10 frames warm up, then
#    --frames are timed; the median. Its start-up is navigation start to the end of the first
#    frame (processing.js's 800 kB of JavaScript parsed, the sketch compiled, setup(), one
#    frame), from performance.now().
#  * this runtime: the scene's executable, headless, --frames frames at the same mouse
#    position, --stats (median frame time; start-up = process start to the end of the first
#    frame) and --counters (which renderer drew). The per-stage breakdown is the CPU
#    renderer's (--stats' "stages:" line, contract C5): API and tessellation, vertex, raster,
#    resolve medians; "-" where the renderer reports none.
# Runs alternate (processing.js, this runtime, processing.js, ...) so that the machine's drift
# hits both; each cell is the median of the runs. A loaded machine makes both slower, not
# equally: the load average is printed with the table.
set -u
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=3 frames=300 mouse=320,180 bin=$root/build/bin
scenes=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --mouse) mouse=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    -h | --help) sed -n '2,30p' "$0"; exit 0 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
if [ ${#scenes[@]} -eq 0 ]; then
  for f in "$here"/scenes/*.pde; do [ -e "$f" ] && scenes+=("$(basename "$f" .pde)"); done
fi
[ ${#scenes[@]} -gt 0 ] || { echo "vs_processing_js: no scenes in $here/scenes" >&2; exit 1; }

# --- processing.js and Chromium, on demand -----------------------------------------------------
cache=${XDG_CACHE_HOME:-$HOME/.cache}/p3d-bench
pjs=$cache/npm/node_modules/processing-js/processing.js
if [ ! -f "$pjs" ]; then
  echo "vs_processing_js: installing processing-js 1.6.6 from npm into $cache/npm" >&2
  mkdir -p "$cache/npm" && npm install --prefix "$cache/npm" --no-audit --no-fund --loglevel=error processing-js@1.6.6 >&2 ||
    { echo "vs_processing_js: npm install processing-js failed" >&2; exit 1; }
fi
chromium=$(command -v chromium || true)
if [ -z "$chromium" ]; then
  echo "vs_processing_js: installing Debian's chromium" >&2
  sudo=; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get install -y chromium >&2 || { $sudo apt-get update >&2 && $sudo apt-get install -y chromium >&2; }
  chromium=$(command -v chromium) || { echo "vs_processing_js: no chromium" >&2; exit 1; }
fi

pjs_gl=
work=$(mktemp -d)
[ -n "${P3D_BENCH_KEEP:-}" ] || trap 'rm -rf "$work"' EXIT  # P3D_BENCH_KEEP=1: keep the pages (to look at them)
cp "$pjs" "$work/processing.js"
[ -n "${P3D_BENCH_KEEP:-}" ] && echo "vs_processing_js: pages in $work" >&2
mx=${mouse%,*} my=${mouse#*,}

# The page for one scene: the harness above, the .pde's text as a JavaScript string.
page() {
  local pde=$1 out=$2
  local src
  src=$(node -e 'process.stdout.write(JSON.stringify(require("fs").readFileSync(process.argv[1], "utf8")))' "$pde") || return 1
  cat >"$out" <<EOF
<!doctype html><html><head><meta charset="utf-8"></head><body>
<canvas id="c"></canvas><pre id="out">not run</pre>
<script src="processing.js"></script>
<script>
function glName(gl) {  // the GL under WebGL (SwiftShader, or a GPU)
  if (!gl || !gl.getParameter) return "none";
  var info = gl.getExtension("WEBGL_debug_renderer_info");
  return gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
}
(function () {
  var out = document.getElementById("out");
  try {
    var p = new Processing(document.getElementById("c"), $src);
    p.noLoop();  // the frames are drawn below, one after the other
    var gl = p.externals.context, px = new Uint8Array(4);
    var finish = function () { if (gl && gl.readPixels) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); };
    p.mouseX = $mx; p.mouseY = $my;
    p.redraw(); finish();
    var startup = performance.now();
    var times = [];
    for (var i = 0; i < 10 + $frames; i++) {
      var a = performance.now();
      p.redraw(); finish();
      if (i >= 10) times.push(performance.now() - a);
    }
    times.sort(function (x, y) { return x - y; });
    out.textContent = "RESULT median_ms=" + times[times.length >> 1].toFixed(2) + " startup_ms=" + startup.toFixed(1) +
                      " gl=" + glName(gl);
  } catch (e) {
    out.textContent = "ERROR " + e;
  }
})();
</script></body></html>
EOF
}

# One processing.js run: prints "median startup" or nothing.
run_pjs() {
  local html=$1 dom
  dom=$(timeout 600 "$chromium" --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader \
          --disable-background-networking --disable-component-update --disable-sync --no-first-run \
          --user-data-dir="$(mktemp -d -p "$work")" --allow-file-access-from-files --dump-dom "file://$html" 2>/dev/null)
  sed -n 's/.*RESULT median_ms=\([0-9.]*\) startup_ms=\([0-9.]*\) gl=\([^<]*\)<.*/\1 \2 \3/p' <<<"$dom" | head -n 1
  grep -o 'id="out">ERROR [^<]*' <<<"$dom" | head -n 1 | sed 's/^id="out">/vs_processing_js: /' >&2
}

# One run here: prints "median startup renderer api vertex raster resolve" or nothing.
run_p3d() {
  local exe=$1 text
  text=$("$exe" --headless --frames "$frames" --mouse "$mouse" --stats --counters --out /dev/null 2>/dev/null) || return 0
  local med start rend api vert rast res
  med=$(sed -n 's/^stats: .*median_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  start=$(sed -n 's/^stats: .*startup_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  rend=$(sed -n 's/^counters: .* renderer=\([a-z]*\).*/\1/p' <<<"$text")
  api=$(sed -n 's/^stages: .*api_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  vert=$(sed -n 's/^stages: .*vertex_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  rast=$(sed -n 's/^stages: .*raster_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  res=$(sed -n 's/^stages: .*resolve_ms=\([0-9.]*\).*/\1/p' <<<"$text")
  [ -n "$med" ] && echo "$med $start ${rend:--} ${api:--} ${vert:--} ${rast:--} ${res:--}"
}

# The median of the numbers on stdin ("-" if none).
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "-"; else print v[int((NR + 1) / 2)] }'; }

echo "processing.js 1.6.6 in $("$chromium" --version 2>/dev/null | head -n 1) (headless, --disable-gpu: WebGL on SwiftShader) against $bin;"
echo "mouse at ($mouse), $runs runs x $frames frames each, alternating; load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
echo "| scene | processing.js ms/frame | p3d ms/frame | ratio | p3d start-up ms | processing.js start-up ms | renderer | api ms | vertex ms | raster ms | resolve ms |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for s in "${scenes[@]}"; do
  pde=$here/scenes/$s.pde exe=$bin/$s
  [ -f "$pde" ] || { echo "| $s | no $pde |"; continue; }
  page "$pde" "$work/$s.html" || { echo "| $s | the page could not be made |"; continue; }
  : >"$work/$s.pjs"; : >"$work/$s.p3d"
  for ((r = 0; r < runs; r++)); do
    run_pjs "$work/$s.html" >>"$work/$s.pjs"
    [ -x "$exe" ] && run_p3d "$exe" >>"$work/$s.p3d"
  done
  col() { awk -v c="$2" '$c != "-" { print $c }' "$1" | median; }
  pm=$(col "$work/$s.pjs" 1) ps=$(col "$work/$s.pjs" 2)
  pgl=$(cut -d' ' -f3- "$work/$s.pjs" | sort -u | head -n 1)
  [ -n "$pgl" ] && pjs_gl=$pgl
  om=$(col "$work/$s.p3d" 1) os=$(col "$work/$s.p3d" 2)
  rend=$(awk '{ print $3 }' "$work/$s.p3d" | sort -u | tr '\n' ' ')
  ratio=-
  [ "$pm" != - ] && [ "$om" != - ] && ratio=$(awk -v a="$pm" -v b="$om" 'BEGIN { printf "%.1f", (b > 0 ? a / b : 0) }')
  echo "| $s | $pm | $om | $ratio | $os | $ps | ${rend:--} | $(col "$work/$s.p3d" 4) | $(col "$work/$s.p3d" 5) | $(col "$work/$s.p3d" 6) | $(col "$work/$s.p3d" 7) |"
done
echo
echo "ratio = processing.js ms/frame / p3d ms/frame (higher: this runtime is faster). processing.js's WebGL: ${pjs_gl:-none}."
