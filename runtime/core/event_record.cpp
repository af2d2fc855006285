#include "event_record.h"

#include <cerrno>
#include <cstring>

#include "../include/processing.h"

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
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) {
    error = "--record: cannot write " + path + " (" + std::strerror(errno) + ")";
    return false;
  }
  path_ = path;
  std::fputs("# recorded with --record: replay with --headless --events FILE\n", file_);
  std::fflush(file_);
  return true;
}

void EventRecorder::write(long frame, const InputEvent& e) {
  if (!file_ || e.type == EventType::Save) return;
  std::string text = format(e, ::mouseX, ::mouseY);
  // Every line of the text gets the frame number (a press may come with its mouse line).
  size_t start = 0;
  while (start <= text.size()) {
    size_t nl = text.find('\n', start);
    std::string line = text.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    if (line.rfind("#", 0) == 0) std::fprintf(file_, "%s\n", line.c_str());
    else std::fprintf(file_, "%ld %s\n", frame, line.c_str());
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  std::fflush(file_);
}

void EventRecorder::close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
}

}  // namespace p3d
