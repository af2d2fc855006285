// message.h - Processing-style warnings, printed once per cause.
//
// A sketch that passes a bad value every frame must not flood the terminal: each distinct
// cause (a short key such as "sphereDetail:negative") is printed the first time only.
// Tests read the counters to prove a message appeared exactly once.
#pragma once
#include <string>

namespace p3d {

// Prints "<text>" to stderr the first time `cause` is seen. Returns true if it printed.
bool warnOnce(const std::string& cause, const std::string& text);

// Prints a notice unconditionally (runtime information such as "writing out.png").
void notice(const std::string& text);

// How many times warnOnce() was called with this cause (printed or not), for tests.
int warnCount(const std::string& cause);
void resetWarnings();

}  // namespace p3d
