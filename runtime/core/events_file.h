// events_file.h - the scripted input timeline of --events FILE.
//
// One event per line, '#' starts a comment, blank lines are ignored:
//   F mouse X Y          move (a drag while a button is held)
//   F press [BUTTON]     BUTTON = LEFT (default), RIGHT or CENTER, at the current mouse
//   F release [BUTTON]
//   F key C              press and release (C: a character or UP DOWN LEFT RIGHT ENTER ESC
//   F keydown C          TAB BACKSPACE DELETE SPACE SHIFT CONTROL ALT)
//   F keyup C
//   F save PATH          writes the picture after that frame's draw() (PATH: the frame
//                        number replaces the span from the first to the last '#', as
//                        Processing's insertFrame; a lone '#' stays)
// The file is UTF-8 (a byte-order mark, a NUL byte or other bytes are refused, naming the
// line and column); C may be any character of the Basic Multilingual Plane ('1 key é':
// key = U+00E9, keyCode 0, java.awt's VK_UNDEFINED, since its key depends on the layout).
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
// A sign and digits only (what parseWholeNumber takes, whatever its size): a number past
// the range of long is then reported as out of range, not as "not a number".
bool looksLikeWholeNumber(const std::string& s);

constexpr long kMaxEventFrame = 100000000;  // 1e8 frames: about 19 days at 60 fps

// Parses the text of an events file. On error returns false and sets `error` to
// "<name>:<line>: <what is wrong>".
bool parseEvents(const std::string& text, const std::string& name,
                 std::vector<ScheduledEvent>& out, std::string& error);
bool loadEvents(const std::string& path, std::vector<ScheduledEvent>& out, std::string& error);

}  // namespace p3d
