// Events files and Processing's input delivery rules (PApplet's event queue).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/events_file.h"
#include "main/options.h"
#include "processing.h"
#include "recording_renderer.h"

using namespace p3d;

namespace {
std::vector<std::string> gLog;
void logPressed() { gLog.push_back("pressed " + std::to_string(key) + " " + std::to_string(keyCode)); }
void logTyped() { gLog.push_back("typed " + std::to_string(key)); }
void logReleased() { gLog.push_back("released " + std::to_string(key) + " held=" + std::to_string(keyIsPressed)); }
void logMousePressed() {
  gLog.push_back("mousePressed " + std::to_string(mouseButton) + " " + std::to_string(mouseIsPressed));
}
void logMoved() { gLog.push_back("moved " + std::to_string(mouseX) + " p" + std::to_string(pmouseX)); }
void logDragged() { gLog.push_back("dragged " + std::to_string(mouseX) + " p" + std::to_string(pmouseX)); }

void freshInput() {
  fake::freshSketch();
  gLog.clear();
  auto& cb = ctx().callbacks;
  cb.keyPressed = logPressed;
  cb.keyTyped = logTyped;
  cb.keyReleased = logReleased;
  cb.mousePressed = logMousePressed;
  cb.mouseMoved = logMoved;
  cb.mouseDragged = logDragged;
}
InputEvent move(int x, int y) {
  InputEvent e;
  e.type = EventType::MouseMove;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent keyEvent(EventType t, const std::string& name) {
  InputEvent e;
  e.type = t;
  EXPECT_TRUE(keyFromName(name, e.key, e.keyCode)) << name;
  return e;
}
bool parse(const std::string& text, std::vector<ScheduledEvent>& out, std::string& err) {
  return parseEvents(text, "ev.txt", out, err);
}
}  // namespace

TEST(EventsFile, ParsesEveryEventKindWithComments) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  ASSERT_TRUE(parse("# a timeline\n"
                    "1 mouse 10 20   # move\n"
                    "\n"
                    "2 press\n2 release RIGHT\n3 key a\n3 keydown UP\n4 keyup UP\n5 save out/f-####.png\n",
                    ev, err))
      << err;
  ASSERT_EQ(ev.size(), 8u);  // 'key' is a press and a release
  EXPECT_EQ(ev[0].frame, 1);
  EXPECT_EQ(ev[0].event.x, 10);
  EXPECT_EQ(ev[1].event.button, LEFT);
  EXPECT_EQ(ev[2].event.button, RIGHT);
  EXPECT_EQ(ev[3].event.type, EventType::KeyDown);
  EXPECT_EQ(ev[4].event.type, EventType::KeyUp);
  EXPECT_EQ(ev[5].event.key, CODED);
  EXPECT_EQ(ev[5].event.keyCode, UP);
  EXPECT_EQ(ev[7].event.path, "out/f-####.png");  // '#' inside a word is not a comment
}

TEST(EventsFile, ErrorsNameTheLine) {
  std::vector<ScheduledEvent> ev;
  std::string err;
  EXPECT_FALSE(parse("1 mouse 1 2\n\n3 jump\n", ev, err));
  EXPECT_EQ(err.rfind("ev.txt:3: unknown event 'jump'", 0), 0u) << err;
  EXPECT_FALSE(parse("5 key a\n2 key b\n", ev, err));
  EXPECT_NE(err.find("ev.txt:2:"), std::string::npos) << err;
  EXPECT_NE(err.find("frame order"), std::string::npos) << err;
  EXPECT_FALSE(parse("1 key F13\n", ev, err));
  EXPECT_NE(err.find("unknown key 'F13'"), std::string::npos) << err;
  EXPECT_FALSE(parse("x mouse 1 2\n", ev, err));
  EXPECT_FALSE(parse("-1 mouse 1 2\n", ev, err));
  EXPECT_FALSE(parse("99999999999 mouse 1 2\n", ev, err));
  EXPECT_FALSE(parse("1 mouse 1\n", ev, err));
  EXPECT_FALSE(parse("1 mouse 1 2.5\n", ev, err));
  EXPECT_FALSE(parse("1 press MIDDLE\n", ev, err));
  EXPECT_TRUE(parse("", ev, err));  // empty: no events
  EXPECT_TRUE(ev.empty());
}

TEST(KeyNames, JavaAwtCodes) {
  int k, c;
  ASSERT_TRUE(keyFromName("a", k, c));
  EXPECT_EQ(k, 'a');
  EXPECT_EQ(c, 'A');
  ASSERT_TRUE(keyFromName("ENTER", k, c));
  EXPECT_EQ(k, 10);
  EXPECT_EQ(c, 10);
  ASSERT_TRUE(keyFromName("ESC", k, c));
  EXPECT_EQ(k, 27);
  ASSERT_TRUE(keyFromName("SHIFT", k, c));
  EXPECT_EQ(k, CODED);
  EXPECT_EQ(c, 16);
  EXPECT_FALSE(keyFromName("ab", k, c));
}

