#include "event_record.h"

#include <cerrno>
#include <cstring>

#include "../include/processing.h"
#include "output_file.h"
#include "utf8.h"

namespace p3d {

namespace {

const char* buttonName(int b) { return b == RIGHT ? "RIGHT" : b == CENTER ? "CENTER" : "LEFT"; }

// The name keyFromName() turns back into (key, keyCode), or "" when there is none.
std::string keyName(int k, int code) {
  static const struct { int key, code; const char* name; } named[] = {
      {CODED, UP, "UP"},     {CODED, DOWN, "DOWN"},       {CODED, LEFT, "LEFT"},
      {CODED, RIGHT, "RIGHT"}, {CODED, SHIFT, "SHIFT"},   {CODED, CONTROL, "CONTROL"},
      {CODED, ALT, "ALT"},   {ENTER, ENTER, "ENTER"},     {ESC, ESC, "ESC"},
      {TAB, TAB, "TAB"},     {BACKSPACE, BACKSPACE, "BACKSPACE"}, {DELETE, DELETE, "DELETE"},
      {' ', ' ', "SPACE"},
  };
  for (const auto& n : named)
    if (n.key == k && n.code == code) return n.name;
  // A character: keyFromName gives it the keyCode of its upper-case ASCII value; '#' would
  // start a comment.
  if (k > 32 && k < 127 && k != '#') return std::string(1, char(k));
  // Beyond ASCII: the character itself, in UTF-8 (keyFromName gives it keyCode 0).
  if (k >= 0xA0 && k <= 0xFFFD && !(k >= 0xD800 && k <= 0xDFFF)) return encodeUtf8(uint32_t(k));
  return "";
}

}  // namespace

std::string EventRecorder::format(const InputEvent& e, int mx, int my) {
  switch (e.type) {
    case EventType::MouseMove:
      return "mouse " + std::to_string(e.x) + " " + std::to_string(e.y);
    case EventType::MousePress: {
      std::string s;
      if (e.x != mx || e.y != my)  // a replayed press happens at the mouse: put it there
        s = "mouse " + std::to_string(e.x) + " " + std::to_string(e.y) + "  # the press's position\n";
      return s + "press " + buttonName(e.button);
    }
    case EventType::MouseRelease:
      return std::string("release ") + buttonName(e.button);
    case EventType::KeyDown:
    case EventType::KeyUp: {
      const char* what = e.type == EventType::KeyDown ? "keydown " : "keyup ";
      std::string name = keyName(e.key, e.keyCode);
      int k = 0, code = 0;
      if (name.empty() || !keyFromName(name, k, code))
        return std::string("# ") + what + "key=" + std::to_string(e.key) + " keyCode=" +
               std::to_string(e.keyCode) + " (no events-file name; not replayed)";
      std::string line = what + name;
      if (k != e.key || code != e.keyCode)
        line += "  # keyCode " + std::to_string(e.keyCode) + " in the window, " + std::to_string(code) + " replayed";
      return line;
    }
    case EventType::MouseWheel:
      return "wheel " + std::to_string(e.wheel);
    case EventType::Save:
      return "";
  }
  return "";
}

bool EventRecorder::open(const std::string& path, std::string& error) {
  close();
  std::string why;
  file_ = openOutputStream(path, why);
  if (!file_) {
    error = "--record: cannot write " + path + ": " + why;
    return false;
  }
  path_ = path;
  return put("# recorded with --record: replay with --headless --events FILE\n", error);
}

bool EventRecorder::put(const std::string& text, std::string& error) {
  std::string why;
  if (writeChecked(file_, text, why)) return true;
  error = "--record: cannot write " + path_ + ": " + why;
  return false;
}

bool EventRecorder::write(long frame, const InputEvent& e, std::string& error) {
  if (!file_ || e.type == EventType::Save) return true;
  std::string text = format(e, ::mouseX, ::mouseY), lines;
  // Every line of the text gets the frame number (a press may come with its mouse line).
  size_t start = 0;
  while (start <= text.size()) {
    size_t nl = text.find('\n', start);
    std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    lines += (line.rfind("#", 0) == 0 ? line : std::to_string(frame) + " " + line) + "\n";
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return put(lines, error);
}

bool EventRecorder::close(std::string& error) {
  if (!file_) return true;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) error = "--record: cannot write " + path_ + ": " + std::strerror(errno);
  return ok;
}

void EventRecorder::close() {
  std::string ignored;
  close(ignored);
}

}  // namespace p3d
