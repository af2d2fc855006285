#include "events_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "../include/processing.h"
#include "input_file.h"
#include "utf8.h"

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

bool looksLikeWholeNumber(const std::string& s) {
  size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); i++)
    if (s[i] < '0' || s[i] > '9') return false;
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
    // An events file is UTF-8 text: say exactly where it is not (an editor's byte-order
    // mark, a NUL byte, another encoding) rather than fail on a word that looks fine.
    if (lineNo == 1 && raw.compare(0, 3, "\xEF\xBB\xBF") == 0)
      return fail("the file starts with a UTF-8 byte-order mark (bytes EF BB BF); save it as UTF-8 without one");
    if (size_t nul = raw.find('\0'); nul != std::string::npos)
      return fail("a NUL byte at column " + std::to_string(nul + 1) + " (an events file is UTF-8 text)");
    if (size_t bad = firstInvalidUtf8(raw); bad != std::string::npos) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(raw[bad]));
      return fail(std::string("not UTF-8: byte ") + hex + " at column " + std::to_string(bad + 1) +
                  " (an events file is UTF-8 text)");
    }
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();  // a CRLF file
    if (size_t hash = raw.find('#'); hash != std::string::npos) {
      // '#' inside a save path (frame pattern) is kept: only a '#' that starts a word comments.
      if (hash == 0 || raw[hash - 1] == ' ' || raw[hash - 1] == '\t') raw.resize(hash);
    }
    std::istringstream words(raw);
    std::vector<std::string> w;
    for (std::string t; words >> t;) w.push_back(t);
    if (w.empty()) continue;
    long frame = 0;
    const bool number = parseWholeNumber(w[0], frame);
    if (!number && !looksLikeWholeNumber(w[0]))
      return fail("expected a frame number (0 or more) first, got '" + w[0] + "'");
    if (!number || frame < 0 || frame > kMaxEventFrame)  // (!number: past the range of long)
      return fail("frame " + w[0] + " is out of range: frames are 0 to " + std::to_string(kMaxEventFrame));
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
      const bool numbers = parseWholeNumber(w[2], x) && parseWholeNumber(w[3], y);
      if (!numbers && !(looksLikeWholeNumber(w[2]) && looksLikeWholeNumber(w[3])))
        return fail("mouse position must be two integers, got '" + w[2] + " " + w[3] + "'");
      if (!numbers || !inRange(x) || !inRange(y))
        return fail("mouse position '" + w[2] + " " + w[3] + "' is out of range: -1000000 to 1000000");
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
      if (!keyFromName(w[2], e.key, e.keyCode)) {
        uint32_t cp = 0;
        if (utf8Sequence(w[2], 0, cp) == int(w[2].size()) && cp > 0xFFFF)
          return fail("key '" + w[2] + "' is outside the Basic Multilingual Plane: Processing's key is one "
                      "UTF-16 unit (U+0021..U+FFFD)");
        return fail("unknown key '" + w[2] + "' (a character, or UP DOWN LEFT RIGHT ENTER ESC TAB "
                    "BACKSPACE DELETE SPACE SHIFT CONTROL ALT)");
      }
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
  // A regular file, or a pipe (--events <(generator)): read whole, then parsed. 256 MB is
  // some ten million events; more is not an events file (yes | ... would never end).
  std::string text, why;
  if (!readInputFile(path, /*allowPipe=*/true, size_t(256) << 20, text, why)) {
    error = path + ": cannot read the events file: " + why;
    return false;
  }
  return parseEvents(text, path, out, error);
}

}  // namespace p3d
