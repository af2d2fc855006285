// source.h - a sketch's tabs, positions in them, and the messages pde2cpp gives.
//
// Every message names the .pde tab, line and column, what was found and what to do, in the
// form editors understand: "Ball.pde:12:5: error: ...".
#pragma once

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace pde2cpp {

struct Pos {
  int tab = 0;
  int line = 0;  // 1-based
  int col = 0;   // 1-based, in characters
};

struct Tab {
  std::string name;  // "Ball.pde"
  std::string path;  // as the #line directives name it
  std::string text;
};

struct Sketch;

class Diagnostics {
 public:
  explicit Diagnostics(const std::vector<Tab>& tabs) : tabs_(tabs) {}
  // An error: the translation fails, but goes on to find more (up to a limit).
  void error(Pos at, const std::string& message);
  void warning(Pos at, const std::string& message);
  bool failed() const { return errors_ > 0; }
  int errors() const { return errors_; }
  const std::vector<std::string>& messages() const { return messages_; }
  const std::vector<Tab>& tabs() const { return tabs_; }

 private:
  const std::vector<Tab>& tabs_;
  std::vector<std::string> messages_;
  std::set<std::string> seen_;
  int errors_ = 0;
};

// Thrown when too many errors were found to go on, or a construct leaves nothing to parse.
struct Abort : std::runtime_error {
  Abort() : std::runtime_error("translation stopped") {}
};

}  // namespace pde2cpp
