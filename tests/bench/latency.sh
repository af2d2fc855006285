#!/usr/bin/env bash
# latency.sh [BIN_DIR] - input-to-frame latency and frame pacing of a real window (Xvfb), a
# benchmark (prints a Markdown table, asserts nothing).
#
# Sketch: tests/sketches/pace_probe (shininess's scene) at frameRate(60) and frameRate(30),
# run with --frame-log, which writes for every frame the mouse draw() saw and the system
# clock before draw() and after the frame was shown (the buffer swap returned).
#   pacing   SECONDS_IDLE (default 10) without input: the intervals between consecutive
#            frame ends: median, p90, p99, max, jitter (standard deviation), the mean rate
#   latency  MOVES (default 40) pointer moves at random phases against the frame grid, each
#            waited for until a draw() saw it. For each: `frames` = how many draw() calls
#            began after the move was sent but did not see it (0: the very next frame saw
#            it), `ms` = from just before the move to the end of the frame that saw it.
#            Two ways to move: x_pointer (tests/window/x_pointer.c: one open X connection,
#            the time stamps bracket the warp and its XSync) measures the runtime; xdotool
#            (a process per move, as a test script does it) adds its own start-up, shown too.
# Environment: SECONDS_IDLE, MOVES, RATES (default "60 30"), LABEL (a first column).
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=${1:-$here/../../build/bin}
if [ "${P3D_XVFB:-}" != 1 ]; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" env P3D_XVFB=1 bash "${BASH_SOURCE[0]}" "$@"
fi
for t in xdotool timeout awk; do command -v $t >/dev/null || { echo "latency.sh: needs $t (scripts/deps.sh test)" >&2; exit 1; }; done
for b in pace_probe x_pointer; do [ -x "$bin/$b" ] || { echo "latency.sh: $bin/$b is not built" >&2; exit 1; }; done
idle=${SECONDS_IDLE:-10} moves=${MOVES:-40} rates=${RATES:-60 30} label=${LABEL:-}
work=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill $pid 2>/dev/null; rm -rf "$work"' EXIT

lines() { wc -l <"$1"; }
wait_lines() {  # wait_lines FILE N: until FILE has N lines (20 s at most)
  local start=$SECONDS
  until [ "$(lines "$1")" -ge "$2" ]; do
    ((SECONDS - start > 20)) && { echo "latency.sh: the sketch stopped drawing" >&2; exit 1; }
    sleep 0.01
  done
}
# run_moves HOW OUT: MOVES moves with HOW (x_pointer or xdotool); "X Y T0 T1" lines to OUT.
run_moves() {
  local how=$1 out=$2 i x=0 y n start t0 t1
  : >"$out"
  if [ "$how" = x_pointer ]; then coproc XP { "$bin/x_pointer" "$wid"; }; fi
  for ((i = 1; i <= moves; i++)); do
    x=$(( (x + 97) % 400 )) y=$((100 + (i % 2) * 60))
    n=$(lines "$log")
    if [ "$how" = x_pointer ]; then
      echo "$x $y" >&"${XP[1]}"
      read -r line <&"${XP[0]}"
      echo "$line" >>"$out"
    else
      t0=$(date +%s%N)
      xdotool mousemove --window "$wid" $x $y
      t1=$(date +%s%N)
      echo "$x $y $t0 $t1" >>"$out"
    fi
    start=$SECONDS
    until tail -n +"$n" "$log" | grep -q "mouseX=$x mouseY=$y "; do
      ((SECONDS - start > 20)) && { echo "latency.sh: move $i to $x,$y never reached draw()" >&2; exit 1; }
      sleep 0.002
    done
    sleep "0.0$((RANDOM % 50 + 10))"  # a random phase against the frame grid
  done
  if [ "$how" = x_pointer ]; then exec {XP[1]}>&-; wait "$XP_PID" 2>/dev/null; fi
}
# latency LOG MOVES: "frames_median frames_max ms_median ms_p90 ms_max send_ms_median"
latency() {
  awk -v movesf="$2" '
    function pct(arr, n, p,   i, j, t, k) {  # sorts arr[1..n] in place; nearest rank
      for (i = 2; i <= n; i++) { t = arr[i]; for (j = i - 1; j >= 1 && arr[j] > t; j--) arr[j + 1] = arr[j]; arr[j + 1] = t }
      k = int(p * (n - 1) + 0.5) + 1; return arr[k > n ? n : k]
    }
    { for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
      N++; fx[N] = v["mouseX"]; fy[N] = v["mouseY"]; fs[N] = v["start_ns"]; fe[N] = v["end_ns"] }
    END {
      while ((getline line < movesf) > 0) {
        split(line, w, " "); x = w[1]; y = w[2]; t0 = w[3]; t1 = w[4]
        late = 0
        for (i = 1; i <= N; i++) {
          if (fs[i] <= t0) continue
          if (fx[i] == x && fy[i] == y) break
          late++
        }
        if (i > N) continue
        m++; lf[m] = late; lm[m] = (fe[i] - t0) / 1e6; sd[m] = (t1 - t0) / 1e6
      }
      printf "%d %d %.1f %.1f %.1f %.1f\n", pct(lf, m, .5), pct(lf, m, 1), pct(lm, m, .5), pct(lm, m, .9), pct(lm, m, 1), pct(sd, m, .5)
    }' "$1"
}

