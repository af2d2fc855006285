// The live window's pure parts: the letterbox and cursor mapping (window_map.h, for resized
// and high-DPI windows), the frame pacer's deadlines (pacing.h), and --record's lines
// (event_record.h), which must parse back into the same events.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "core/event_record.h"
#include "core/events_file.h"
#include "main/pacing.h"
#include "platform/window_map.h"
#include "processing.h"

using namespace p3d;

namespace {
void map(double cx, double cy, int ww, int wh, int fw, int fh, int& x, int& y) {
  windowToSketch(cx, cy, ww, wh, fw, fh, 400, 300, x, y);
}
}  // namespace

TEST(WindowMap, SameSizeIsIdentity) {
  Viewport v = fitViewport(400, 300, 400, 300);
  EXPECT_EQ(v.x, 0); EXPECT_EQ(v.y, 0); EXPECT_EQ(v.w, 400); EXPECT_EQ(v.h, 300);
  int x, y;
  for (int px : {0, 1, 37, 199, 399}) {
    map(px, 299 - px * 299 / 399, 400, 300, 400, 300, x, y);
    EXPECT_EQ(x, px);
    EXPECT_EQ(y, 299 - px * 299 / 399);
  }
}

// A high-DPI screen with content scale 2: the window is 400x300 screen units, the
// framebuffer 800x600 pixels; GLFW reports the cursor in screen units. Xvfb cannot fake this.
TEST(WindowMap, ContentScale2KeepsSketchPixels) {
  Viewport v = fitViewport(400, 300, 800, 600);
  EXPECT_EQ(v.x, 0); EXPECT_EQ(v.y, 0); EXPECT_EQ(v.w, 800); EXPECT_EQ(v.h, 600);
  int x, y;
  map(37, 263, 400, 300, 800, 600, x, y);
  EXPECT_EQ(x, 37); EXPECT_EQ(y, 263);
  map(399.75, 299.5, 400, 300, 800, 600, x, y);  // sub-unit cursor positions exist at scale 2
  EXPECT_EQ(x, 399); EXPECT_EQ(y, 299);
  map(0, 0, 400, 300, 800, 600, x, y);
  EXPECT_EQ(x, 0); EXPECT_EQ(y, 0);
  // The same window dragged to 2x its size on that screen: 800x600 units, 1600x1200 pixels.
  map(74, 526, 800, 600, 1600, 1200, x, y);
  EXPECT_EQ(x, 37); EXPECT_EQ(y, 263);
}

TEST(WindowMap, ResizedTo2xMapsBack) {
  int x, y;
  for (int px = 0; px < 400; px += 7) {
    map(2 * px, 2 * (px % 300), 800, 600, 800, 600, x, y);
    EXPECT_EQ(x, px);
    EXPECT_EQ(y, px % 300);
    map(2 * px + 1, 2 * (px % 300) + 1, 800, 600, 800, 600, x, y);  // the other half of the 2x2 block
    EXPECT_EQ(x, px);
    EXPECT_EQ(y, px % 300);
  }
}

// A 4:3 sketch in a wide window: bars left and right; in a tall one, bars top and bottom.
TEST(WindowMap, LetterboxKeepsAspectAndCentres) {
  Viewport wide = fitViewport(400, 300, 1000, 300);
  EXPECT_EQ(wide.w, 400); EXPECT_EQ(wide.h, 300); EXPECT_EQ(wide.x, 300); EXPECT_EQ(wide.y, 0);
  Viewport tall = fitViewport(400, 300, 400, 700);
  EXPECT_EQ(tall.w, 400); EXPECT_EQ(tall.h, 300); EXPECT_EQ(tall.x, 0); EXPECT_EQ(tall.y, 200);
  int x, y;
  map(300, 0, 1000, 300, 1000, 300, x, y);  // the picture's top-left pixel
  EXPECT_EQ(x, 0); EXPECT_EQ(y, 0);
  map(299, 150, 1000, 300, 1000, 300, x, y);  // on the left bar, just outside: -1, not 0
  EXPECT_EQ(x, -1); EXPECT_EQ(y, 150);
  map(200, 499, 400, 700, 400, 700, x, y);
  EXPECT_EQ(x, 200); EXPECT_EQ(y, 299);
  map(200, 500, 400, 700, 400, 700, x, y);  // below the picture
  EXPECT_EQ(y, 300);
}

TEST(WindowMap, DegenerateSizesDoNotDivideByZero) {
  Viewport v = fitViewport(400, 300, 0, 0);
  EXPECT_EQ(v.w, 0); EXPECT_EQ(v.h, 0);
  v = fitViewport(0, 300, 800, 600);
  EXPECT_EQ(v.w, 800); EXPECT_EQ(v.h, 600);
  v = fitViewport(400, 1, 3, 1000);  // very thin: never a 0-pixel picture
  EXPECT_GE(v.w, 1); EXPECT_GE(v.h, 1);
  int x = 7, y = 7;
  map(12, 34, 0, 0, 0, 0, x, y);  // a minimised window
  EXPECT_EQ(x, 12); EXPECT_EQ(y, 34);
}

