// platform_glfw.cpp - window backend (GLFW 3.3).
//
// Implemented features
//  [X] GL 3.3 core context in a window titled with the sketch name
//  [X] mouse move/drag/press/release in sketch pixels (window resizes and high-DPI scaling
//      are undone through window_map.h, so mouseX/mouseY stay in size() units; the picture
//      is letterboxed the same way); moves that GLFW 3.3 on X11
//      loses (onto the top-left pixel, and back from it) are recovered; buttons other
//      than left/right/middle report mouseButton 0
//  [X] keys as Processing reports them: key = character or CODED, keyCode = java.awt code;
//      auto-repeat dropped; the character comes from GLFW's char callback (shift, layout)
//  [X] the close button ends the sketch
//  [X] not resizable by the user, as Processing's default window (a window manager or
//      `xdotool windowsize` can still resize it: mouse and picture follow)
//  [X] pacing: the runner keeps frameRate() deadlines (swap interval 0, no vsync wait)
#include <GLFW/glfw3.h>

#include <cstdlib>

#include "../include/processing.h"
#include "platform.h"
#include "window_map.h"

namespace p3d {

namespace {

// GLFW key -> (key, keyCode) for keys that are not plain characters.
bool namedKey(int k, int& key, int& code) {
  switch (k) {
    case GLFW_KEY_UP: key = CODED; code = UP; return true;
    case GLFW_KEY_DOWN: key = CODED; code = DOWN; return true;
    case GLFW_KEY_LEFT: key = CODED; code = LEFT; return true;
    case GLFW_KEY_RIGHT: key = CODED; code = RIGHT; return true;
    case GLFW_KEY_LEFT_SHIFT: case GLFW_KEY_RIGHT_SHIFT: key = CODED; code = SHIFT; return true;
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: key = CODED; code = CONTROL; return true;
    case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT: key = CODED; code = ALT; return true;
    case GLFW_KEY_ENTER: case GLFW_KEY_KP_ENTER: key = ENTER; code = ENTER; return true;
    case GLFW_KEY_ESCAPE: key = ESC; code = ESC; return true;
    case GLFW_KEY_TAB: key = TAB; code = TAB; return true;
    case GLFW_KEY_BACKSPACE: key = BACKSPACE; code = BACKSPACE; return true;
    case GLFW_KEY_DELETE: key = DELETE; code = DELETE; return true;
    default: return false;
  }
}

class GlfwPlatform final : public Platform {
 public:
  ~GlfwPlatform() override {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
  }
  std::string name() const override { return "window (GLFW)"; }

  bool open(int w, int h, const std::string& title, std::string& error) override {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // we multisample in our own framebuffer
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);  // Processing: surface.setResizable(false)
    window_ = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
    if (!window_) {
      error = "GLFW could not open a " + std::to_string(w) + "x" + std::to_string(h) +
              " window with an OpenGL 3.3 core context";
      return false;
    }
    sketchW_ = w;
    sketchH_ = h;
    glfwMakeContextCurrent(window_);
    glfwSwapInterval(0);
    glfwSetWindowUserPointer(window_, this);
    glfwSetCursorPosCallback(window_, [](GLFWwindow* win, double x, double y) {
      GlfwPlatform* p = self(win);
      p->glfwX_ = x;
      p->glfwY_ = y;
      p->glfwMoves_++;
      p->pushMouse(EventType::MouseMove, x, y, 0);
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* win, int button, int action, int) {
      // Buttons other than these three report mouseButton 0, as PSurfaceJOGL does.
      int b = button == GLFW_MOUSE_BUTTON_LEFT     ? LEFT
              : button == GLFW_MOUSE_BUTTON_RIGHT  ? RIGHT
              : button == GLFW_MOUSE_BUTTON_MIDDLE ? CENTER
                                                   : 0;
      double x, y;
      glfwGetCursorPos(win, &x, &y);
      if (action == GLFW_PRESS) self(win)->reportIfSwallowed(x, y);  // a click where a move got lost
      self(win)->pushMouse(action == GLFW_PRESS ? EventType::MousePress : EventType::MouseRelease, x, y, b);
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* win, double, double dy) { self(win)->onScroll(dy); });
    glfwSetKeyCallback(window_, [](GLFWwindow* win, int k, int, int action, int) {
      self(win)->onKey(k, action);
    });
    glfwSetCharCallback(window_, [](GLFWwindow* win, unsigned int cp) { self(win)->onChar(cp); });
    // Sizes are kept from GLFW's callbacks (each glfwGet*Size is an X round trip); they
    // arrive in order with the pointer events, so a move after a resize maps with the new size.
    glfwGetWindowSize(window_, &winW_, &winH_);
    glfwGetFramebufferSize(window_, &fbW_, &fbH_);
    glfwSetWindowSizeCallback(window_, [](GLFWwindow* win, int w, int h) {
      self(win)->winW_ = w;
      self(win)->winH_ = h;
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* win, int w, int h) {
      self(win)->fbW_ = w;
      self(win)->fbH_ = h;
    });
    return true;
  }

  GetProcAddress procAddress() const override { return &glfwGetProcAddress; }
  bool isWindow() const override { return true; }

