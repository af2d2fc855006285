// events_file.h - the scripted input timeline of --events FILE.
//
// One event per line, '#' starts a comment, blank lines are ignored:
//   F mouse X Y          move (a drag while a button is held)
//   F press [BUTTON]     BUTTON = LEFT (default), RIGHT or CENTER, at the current mouse
//   F release [BUTTON]
//   F key C              press and release (C: a character or UP DOWN LEFT RIGHT ENTER ESC
//   F keydown C          TAB BACKSPACE DELETE SPACE SHIFT CONTROL ALT)
//   F keyup C
//   F save PATH          writes the picture after that frame's draw()
// An event at frame F is delivered before the draw() in which frameCount == F (F = 0 and
// F = 1 both arrive before the first draw()). Frames must not decrease.
#pragma once
#include <string>
#include <vector>

#include "input.h"

namespace p3d {

struct ScheduledEvent {
  long frame = 0;
  InputEvent event;
  int line = 0;
};

// A whole decimal number, the entire string (no spaces, no trailing text); false otherwise.
bool parseWholeNumber(const std::string& s, long& v);

constexpr long kMaxEventFrame = 100000000;  // 1e8 frames: about 19 days at 60 fps

// Parses the text of an events file. On error returns false and sets `error` to
// "<name>:<line>: <what is wrong>".
bool parseEvents(const std::string& text, const std::string& name,
                 std::vector<ScheduledEvent>& out, std::string& error);
bool loadEvents(const std::string& path, std::vector<ScheduledEvent>& out, std::string& error);

}  // namespace p3d
