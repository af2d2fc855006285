// guard.h - every sketch function the runtime calls (setup(), draw() and each input handler)
// runs guarded: an exception ends the sketch with one message in the runtime's style and
// exit 1, never std::terminate ("terminate called after throwing", exit 134).
#pragma once
#include <functional>
#include <string>

#include "../core/input.h"

namespace p3d {

// Calls fn (nothing when null); false after an exception, with the message printed:
// "<sketch>: <what>() threw an exception: <what()>; stopping".
bool guarded(const std::string& sketch, const char* what, void (*fn)());

// Delivers one input event (input.h), guarded the same way; the message names the handler
// that threw (keyPressed, mouseDragged, ...).
bool guardedDeliver(const std::string& sketch, const InputEvent& e);

// main()'s last line of defence: the runtime's own work (reading a frame back, writing a
// picture) that throws, std::bad_alloc most likely, ends with one message and exit 1.
int guardedMain(const std::string& sketch, const std::function<int()>& body);

}  // namespace p3d