  void poll(std::vector<InputEvent>& out) override {
    glfwPollEvents();
    if (glfwMoves_ > 0) {
      // Is the pointer resting where GLFW swallowed its move? glfwGetCursorPos asks the X
      // server; the events that the server sent before answering are read before deciding.
      double x, y;
      glfwGetCursorPos(window_, &x, &y);
      long moves = glfwMoves_;
      glfwPollEvents();
      if (glfwMoves_ == moves) reportIfSwallowed(x, y);  // else: moving, look next frame
    }
    out.insert(out.end(), pending_.begin(), pending_.end());
    pending_.clear();
    awaitingChar_ = -1;  // an index into pending_: never valid across polls
  }
  bool closeRequested() const override { return glfwWindowShouldClose(window_); }
  void framebufferSize(int& w, int& h) const override {
    w = fbW_;
    h = fbH_;
  }
  void swap() override { glfwSwapBuffers(window_); }
  void setTitle(const std::string& title) override { glfwSetWindowTitle(window_, title.c_str()); }

 private:
  static GlfwPlatform* self(GLFWwindow* w) { return static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w)); }

  // GLFW 3.3's X11 backend drops a pointer motion that lands on the position of its last
  // cursor warp, which is (0,0) in a window that never warped: the move onto the top-left
  // pixel never arrives. Its callback also drops a motion back to the position it reported
  // last, so after that lost (0,0) the move back is lost too. A pointer found resting on such
  // a position (inside the window) that the sketch has not been told about is reported here.
  void reportIfSwallowed(double x, double y) {
    bool swallowed = (x == 0 && y == 0) || (x == glfwX_ && y == glfwY_);
    if (!swallowed || (x == lastX_ && y == lastY_) || !glfwGetWindowAttrib(window_, GLFW_HOVERED)) return;
    pushMouse(EventType::MouseMove, x, y, 0);
  }

  void pushMouse(EventType type, double x, double y, int button) {
    if (type == EventType::MouseMove) {
      lastX_ = x;
      lastY_ = y;
    }
    // Cursor positions are in screen coordinates of the window; map them to sketch pixels
    // so that a resized or high-DPI window still reports size() units.
    InputEvent e;
    e.type = type;
    windowToSketch(x, y, winW_, winH_, fbW_, fbH_, sketchW_, sketchH_, e.x, e.y);
    e.button = button;
    pending_.push_back(e);
  }

  // mouseWheel(): GLFW's offset is +1 a notch away from the user; Processing's getCount() is
  // +1 towards the user. Touchpads send fractions: they add up to whole notches.
  void onScroll(double dy) {
    wheelRest_ -= dy;
    const int notches = int(wheelRest_);  // towards zero
    if (notches == 0) return;
    wheelRest_ -= notches;
    InputEvent e;
    e.type = EventType::MouseWheel;
    e.wheel = notches;
    pending_.push_back(e);
  }
  double wheelRest_ = 0;

  void onKey(int k, int action) {
    // A character belongs only to the key press just before it (GLFW sends both for one
    // native event); a press that brings none (ctrl+A) must not hand a later one its slot.
    awaitingChar_ = -1;
    if (action == GLFW_REPEAT) return;  // Processing drops auto-repeat
    InputEvent e;
    e.type = action == GLFW_PRESS ? EventType::KeyDown : EventType::KeyUp;
    if (!namedKey(k, e.key, e.keyCode)) {
      if (k < 32 || k > 126) {  // keys without a java.awt meaning here (F1, keypad...)
        if (k == GLFW_KEY_UNKNOWN) return;
        e.key = CODED;
        e.keyCode = k;
      } else {
        // A printable key: keyCode is the VK code (upper-case ASCII for letters and digits);
        // the character itself arrives in onChar() right after this, within the same poll.
        e.keyCode = k;
        e.key = (k >= 'A' && k <= 'Z') ? k - 'A' + 'a' : k;
        if (action == GLFW_PRESS) awaitingChar_ = int(pending_.size());
      }
    }
    if (action == GLFW_PRESS) heldChar_[k & 511] = e.key;
    else if (k >= 32 && k <= 126) e.key = heldChar_[k & 511];  // release reports the same char
    pending_.push_back(e);
  }

  void onChar(unsigned int cp) {
    if (awaitingChar_ >= 0 && awaitingChar_ < int(pending_.size()) && cp < 0xFFFF) {
      InputEvent& e = pending_[size_t(awaitingChar_)];
      e.key = int(cp);
      heldChar_[e.keyCode & 511] = int(cp);
    }
    awaitingChar_ = -1;
  }

  GLFWwindow* window_ = nullptr;
  int sketchW_ = 0, sketchH_ = 0;
  int winW_ = 0, winH_ = 0, fbW_ = 0, fbH_ = 0;  // window (screen units), framebuffer (pixels)
  std::vector<InputEvent> pending_;
  int awaitingChar_ = -1;
  int heldChar_[512] = {};
  double glfwX_ = 0, glfwY_ = 0;  // the cursor position GLFW reported last
  long glfwMoves_ = 0;            // how many it reported
  double lastX_ = 0, lastY_ = 0;  // the cursor position of the last move we queued
};

}  // namespace

std::unique_ptr<Platform> createWindowPlatform(std::string& why) {
  const char* x11 = std::getenv("DISPLAY");
  const char* wl = std::getenv("WAYLAND_DISPLAY");
  if ((!x11 || !*x11) && (!wl || !*wl)) {
    why = "no display (DISPLAY is not set)";
    return nullptr;
  }
  if (!glfwInit()) {
    const char* desc = nullptr;
    glfwGetError(&desc);
    why = std::string("GLFW cannot use the display") + (desc ? std::string(": ") + desc : "");
    return nullptr;
  }
  return std::make_unique<GlfwPlatform>();
}

}  // namespace p3d