TEST(Input, FirstMouseEventDoesNotJumpFromZero) {
  freshInput();
  deliver(move(100, 50));
  EXPECT_EQ(pmouseX, 100);
  EXPECT_EQ(gLog.back(), "moved 100 p100");
  deliver(move(120, 50));
  EXPECT_EQ(gLog.back(), "moved 120 p100");  // in a handler: the previous event's position
}

TEST(Input, PmouseInDrawIsWhatThePreviousDrawSaw) {
  freshInput();
  beforeDraw();
  afterDraw();  // frame 1 saw (0, 0)... the first event then resets pmouse
  deliver(move(10, 0));
  deliver(move(20, 0));
  deliver(move(30, 0));
  beforeDraw();  // frame 2
  EXPECT_EQ(mouseX, 30);
  EXPECT_EQ(pmouseX, 10);  // the first event set dmouse = (10, 0): no jump from 0
  afterDraw();
  deliver(move(50, 0));
  beforeDraw();  // frame 3
  EXPECT_EQ(mouseX, 50);
  EXPECT_EQ(pmouseX, 30);
  afterDraw();
  beforeDraw();  // frame 4, no events
  EXPECT_EQ(pmouseX, 50);
}

TEST(Input, PressSetsStateBeforeTheCallbackAndDragsFollow) {
  freshInput();
  deliver(move(5, 5));
  InputEvent p;
  p.type = EventType::MousePress;
  p.button = RIGHT;
  p.x = 5;
  p.y = 5;
  deliver(p);
  EXPECT_EQ(gLog.back(), "mousePressed 39 1");
  deliver(move(8, 5));
  EXPECT_EQ(gLog.back(), "dragged 8 p5");
  p.type = EventType::MouseRelease;
  deliver(p);
  EXPECT_FALSE(mouseIsPressed);
  deliver(move(9, 5));
  EXPECT_EQ(gLog.back(), "moved 9 p8");
}

TEST(Input, KeysTypedOnlyWhenPrintableAndHeldSetTracksReleases) {
  freshInput();
  deliver(keyEvent(EventType::KeyDown, "a"));
  deliver(keyEvent(EventType::KeyDown, "UP"));
  EXPECT_TRUE(keyIsPressed);
  deliver(keyEvent(EventType::KeyUp, "a"));
  EXPECT_TRUE(keyIsPressed);  // UP is still held
  deliver(keyEvent(EventType::KeyUp, "UP"));
  EXPECT_FALSE(keyIsPressed);
  std::vector<std::string> expect = {"pressed 97 65", "typed 97", "pressed 65535 38", "released 97 held=1",
                                     "released 65535 held=0"};
  EXPECT_EQ(gLog, expect);
}

TEST(Input, EscapeRequestsExitAfterKeyPressed) {
  freshInput();
  deliver(keyEvent(EventType::KeyDown, "ESC"));
  EXPECT_TRUE(ctx().exitRequested);
  EXPECT_EQ(gLog.front(), "pressed 27 27");
  // A handler that changes key keeps the sketch running (Processing's escape hatch).
  freshInput();
  ctx().callbacks.keyPressed = [] { key = 0; };
  deliver(keyEvent(EventType::KeyDown, "ESC"));
  EXPECT_FALSE(ctx().exitRequested);
}

TEST(Options, ParsesTheDocumentedFlags) {
  const char* argv[] = {"s", "--headless", "--frames", "5", "--mouse", "10,-3", "--out=x.png", "--events", "e.txt", "--stats"};
  Options o;
  std::string err;
  ASSERT_TRUE(parseOptions(10, argv, o, err)) << err;
  EXPECT_TRUE(o.headless);
  EXPECT_EQ(o.frames, 5);
  EXPECT_EQ(o.mouseX, 10);
  EXPECT_EQ(o.mouseY, -3);
  EXPECT_EQ(o.out, "x.png");
  EXPECT_EQ(o.events, "e.txt");
  EXPECT_TRUE(o.stats);
}

TEST(Options, ErrorsNameTheFlag) {
  Options o;
  std::string err;
  const char* a1[] = {"s", "--frames", "zero"};
  EXPECT_FALSE(parseOptions(3, a1, o, err));
  EXPECT_EQ(err.rfind("--frames", 0), 0u) << err;
  const char* a2[] = {"s", "--mouse", "10"};
  EXPECT_FALSE(parseOptions(3, a2, o, err));
  EXPECT_EQ(err.rfind("--mouse", 0), 0u) << err;
  const char* a3[] = {"s", "--bogus"};
  EXPECT_FALSE(parseOptions(2, a3, o, err));
  EXPECT_NE(err.find("--bogus"), std::string::npos);
  const char* a4[] = {"s", "--out"};
  EXPECT_FALSE(parseOptions(2, a4, o, err));
  const char* a5[] = {"s", "--frames", "0"};
  EXPECT_FALSE(parseOptions(3, a5, o, err));
  const char* a6[] = {"s", "--backend", "egl"};
  ASSERT_TRUE(parseOptions(3, a6, o, err)) << err;
  EXPECT_EQ(o.backend, "egl");
  const char* a7[] = {"s", "--backend=gl"};
  EXPECT_FALSE(parseOptions(2, a7, o, err));
  EXPECT_EQ(err.rfind("--backend", 0), 0u) << err;
}
