// input.h - mouse and key events, delivered between frames exactly as Processing does.
//
// Backends (the GLFW window, the events-file replay) push InputEvents into a queue; the
// runner delivers the queue before each draw() (Processing: after the previous draw(), in
// PApplet.dequeueEvents). Delivery updates mouseX/key/... and calls the sketch's handlers.
#pragma once
#include <string>
#include <vector>

namespace p3d {

enum class EventType { MouseMove, MousePress, MouseRelease, KeyDown, KeyUp, Save, MouseWheel };

struct InputEvent {
  EventType type = EventType::MouseMove;
  int x = 0, y = 0;       // mouse position in sketch pixels (mouse events)
  int button = 0;         // LEFT / RIGHT / CENTER (press, release)
  int key = 0;            // character, or CODED
  int keyCode = 0;        // java.awt key code
  int wheel = 0;          // MouseWheel: notches, > 0 towards the user (MouseEvent.getCount())
  std::string path;       // Save
};

// Processing's (key, keyCode) for a name used in events files and tests: "a", "A", "UP",
// "ESC", "SPACE", ..., or one UTF-8 character U+00A0..U+FFFD ("é": key 0xE9, keyCode 0).
// Returns false for an unknown name.
bool keyFromName(const std::string& name, int& key, int& keyCode);

// The name of the handler deliver() is calling ("keyPressed", "mouseDragged", ...) or called
// last: an exception thrown from it is reported with this name (runtime/main/guard.h).
const char* handlerBeingCalled();

// Mouse button from "LEFT" / "RIGHT" / "CENTER" (empty = LEFT).
bool buttonFromName(const std::string& name, int& button);

// Delivers one event: updates the input globals and calls the handlers (Context callbacks).
// Save events are not handled here (the runner writes the file after draw()).
void deliver(const InputEvent& e);

// Called by the runner around draw(): pmouse = the mouse the previous draw() saw.
void beforeDraw();
void afterDraw();

// --mouse X,Y: the mouse rests at (x, y) from the start, with no jump (pmouse = mouse).
void setInitialMouse(int x, int y);

// Forget all held keys (focus lost) and reset the input globals (tests).
void resetInput();

}  // namespace p3d