echo "| ${label:+pacing | }frameRate | mean fps | interval median ms | p90 | p99 | max | jitter (sd) ms | latency: frames median / max | ms median / p90 / max | via xdotool: ms median / p90 / max (xdotool itself) |"
echo "|${label:+---|}---|---|---|---|---|---|---|---|---|---|"
for fps in $rates; do
  log=$work/frames-$fps.txt
  xdotool mousemove 1000 740
  P3D_PROBE_FPS=$fps timeout -k 5 300 "$bin/pace_probe" --frame-log "$log" >/dev/null 2>"$work/stderr.txt" &
  pid=$!
  wid=$(timeout 20 xdotool search --sync --onlyvisible --name '^pace_probe' | head -n 1)
  [ -n "$wid" ] || { echo "latency.sh: no window" >&2; exit 1; }
  xdotool windowfocus "$wid" 2>/dev/null
  wait_lines "$log" 10
  idle_from=$(lines "$log")
  sleep "$idle"
  idle_to=$(lines "$log")
  run_moves x_pointer "$work/xp-$fps.txt"
  run_moves xdotool "$work/xdo-$fps.txt"
  kill $pid 2>/dev/null; wait $pid 2>/dev/null; pid=
  read -r f50 fmax m50 m90 mmax _ <<<"$(latency "$log" "$work/xp-$fps.txt")"
  read -r _ _ d50 d90 dmax dself <<<"$(latency "$log" "$work/xdo-$fps.txt")"
  awk -v fps="$fps" -v a="$idle_from" -v b="$idle_to" -v label="$label" \
      -v lat="$f50 / $fmax | $m50 / $m90 / $mmax | $d50 / $d90 / $dmax ($dself)" '
    function pct(arr, n, p,   i, j, t, k) {
      for (i = 2; i <= n; i++) { t = arr[i]; for (j = i - 1; j >= 1 && arr[j] > t; j--) arr[j + 1] = arr[j]; arr[j + 1] = t }
      k = int(p * (n - 1) + 0.5) + 1; return arr[k > n ? n : k]
    }
    { for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }; N++; fe[N] = v["end_ns"] }
    END {
      for (i = a + 1; i < b; i++) { d = (fe[i + 1] - fe[i]) / 1e6; n++; iv[n] = d; sum += d }
      mean = sum / n
      for (i = 1; i <= n; i++) ss += (iv[i] - mean) ^ 2
      printf "| %s%d | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %s |\n", (label != "" ? label " | " : ""), fps,
        1000 / mean, pct(iv, n, .5), pct(iv, n, .9), pct(iv, n, .99), iv[n], sqrt(ss / n), lat
    }' "$log"
done
echo
echo "($(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg); Xvfb + llvmpipe; ${idle} s idle per rate for pacing, $moves moves each way for latency)"
