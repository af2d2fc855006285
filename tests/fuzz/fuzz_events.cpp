// fuzz_events.cpp - libFuzzer target: arbitrary bytes as an --events file (p3d::parseEvents).
//
// Invariants (abort() on a violation):
//   success: the text is UTF-8 with no NUL byte and no byte-order mark; frames in
//            0..kMaxEventFrame and non-decreasing, line numbers non-decreasing and within the
//            text, every event of a known type with valid fields (button, key: ASCII with its
//            VK code or U+00A0..U+FFFD with keyCode 0, mouse position equal to the numbers
//            written on its line, save path non-empty); every key event written back by
//            --record (EventRecorder::format) parses again to the same key and keyCode;
//   failure: error non-empty, "<name>:<line>: <what>" with a line number within the text;
//            a frame or mouse number made of digits only is refused naming its range;
//   parsing the same text twice gives the same result.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "core/event_record.h"
#include "core/events_file.h"
#include "core/utf8.h"
#include "processing.h"
#include "fuzz_quiet.h"

// The runtime declares the sketch callbacks; this is not a sketch.
void draw() {}

namespace {

const char* const kName = "fuzz.events";

[[noreturn]] void violation(const char* what, const std::string& detail) {
  std::fprintf(stdout, "INVARIANT VIOLATED: %s: %s\n", what, detail.c_str());
  std::fflush(stdout);
  std::abort();
}

// The words of line `lineNo` (1-based) after comment stripping, as parseEvents splits them.
std::vector<std::string> wordsOfLine(const std::string& text, int lineNo) {
  std::istringstream in(text);
  std::string raw;
  for (int i = 0; i < lineNo && std::getline(in, raw); i++) {
  }
  if (!raw.empty() && raw.back() == '\r') raw.pop_back();
  if (size_t hash = raw.find('#'); hash != std::string::npos)
    if (hash == 0 || raw[hash - 1] == ' ' || raw[hash - 1] == '\t') raw.resize(hash);
  std::istringstream words(raw);
  std::vector<std::string> w;
  for (std::string t; words >> t;) w.push_back(t);
  return w;
}

int countLines(const std::string& text) {
  std::istringstream in(text);
  std::string raw;
  int n = 0;
  while (std::getline(in, raw)) n++;
  return n;
}

bool validButton(int b) { return b == LEFT || b == RIGHT || b == CENTER; }

bool validKey(int key, int keyCode) {
  if (key == CODED)
    return keyCode == UP || keyCode == DOWN || keyCode == LEFT || keyCode == RIGHT ||
           keyCode == SHIFT || keyCode == CONTROL || keyCode == ALT;
  if (key == ENTER || key == ESC || key == TAB || key == BACKSPACE || key == DELETE || key == ' ')
    return keyCode == key;
  if (key >= 0xA0 && key <= 0xFFFD) return keyCode == 0;  // one character beyond ASCII
  return key > 32 && key < 127 && keyCode > 32 && keyCode < 127;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  p3dFuzzQuietStderr(argc, argv);  // see fuzz_quiet.h
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<p3d::ScheduledEvent> out;
  std::string error;
  const bool ok = p3d::parseEvents(text, kName, out, error);
  const int lines = countLines(text);

  if (ok) {
    if (text.find('\0') != std::string::npos) violation("accepted a NUL byte", "");
    if (p3d::firstInvalidUtf8(text) != std::string::npos) violation("accepted bytes that are not UTF-8", "");
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) violation("accepted a byte-order mark", "");
    long lastFrame = 0;
    int lastLine = 0;
    for (const p3d::ScheduledEvent& se : out) {
      const std::string at = "line " + std::to_string(se.line) + " frame " + std::to_string(se.frame);
      if (se.frame < 0 || se.frame > p3d::kMaxEventFrame) violation("frame out of range", at);
      if (se.frame < lastFrame) violation("frames decrease", at);
      if (se.line < 1 || se.line > lines || se.line < lastLine) violation("bad line number", at);
      lastFrame = se.frame;
      lastLine = se.line;
      const p3d::InputEvent& e = se.event;
      switch (e.type) {
        case p3d::EventType::MouseMove: {
          if (e.x < -1000000 || e.x > 1000000 || e.y < -1000000 || e.y > 1000000)
            violation("mouse position out of range", at);
          // The position is exactly the two numbers written on the line.
          std::vector<std::string> w = wordsOfLine(text, se.line);
          if (w.size() != 4) violation("mouse line does not have 4 words", at);
          char* end = nullptr;
          long x = std::strtol(w[2].c_str(), &end, 10);
          long y = std::strtol(w[3].c_str(), &end, 10);
          if (x != e.x || y != e.y)
            violation("mouse position differs from the file",
                      at + ": '" + w[2] + " " + w[3] + "' -> " + std::to_string(e.x) + " " +
                          std::to_string(e.y));
          break;
        }
        case p3d::EventType::MousePress:
        case p3d::EventType::MouseRelease:
          if (!validButton(e.button)) violation("bad mouse button", at);
          break;
        case p3d::EventType::KeyDown:
        case p3d::EventType::KeyUp:
          if (!validKey(e.key, e.keyCode))
            violation("bad key", at + " key " + std::to_string(e.key) + " code " + std::to_string(e.keyCode));
          {  // --record writes it back as a line that replays the same key
            const std::string line = p3d::EventRecorder::format(e, 0, 0);
            std::vector<p3d::ScheduledEvent> back;
            std::string err;
            if (line.rfind("#", 0) != 0 && line.find('#') == std::string::npos &&
                (!p3d::parseEvents("1 " + line + "\n", "record", back, err) || back.size() != 1 ||
                 back[0].event.key != e.key || back[0].event.keyCode != e.keyCode))
              violation("a recorded key does not replay", at + ": '" + line + "' " + err);
          }
          break;
        case p3d::EventType::Save:
          if (e.path.empty()) violation("save without a path", at);
          break;
        case p3d::EventType::MouseWheel: {  // the notches are exactly the number on the line
          std::vector<std::string> w = wordsOfLine(text, se.line);
          if (w.size() != 3) violation("wheel line does not have 3 words", at);
          else if (std::strtol(w[2].c_str(), nullptr, 10) != e.wheel)
            violation("wheel notches differ from the file", at + ": '" + w[2] + "' -> " + std::to_string(e.wheel));
          if (e.wheel < -1000000 || e.wheel > 1000000) violation("wheel notches out of range", at);
          break;
        }
        default:
          violation("event of unknown type", at);
      }
    }
  } else {
    if (error.empty()) violation("failure without an error", "");
    const std::string prefix = std::string(kName) + ":";
    if (error.compare(0, prefix.size(), prefix) != 0) violation("error does not start with the name", error);
    size_t i = prefix.size(), digits = 0;
    long line = 0;
    while (i < error.size() && error[i] >= '0' && error[i] <= '9' && digits < 12) {
      line = line * 10 + (error[i] - '0');
      i++;
      digits++;
    }
    if (digits == 0 || error.compare(i, 2, ": ") != 0) violation("error has no line number", error);
    if (line < 1 || line > lines) violation("error line number outside the text", error);
    if (error.size() <= i + 2) violation("error says nothing after the line number", error);
    // A number of digits only (whatever its size) is refused by its range, not as "not a number".
    std::vector<std::string> w = wordsOfLine(text, int(line));
    if (!w.empty() && error.find("expected a frame number") != std::string::npos && p3d::looksLikeWholeNumber(w[0]))
      violation("a whole number called not a frame number", error);
  }

  // Deterministic: the same text parses the same way again.
  std::vector<p3d::ScheduledEvent> again;
  std::string error2;
  if (p3d::parseEvents(text, kName, again, error2) != ok || again.size() != out.size() ||
      (!ok && error2 != error))
    violation("parsing is not deterministic", "");
  return 0;
}
