// parser.h - Processing's Java subset, parsed: static mode (statements only), active mode
// (fields, functions, classes), Java's precedence, generics in the forms sketches use, casts,
// `new`, array types and initialisers, enhanced for, classes, interfaces and inner classes.
// A construct outside the subset gets one message (file, line, column, the construct, what to
// write instead) and the parse goes on after it.
#pragma once

#include "ast.h"
#include "lexer.h"

namespace pde2cpp {

// Parses one tab's tokens into `sketch` (members appended in order).
void parseTab(const Lexed& lexed, Sketch& sketch, Diagnostics& diag);

// After every tab: decides static or active mode (Processing's rule: any function makes the
// sketch active; then a statement outside a function is an error).
void decideMode(Sketch& sketch, Diagnostics& diag);

}  // namespace pde2cpp
