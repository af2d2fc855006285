// event_record.h - --record FILE: the input a window run received, written in the --events
// format (events_file.h) with the frame it arrived in, so `--headless --events FILE` replays
// the same input before the same draw() calls.
//
// Frame numbers: an event delivered before the draw() in which frameCount == F is written
// with F (the runner's tick, which equals frameCount + 1 at that point while looping, and
// counts on during noLoop(), exactly as a replay counts). Save lines are not input and are
// not written. Things the format cannot say are written as '#' comments (the replay then
// differs, and the comment says how):
//   - a press where the mouse is not: a `mouse X Y` line goes before it (replayed presses
//     happen at the mouse; the window's always do, so this is only a safeguard);
//   - a key whose keyCode is not the one `keydown C` gives (shift+1 is '!' with keyCode 49;
//     a replayed '!' has keyCode 33), or a key with no name (F1, '#').
#pragma once
#include <cstdio>
#include <string>

#include "input.h"

namespace p3d {

class EventRecorder {
 public:
  // Opens PATH for writing; false (and `error`) if it cannot.
  bool open(const std::string& path, std::string& error);
  bool isOpen() const { return file_ != nullptr; }
  // One delivered event at frame F (Save events are skipped). Flushed: a test can read the
  // file while the sketch runs, and a killed sketch leaves it complete up to its last frame.
  // Checked: false with `error` ("--record: cannot write PATH: WHY") when it is not written.
  bool write(long frame, const InputEvent& e, std::string& error);
  bool close(std::string& error);  // false when the last bytes could not be written
  void close();
  ~EventRecorder() { close(); }

  // The events-file line(s) for one event, without the frame number ("mouse 3 4",
  // "keydown a"); exposed for the unit tests. `mouseX/Y` = where the mouse is before it.
  static std::string format(const InputEvent& e, int mouseX, int mouseY);

 private:
  bool put(const std::string& text, std::string& error);
  std::FILE* file_ = nullptr;
  std::string path_;
};

}  // namespace p3d
