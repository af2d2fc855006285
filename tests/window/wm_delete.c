/* wm_delete.c - test helper: asks a window to close the way a window manager's close button
 * does (ICCCM 4.2.8.1): a WM_PROTOCOLS ClientMessage carrying WM_DELETE_WINDOW. Xvfb has no
 * window manager, so test_live.sh sends it with this. Built only for the tests.
 *
 *   wm_delete WINDOW_ID     (decimal or 0x hex, as xdotool prints it)
 * Exit 0: sent, and the window lists WM_DELETE_WINDOW in its WM_PROTOCOLS (the protocol a
 * client must opt into); 1: it does not (nothing sent); 2: usage or no display. */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: wm_delete WINDOW_ID\n");
    return 2;
  }
  char* end = NULL;
  unsigned long id = strtoul(argv[1], &end, 0);
  if (!end || *end || id == 0) {
    fprintf(stderr, "wm_delete: bad window id '%s'\n", argv[1]);
    return 2;
  }
  Display* d = XOpenDisplay(NULL);
  if (!d) {
    fprintf(stderr, "wm_delete: cannot open the display\n");
    return 2;
  }
  Window w = (Window)id;
  Atom protocols = XInternAtom(d, "WM_PROTOCOLS", False);
  Atom del = XInternAtom(d, "WM_DELETE_WINDOW", False);
  Atom* list = NULL;
  int n = 0, listed = 0;
  if (XGetWMProtocols(d, w, &list, &n)) {
    for (int i = 0; i < n; i++) listed |= list[i] == del;
    XFree(list);
  }
  if (!listed) {
    fprintf(stderr, "wm_delete: window 0x%lx does not list WM_DELETE_WINDOW in WM_PROTOCOLS\n", id);
    XCloseDisplay(d);
    return 1;
  }
  XEvent e = {0};
  e.xclient.type = ClientMessage;
  e.xclient.window = w;
  e.xclient.message_type = protocols;
  e.xclient.format = 32;
  e.xclient.data.l[0] = (long)del;
  e.xclient.data.l[1] = CurrentTime;
  XSendEvent(d, w, False, NoEventMask, &e);
  XSync(d, False);
  XCloseDisplay(d);
  printf("wm_delete: sent WM_DELETE_WINDOW to 0x%lx\n", id);
  return 0;
}
