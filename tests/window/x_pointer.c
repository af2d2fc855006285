/* x_pointer.c - benchmark helper (tests/bench/latency.sh): moves the pointer over one open X
 * connection, so a measured input latency is the runtime's, not a process start's (xdotool
 * starts a process per move: tens of ms on a loaded machine). Built only for the tests.
 *
 *   x_pointer WINDOW_ID    reads "X Y" lines from stdin; for each, warps the pointer to
 *                          (X, Y) inside WINDOW (XWarpPointer, as `xdotool mousemove
 *                          --window` does), waits for the server to have done it (XSync),
 *                          and prints "X Y T0 T1": the system clock in ns (as date +%s%N)
 *                          just before the warp and after the XSync. */
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static long long now_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return (long long)t.tv_sec * 1000000000LL + t.tv_nsec;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: x_pointer WINDOW_ID < lines of 'X Y'\n");
    return 2;
  }
  Window w = (Window)strtoul(argv[1], NULL, 0);
  Display* d = XOpenDisplay(NULL);
  if (!d || !w) {
    fprintf(stderr, "x_pointer: no display or bad window id\n");
    return 2;
  }
  int x, y;
  while (scanf("%d %d", &x, &y) == 2) {
    long long t0 = now_ns();
    XWarpPointer(d, None, w, 0, 0, 0, 0, x, y);
    XSync(d, False);
    long long t1 = now_ns();
    printf("%d %d %lld %lld\n", x, y, t0, t1);
    fflush(stdout);
  }
  XCloseDisplay(d);
  return 0;
}
