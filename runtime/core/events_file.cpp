#include "events_file.h"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../include/processing.h"

namespace p3d {

bool parseWholeNumber(const std::string& s, long& v) {
  if (s.empty() || s[0] == ' ' || s[0] == '\t') return false;
  errno = 0;
  char* end = nullptr;
  long x = std::strtol(s.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return false;
  v = x;
  return true;
}

bool parseEvents(const std::string& text, const std::string& name,
                 std::vector<ScheduledEvent>& out, std::string& error) {
  std::istringstream in(text);
  std::string raw;
  int lineNo = 0;
  long lastFrame = 0;
  out.clear();
  auto fail = [&](const std::string& what) {
    error = name + ":" + std::to_string(lineNo) + ": " + what;
    return false;
  };
  while (std::getline(in, raw)) {
    lineNo++;
    if (size_t hash = raw.find('#'); hash != std::string::npos) {
      // '#' inside a save path (frame pattern) is kept: only a '#' that starts a word comments.
      if (hash == 0 || raw[hash - 1] == ' ' || raw[hash - 1] == '\t') raw.resize(hash);
    }
    std::istringstream words(raw);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (w.empty()) continue;
    long frame = 0;
    if (!parseWholeNumber(w[0], frame) || frame < 0)
      return fail("expected a frame number (0 or more) first, got '" + w[0] + "'");
    if (frame > kMaxEventFrame)
      return fail("frame " + w[0] + " is too large (at most " + std::to_string(kMaxEventFrame) + ")");
    if (frame < lastFrame)
      return fail("frame " + std::to_string(frame) + " comes after frame " +
                  std::to_string(lastFrame) + "; events must be in frame order");
    lastFrame = frame;
    if (w.size() < 2) return fail("missing event name after the frame number");
    const std::string& what = w[1];
    ScheduledEvent se;
    se.frame = frame;
    se.line = lineNo;
    InputEvent& e = se.event;
    auto args = [&](size_t lo, size_t hi, const char* usage) {
      size_t n = w.size() - 2;
      if (n < lo || n > hi) return fail(std::string("usage: F ") + usage);
      return true;
    };
    if (what == "mouse") {
      if (!args(2, 2, "mouse X Y")) return false;
      long x, y;
      auto inRange = [](long v) { return v >= -1000000 && v <= 1000000; };  // (labs(LONG_MIN) overflows)
      if (!parseWholeNumber(w[2], x) || !parseWholeNumber(w[3], y) || !inRange(x) || !inRange(y))
        return fail("mouse position must be two integers, got '" + w[2] + " " + w[3] + "'");
      e.type = EventType::MouseMove;
      e.x = int(x);
      e.y = int(y);
      out.push_back(se);
    } else if (what == "press" || what == "release") {
      if (!args(0, 1, "press|release [LEFT|RIGHT|CENTER]")) return false;
      if (!buttonFromName(w.size() > 2 ? w[2] : "", e.button))
        return fail("unknown mouse button '" + w[2] + "' (LEFT, RIGHT or CENTER)");
      e.type = what == "press" ? EventType::MousePress : EventType::MouseRelease;
      out.push_back(se);
    } else if (what == "key" || what == "keydown" || what == "keyup") {
      if (!args(1, 1, "key|keydown|keyup C")) return false;
      if (!keyFromName(w[2], e.key, e.keyCode))
        return fail("unknown key '" + w[2] + "' (a character, or UP DOWN LEFT RIGHT ENTER ESC TAB "
                    "BACKSPACE DELETE SPACE SHIFT CONTROL ALT)");
      e.type = what == "keyup" ? EventType::KeyUp : EventType::KeyDown;
      out.push_back(se);
      if (what == "key") {  // press and release in the same frame
        se.event.type = EventType::KeyUp;
        out.push_back(se);
      }
    } else if (what == "wheel") {
      if (!args(1, 1, "wheel N")) return false;
      long n;
      if (!parseWholeNumber(w[2], n) || n < -1000000 || n > 1000000)
        return fail("wheel needs a whole number of notches (positive: towards the user), got '" + w[2] + "'");
      e.type = EventType::MouseWheel;
      e.wheel = int(n);
      out.push_back(se);
    } else if (what == "save") {
      if (!args(1, 1, "save PATH")) return false;
      e.type = EventType::Save;
      e.path = w[2];
      out.push_back(se);
    } else {
      return fail("unknown event '" + what + "' (mouse, press, release, wheel, key, keydown, keyup, save)");
    }
  }
  return true;
}

bool loadEvents(const std::string& path, std::vector<ScheduledEvent>& out, std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot open the events file";
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parseEvents(ss.str(), path, out, error);
}

}  // namespace p3d
