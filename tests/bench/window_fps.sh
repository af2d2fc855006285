#!/usr/bin/env bash
# window_fps.sh [BIN_DIR] - frame rate of each chapter sketch in a real window (Xvfb, llvmpipe)
# with the pointer held at several places, a benchmark (prints a Markdown table, asserts
# nothing). Run it under a display: xvfb-run -a -s "-screen 0 1280x800x24" tests/bench/window_fps.sh
#
# Each sketch runs at its default frameRate(60) with --frame-log (per frame: the mouse draw()
# saw, the clock before draw() and after the frame was shown). For each pointer position the
# pointer is moved into the window, the first half second is skipped, and the next SECONDS
# (default 3) of frames that saw that position give the mean rate, the median and the worst
# interval between frame ends, and the median draw-to-shown time.
# Environment: SECONDS_PER (default 3), SKETCHES, XS (pointer x values, default "0 100 200 300 399").
set -u
bin="${1:-build/bin}"
per="${SECONDS_PER:-3}"
sketches="${SKETCHES:-ambient specular shininess emissive}"
xs="${XS:-0 100 200 300 399}"
for t in xdotool timeout awk; do command -v $t >/dev/null || { echo "window_fps.sh: needs $t (scripts/deps.sh test)" >&2; exit 1; }; done
[ -n "${DISPLAY:-}" ] || { echo "window_fps.sh: no display (run it under xvfb-run -a)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| sketch | mouseX | mean fps | interval median ms | max ms | frame work median ms | frames |"
echo "|--------|--------|----------|--------------------|--------|----------------------|--------|"
for s in $sketches; do
  log="$work/$s.log"
  timeout -k 5 120 "$bin/$s" --frame-log "$log" >/dev/null 2>"$work/$s.err" &
  pid=$!
  wid=$(timeout 20 xdotool search --sync --onlyvisible --name "^$s" | head -n 1)
  [ -n "$wid" ] || { echo "window_fps.sh: no window for $s" >&2; kill $pid 2>/dev/null; continue; }
  for x in $xs; do
    xdotool mousemove --window "$wid" "$x" 150
    sleep 0.5
    from=$(wc -l < "$log")
    sleep "$per"
    tail -n +"$((from + 1))" "$log" | awk -v x="$x" -v s="$s" '
      function isort(v, k,   i, j, t) { for (i = 2; i <= k; i++) { t = v[i]; for (j = i - 1; j >= 1 && v[j] > t; j--) v[j+1] = v[j]; v[j+1] = t } }
      { split($2, a, "="); split($4, b, "="); split($5, c, "=");
        if (a[2] != x) next;
        n++; st[n] = b[2]; en[n] = c[2]; }
      END {
        if (n < 3) { printf "| %s | %s | (no frames) | | | | %d |\n", s, x, n; exit }
        for (i = 2; i <= n; i++) iv[i-1] = (en[i] - en[i-1]) / 1e6;
        for (i = 1; i <= n; i++) wk[i] = (en[i] - st[i]) / 1e6;
        m = n - 1; isort(iv, m); isort(wk, n);
        printf "| %s | %d | %.1f | %.2f | %.1f | %.2f | %d |\n", s, x, m / ((en[n] - en[1]) / 1e9), iv[int((m + 1) / 2)], iv[m], wk[int((n + 1) / 2)], n }'
  done
  kill $pid 2>/dev/null
  wait $pid 2>/dev/null
done
