// emit.h - the C++ port of a checked sketch.
//
// Two forms of one text. The build form keeps the student's lines for the C++ compiler
// (#line directives) and for Java's exceptions (a line marker before each statement and a frame
// in each function: "ArrayIndexOutOfBoundsException: ... (Ball.pde:12 in Ball.move())"). The
// printed form (pde2cpp --print) leaves that bookkeeping out: it reads as the hand port a
// teacher would write, with the sketch's comments where they were.
#pragma once

#include <string>

#include "check.h"
#include "lexer.h"

namespace pde2cpp {

struct EmitOptions {
  bool print = false;        // the readable port (no #line, no line markers)
  std::string sketchName;    // "ambient"
};

std::string emit(Model& m, const std::vector<Lexed>& lexed, const EmitOptions& opt);

}  // namespace pde2cpp
