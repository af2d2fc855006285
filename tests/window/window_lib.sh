# window_lib.sh - shared by test_window.sh and test_live.sh (sourced, not run): skipping,
# the work directory and cleanup, logging, waits on a sketch's log, starting a sketch in a
# window. Call window_init after the script has re-run itself under Xvfb.
#
# Every wait is on a condition (a log line, a file, the process ending) with a deadline, and
# every child runs under `timeout`, so a hung sketch fails the test instead of hanging it.
skip() {  # skip(reason): 77 (CTest SKIP_RETURN_CODE) unless CI is set
  if [ -n "${CI:-}" ]; then
    echo "FAIL: $1 (CI is set, so this is a failure, not a skip)" >&2
    exit 1
  fi
  echo "SKIP: $1" >&2
  exit 77
}

WAIT=${WAIT:-20}  # seconds to wait for any one expected condition (generous: loaded CI)
window_init() {  # the work directory (kept with KEEP=1 or on failure) and the cleanup trap
  work=$(mktemp -d "${TMPDIR:-/tmp}/p3d-window.XXXXXX")
  pids=()
  ok=0
  cleanup() {
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
    if [ $ok = 1 ] && [ -z "${KEEP:-}" ]; then rm -rf "$work"; else echo "(files kept in $work)" >&2; fi
  }
  trap cleanup EXIT
  trap 'exit 1' INT TERM HUP
}

LOG=/dev/null
PID=
MARK=0
T0=$(date +%s%N)
say() { printf '[%5.1fs] %s\n' "$(( ($(date +%s%N) - T0) / 1000000 ))e-3" "$*"; }
fail() {
  echo "FAIL: $*" >&2
  if [ "$LOG" != /dev/null ] && [ -s "$LOG" ]; then
    echo "--- last callbacks in $LOG, then its last draw() lines:" >&2
    grep -v '^draw' "$LOG" | tail -n 15 >&2
    grep '^draw' "$LOG" | tail -n 3 >&2
  fi
  [ -s "$work/stderr.txt" ] && { echo "--- sketch stderr:" >&2; tail -n 10 "$work/stderr.txt" >&2; }
  exit 1
}
xdo() { timeout 10 xdotool "$@" || fail "xdotool $* failed (rc $?)"; }

# mark: later waits and counts only look at log lines written after this point.
mark() { MARK=$(wc -l <"$LOG"); }
since_mark() { tail -n +"$((MARK + 1))" "$LOG"; }
count_since() { since_mark | grep -cEx -- "$1"; }
# wait_line ERE [SECONDS]: a whole log line after the mark matches ERE.
wait_line() {
  local re=$1 limit=${2:-$WAIT} start=$SECONDS
  until since_mark | grep -qEx -- "$re"; do
    [ -n "$PID" ] && ! kill -0 "$PID" 2>/dev/null && fail "the sketch ended while waiting for /$re/"
    ((SECONDS - start >= limit)) && fail "no log line /$re/ within ${limit}s"
    sleep 0.02
  done
}
# draw_re [field=ERE ...]: a draw line, any value for the fields not given.
draw_re() {
  local -A v=([frame]='[0-9]+' [mouseX]='-?[0-9]+' [mouseY]='-?[0-9]+' [pmouseX]='-?[0-9]+'
    [pmouseY]='-?[0-9]+' [mouseIsPressed]='[01]' [keyIsPressed]='[01]' [key]='-?[0-9]+'
    [keyCode]='-?[0-9]+')
  local kv
  for kv in "$@"; do v[${kv%%=*}]=${kv#*=}; done
  echo "draw frame=${v[frame]} mouseX=${v[mouseX]} mouseY=${v[mouseY]} pmouseX=${v[pmouseX]}" \
    "pmouseY=${v[pmouseY]} mouseIsPressed=${v[mouseIsPressed]} keyIsPressed=${v[keyIsPressed]}" \
    "key=${v[key]} keyCode=${v[keyCode]}"
}
wait_exit() {  # wait_exit SECONDS: the sketch process ends; sets RC and EXIT_MS
  local limit_ms=$(($1 * 1000)) t=$(date +%s%N)
  while kill -0 "$PID" 2>/dev/null; do
    (($(date +%s%N) - t > limit_ms * 1000000)) && fail "the sketch still runs $1 s later"
    sleep 0.02
  done
  EXIT_MS=$((($(date +%s%N) - t) / 1000000))
  wait "$PID"
  RC=$?
  PID=
}
# start_sketch EXE ARGS...: run it in a window (under timeout), log to $LOG; sets PID, WID.
start_sketch() {
  local exe=$1 name
  name=$(basename "$exe")
  shift
  timeout -k 5 120 "$exe" "$@" >"$LOG" 2>"$work/stderr.txt" &
  PID=$!
  pids+=("$PID")
  # The title is the name, then "name — 60.0 fps" from half a second on.
  WID=$(timeout "$WAIT" xdotool search --sync --onlyvisible --name "^$name( |$)" | head -n 1)
  [ -n "$WID" ] || fail "no visible window named $name within ${WAIT}s"
  say "$name: window $WID, $(xdotool getwindowgeometry "$WID" | tr -s ' \n' ' ')"
  # Keyboard focus: without a window manager it follows the pointer (PointerRoot); give it
  # to the window explicitly too. (Not fatal: some servers refuse, the pointer suffices.)
  timeout 5 xdotool windowfocus --sync "$WID" 2>/dev/null || say "(windowfocus refused; focus follows the pointer)"
}

