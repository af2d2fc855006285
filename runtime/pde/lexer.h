// lexer.h - Processing's Java, as tokens: Java 17's lexical rules plus Processing's two
// additions, the colour literal #RRGGBB (#AARRGGBB) and the `color` type name.
#pragma once

#include <string>
#include <vector>

#include "source.h"

namespace pde2cpp {

enum class Tok {
  End,
  Ident,    // names and keywords alike (the parser tells them apart)
  Int,      // 12, 0x1F, 017, 0b101 (text as written)
  Long,     // 12L
  Float,    // 1.5, 1.5f, 1e3 (Processing: a float unless it ends in d)
  Double,   // 1.5d
  Char,     // 'a' (value: the UTF-16 unit)
  String,   // "text" (value: the decoded text, UTF-8)
  Color,    // #FF8800 (value: the ARGB int as unsigned text)
  Op,       // punctuation and operators
};

struct Token {
  Tok kind = Tok::End;
  std::string text;   // as written (for Op: the operator)
  std::string value;  // decoded: String text (UTF-8), Char code unit, Color ARGB
  Pos pos;
  Pos end;  // just past the last character
};

struct Comment {
  Pos pos;
  Pos end;
  std::string text;  // as written, with // or /* */
  bool ownLine;      // nothing but spaces before it on its line
};

struct Lexed {
  std::vector<Token> tokens;  // ends with Tok::End
  std::vector<Comment> comments;
};

Lexed lex(int tab, const std::string& text, Diagnostics& diag);

}  // namespace pde2cpp
