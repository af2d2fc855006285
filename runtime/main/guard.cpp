// guard.cpp - see guard.h.
#include "guard.h"

#include <exception>
#include <new>

#include "../core/message.h"

namespace p3d {

namespace {

// The message for the exception being handled (call only inside a catch block).
std::string describeCurrentException() {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return " ran out of memory (std::bad_alloc)";
  } catch (const std::exception& e) {
    return std::string(" threw an exception: ") + e.what();
  } catch (...) {
    return " threw an exception";
  }
}

}  // namespace

bool guarded(const std::string& sketch, const char* what, void (*fn)()) {
  if (!fn) return true;
  try {
    fn();
    return true;
  } catch (...) {
    notice(sketch + ": " + what + "()" + describeCurrentException() + "; stopping");
  }
  return false;
}

bool guardedDeliver(const std::string& sketch, const InputEvent& e) {
  try {
    deliver(e);
    return true;
  } catch (...) {
    notice(sketch + ": " + handlerBeingCalled() + "()" + describeCurrentException() + "; stopping");
  }
  return false;
}

int guardedMain(const std::string& sketch, const std::function<int()>& body) {
  try {
    return body();
  } catch (...) {
    std::string what = describeCurrentException();  // " ran out of memory ..." / " threw ..."
    notice(sketch + ": the runtime" + what + "; stopping");
  }
  return 1;
}

}  // namespace p3d