TEST(Pacing, DeadlinesDoNotDrift) {
  using namespace std::chrono;
  const PaceClock::duration period = duration_cast<PaceClock::duration>(duration<double, std::milli>(1000.0 / 60));
  PaceClock::time_point t0{}, d = t0;
  // Every wake-up 0.7 ms late: the deadlines stay on the grid t0 + k * period.
  for (int k = 1; k <= 600; k++) d = nextDeadline(d, d + microseconds(700), period);
  EXPECT_EQ(d - t0, 600 * period);
  // A frame 3 periods late restarts the grid at that frame's end (no catch-up burst)...
  PaceClock::time_point late = d + 3 * period;
  PaceClock::time_point r = nextDeadline(d, late, period);
  EXPECT_EQ(r, late);
  // ...and one less than a period late keeps the grid (the next wait is shorter).
  EXPECT_EQ(nextDeadline(d, d + period / 2, period), d + period);
}

TEST(Pacing, WaitKeepsTheAverageRate) {
  using namespace std::chrono;
  FramePacer p;
  p.wait(5);  // starts the grid
  auto t0 = PaceClock::now();
  for (int i = 0; i < 20; i++) p.wait(5);
  double ms = duration<double, std::milli>(PaceClock::now() - t0).count();
  // 20 periods of 5 ms. Never shorter; a loaded machine can make it longer (not asserted
  // tightly: speed is measured in tests/bench/latency.sh, not here).
  EXPECT_GE(ms, 99.0);
}

// Each recorded line parses back (events_file.h) into the event that was recorded.
TEST(Record, LinesReplayTheSameEvents) {
  std::vector<InputEvent> in;
  InputEvent e;
  e.type = EventType::MouseMove; e.x = 37; e.y = 263; in.push_back(e);
  e.type = EventType::MousePress; e.button = RIGHT; in.push_back(e);
  e.type = EventType::MouseRelease; in.push_back(e);
  for (auto [k, code] : {std::pair{'a', 'A'}, {'A', 'A'}, {' ', ' '}, {'7', '7'}}) {
    e = InputEvent{}; e.type = EventType::KeyDown; e.key = k; e.keyCode = code; in.push_back(e);
    e.type = EventType::KeyUp; in.push_back(e);
  }
  e = InputEvent{}; e.type = EventType::KeyDown; e.key = CODED; e.keyCode = UP; in.push_back(e);
  e.key = ESC; e.keyCode = ESC; in.push_back(e);
  e.key = ENTER; e.keyCode = ENTER; in.push_back(e);
  std::string text;
  int mx = 37, my = 263;
  for (size_t i = 0; i < in.size(); i++) text += std::to_string(5 + i) + " " + EventRecorder::format(in[i], mx, my) + "\n";
  std::vector<ScheduledEvent> out;
  std::string err;
  ASSERT_TRUE(parseEvents(text, "rec", out, err)) << err << "\n" << text;
  ASSERT_EQ(out.size(), in.size()) << text;
  for (size_t i = 0; i < in.size(); i++) {
    EXPECT_EQ(out[i].frame, long(5 + i));
    EXPECT_EQ(int(out[i].event.type), int(in[i].type)) << i;
    EXPECT_EQ(out[i].event.key, in[i].key) << i;
    EXPECT_EQ(out[i].event.keyCode, in[i].keyCode) << i;
    if (in[i].type == EventType::MouseMove) { EXPECT_EQ(out[i].event.x, 37); EXPECT_EQ(out[i].event.y, 263); }
    if (in[i].type == EventType::MousePress || in[i].type == EventType::MouseRelease) EXPECT_EQ(out[i].event.button, RIGHT);
  }
}

// What the format cannot say becomes a comment, never a wrong event.
TEST(Record, UnsayableKeysAreComments) {
  InputEvent e;
  e.type = EventType::KeyDown;
  e.key = '!'; e.keyCode = '1';  // shift+1
  EXPECT_EQ(EventRecorder::format(e, 0, 0), "keydown !  # keyCode 49 in the window, 33 replayed");
  e.key = '#'; e.keyCode = '3';
  EXPECT_EQ(EventRecorder::format(e, 0, 0).rfind("# keydown key=35", 0), 0u);
  e.key = CODED; e.keyCode = 290;  // F1
  EXPECT_EQ(EventRecorder::format(e, 0, 0).rfind("# keydown key=65535 keyCode=290", 0), 0u);
  // A press away from the mouse gets a move first.
  e = InputEvent{}; e.type = EventType::MousePress; e.button = LEFT; e.x = 5; e.y = 6;
  EXPECT_EQ(EventRecorder::format(e, 1, 2), "mouse 5 6  # the press's position\npress LEFT");
  EXPECT_EQ(EventRecorder::format(e, 5, 6), "press LEFT");
}
