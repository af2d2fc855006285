#include "input.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <utility>

#include "../include/processing.h"
#include "context.h"
#include "utf8.h"

// The sketch-facing input globals (processing.h).
int mouseX = 0, mouseY = 0, pmouseX = 0, pmouseY = 0, mouseButton = 0;
bool mousePressed = false;
bool& mouseIsPressed = mousePressed;
int key = 0, keyCode = 0;
bool keyPressed = false;
bool& keyIsPressed = keyPressed;

namespace p3d {

namespace {
struct InputMemory {
  int emouseX = 0, emouseY = 0;  // position of the last MOVE/DRAG event (pmouse in handlers)
  bool draggedSincePress = false;  // no mouseClicked() after a drag
  int dmouseX = 0, dmouseY = 0;  // what the last draw() saw
  bool firstMouse = true;
  std::vector<std::pair<int, int>> held;  // (keyCode, key) pairs currently down
};
InputMemory mem;

const char* gHandler = "";  // the handler deliver() calls (or called last), for guard messages

void call(Callback cb, const char* name) {
  gHandler = name;
  if (cb) cb();
}
}  // namespace

bool keyFromName(const std::string& name, int& k, int& code) {
  static const std::map<std::string, std::pair<int, int>> named = {
      {"UP", {CODED, UP}},           {"DOWN", {CODED, DOWN}},
      {"LEFT", {CODED, LEFT}},       {"RIGHT", {CODED, RIGHT}},
      {"SHIFT", {CODED, SHIFT}},     {"CONTROL", {CODED, CONTROL}},
      {"ALT", {CODED, ALT}},         {"ENTER", {ENTER, ENTER}},
      {"ESC", {ESC, ESC}},           {"TAB", {TAB, TAB}},
      {"BACKSPACE", {BACKSPACE, BACKSPACE}}, {"DELETE", {DELETE, DELETE}},
      {"SPACE", {' ', ' '}},
  };
  auto it = named.find(name);
  if (it != named.end()) {
    k = it->second.first;
    code = it->second.second;
    return true;
  }
  if (name.size() == 1 && name[0] > 32 && name[0] < 127) {
    k = name[0];
    // java.awt.event.KeyEvent VK codes are the upper-case ASCII value for letters and digits.
    code = std::toupper(static_cast<unsigned char>(name[0]));
    return true;
  }
  // Any other one character Processing's `key` (a UTF-16 unit) can hold: U+00A0..U+FFFD
  // (not the C1 controls, not CODED = U+FFFF). Its keyCode is 0, java.awt's VK_UNDEFINED:
  // which key types it depends on the keyboard layout.
  uint32_t cp = 0;
  if (!name.empty() && utf8Sequence(name, 0, cp) == int(name.size()) && cp >= 0xA0 && cp <= 0xFFFD) {
    k = int(cp);
    code = 0;
    return true;
  }
  return false;
}

const char* handlerBeingCalled() { return gHandler; }

bool buttonFromName(const std::string& name, int& button) {
  if (name.empty() || name == "LEFT") button = LEFT;
  else if (name == "RIGHT") button = RIGHT;
  else if (name == "CENTER") button = CENTER;
  else return false;
  return true;
}

void deliver(const InputEvent& e) {
  const Callbacks& cb = ctx().callbacks;
  switch (e.type) {
    case EventType::MouseMove:
    case EventType::MousePress:
    case EventType::MouseRelease: {
      // PApplet.handleMouseEvent: MOVE/DRAG set pmouse from the previous event position.
      // PRESS updates the position too (a click can come without a move); RELEASE does not.
      bool motion = e.type == EventType::MouseMove;
      if (e.type != EventType::MouseRelease) {
        pmouseX = mem.emouseX;
        pmouseY = mem.emouseY;
        mouseX = e.x;
        mouseY = e.y;
      }
      if (e.type == EventType::MousePress) {
        mouseButton = e.button;
        mouseIsPressed = true;
      } else if (e.type == EventType::MouseRelease) {
        mouseButton = e.button;
        mouseIsPressed = false;
      }
      if (mem.firstMouse) {  // the first event sets pmouse = mouse: no jump from (0, 0)
        pmouseX = mouseX;
        pmouseY = mouseY;
        mem.dmouseX = mouseX;
        mem.dmouseY = mouseY;
        mem.firstMouse = false;
      }
      if (e.type == EventType::MousePress) {
        mem.draggedSincePress = false;
        call(cb.mousePressed, "mousePressed");
      } else if (e.type == EventType::MouseRelease) {
        call(cb.mouseReleased, "mouseReleased");
        // A press and release with no drag between them is also a click (after mouseReleased,
        // as in Processing). mouseClicked() is declared weak in processing.h: null if absent.
        if (!mem.draggedSincePress) call(static_cast<Callback>(mouseClicked), "mouseClicked");
      } else {
        if (mouseIsPressed) mem.draggedSincePress = true;
        call(mouseIsPressed ? cb.mouseDragged : cb.mouseMoved, mouseIsPressed ? "mouseDragged" : "mouseMoved");
      }
      if (motion) {
        mem.emouseX = mouseX;
        mem.emouseY = mouseY;
      }
      break;
    }
    case EventType::KeyDown: {
      key = e.key;
      keyCode = e.keyCode;
      mem.held.emplace_back(e.keyCode, e.key);
      keyIsPressed = true;
      call(cb.keyPressed, "keyPressed");
      // Processing sends keyTyped only for printable keys.
      // P3D's typed event carries keyCode 0 (PSurfaceJOGL), so keyCode reads 0 from here on.
      if (key != CODED && key >= 32 && key != DELETE) {
        keyCode = 0;
        call(cb.keyTyped, "keyTyped");
      }
      // ESC quits after keyPressed() returns, unless the handler changed key.
      if (key == ESC) ctx().exitRequested = true;
      break;
    }
    case EventType::KeyUp: {
      key = e.key;
      keyCode = e.keyCode;
      auto& h = mem.held;
      h.erase(std::remove_if(h.begin(), h.end(), [&](auto& p) { return p.first == e.keyCode; }),
              h.end());
      keyIsPressed = !h.empty();
      call(cb.keyReleased, "keyReleased");
      break;
    }
    case EventType::MouseWheel:
      // mouseWheel(MouseEvent) is declared weak in processing.h: null if the sketch has none.
      gHandler = "mouseWheel";
      if (mouseWheel) mouseWheel(MouseEvent(e.wheel, mouseX, mouseY, mouseButton));
      break;
    case EventType::Save:
      break;
  }
}

void beforeDraw() {
  pmouseX = mem.dmouseX;
  pmouseY = mem.dmouseY;
}

void afterDraw() {
  mem.dmouseX = mouseX;
  mem.dmouseY = mouseY;
}

void setInitialMouse(int x, int y) {
  mouseX = pmouseX = mem.emouseX = mem.dmouseX = x;
  mouseY = pmouseY = mem.emouseY = mem.dmouseY = y;
  mem.firstMouse = false;
}

void resetInput() {
  mem = InputMemory{};
  mouseX = mouseY = pmouseX = pmouseY = mouseButton = 0;
  mouseIsPressed = false;
  key = keyCode = 0;
  keyIsPressed = false;
}

}  // namespace p3d
