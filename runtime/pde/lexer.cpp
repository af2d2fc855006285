// lexer.cpp - Java's tokens (JLS 3), Processing's #RRGGBB, and the comments kept for the port.
#include "lexer.h"

#include "core/utf8.h"

#include <cctype>
#include <cstdint>

namespace pde2cpp {
namespace {

bool isIdentStart(unsigned char c) { return std::isalpha(c) || c == '_' || c == '$' || c >= 0x80; }
bool isIdentPart(unsigned char c) { return isIdentStart(c) || std::isdigit(c); }
bool isHex(char c) { return std::isxdigit(static_cast<unsigned char>(c)); }

void appendUtf8(std::string& out, std::uint32_t cp) { out += p3d::encodeUtf8(cp); }

// The operators, longest first (JLS 3.11, 3.12).
const char* const kOps[] = {">>>=", "<<=", ">>=", ">>>", "...", "->", "::", "++", "--", "&&", "||", "==",
                            "!=",   "<=",  ">=",  "+=",  "-=",  "*=", "/=", "&=", "|=", "^=", "%=", "<<",
                            ">>",   "(",   ")",   "{",   "}",   "[",  "]",  ";",  ",",  ".",  "@",  "=",
                            ">",    "<",   "!",   "~",   "?",   ":",  "+",  "-",  "*",  "/",  "&",  "|",
                            "^",    "%"};

class Lexer {
 public:
  Lexer(int tab, const std::string& s, Diagnostics& diag) : tab_(tab), s_(s), diag_(diag) {}

  Lexed run() {
    Lexed out;
    for (;;) {
      skipSpace(out);
      Token t;
      t.pos = here();
      if (i_ >= s_.size()) {
        t.kind = Tok::End;
        t.end = t.pos;
        out.tokens.push_back(t);
        return out;
      }
      scan(t);
      t.end = here();
      t.text = s_.substr(start_, i_ - start_);
      out.tokens.push_back(std::move(t));
    }
  }

 private:
  Pos here() const { return Pos{tab_, line_, col_}; }
  char peek(std::size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
  void advance() {
    if (s_[i_] == '\n') {
      line_++;
      col_ = 1;
      lineStart_ = i_ + 1;
    } else if ((static_cast<unsigned char>(s_[i_]) & 0xC0) != 0x80) {
      col_++;  // a character, not a UTF-8 continuation byte
    }
    i_++;
  }

  void skipSpace(Lexed& out) {
    for (;;) {
      while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r' || s_[i_] == '\f'))
        advance();
      if (peek() == '/' && (peek(1) == '/' || peek(1) == '*')) {
        Comment c;
        c.pos = here();
        c.ownLine = s_.find_first_not_of(" \t", lineStart_) == i_;
        std::size_t from = i_;
        if (peek(1) == '/') {
          while (i_ < s_.size() && s_[i_] != '\n') advance();
        } else {
          advance();
          advance();
          while (i_ < s_.size() && !(peek() == '*' && peek(1) == '/')) advance();
          if (i_ >= s_.size()) diag_.error(c.pos, "a /* comment is not closed: add */ where it ends");
          else advance(), advance();
        }
        c.end = here();
        c.text = s_.substr(from, i_ - from);
        if (!c.text.empty() && c.text.back() == '\r') c.text.pop_back();
        out.comments.push_back(c);
        continue;
      }
      return;
    }
  }

  void scan(Token& t) {
    start_ = i_;
    unsigned char c = static_cast<unsigned char>(peek());
    if (isIdentStart(c)) {
      while (i_ < s_.size() && isIdentPart(static_cast<unsigned char>(peek()))) advance();
      t.kind = Tok::Ident;
    } else if (std::isdigit(c) || (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1))))) {
      number(t);
    } else if (c == '"') {
      string(t);
    } else if (c == '\'') {
      character(t);
    } else if (c == '#') {
      color(t);
    } else {
      for (const char* op : kOps) {
        std::size_t n = std::char_traits<char>::length(op);
        if (s_.compare(i_, n, op) == 0) {
          for (std::size_t k = 0; k < n; k++) advance();
          t.kind = Tok::Op;
          return;
        }
      }
      diag_.error(t.pos, std::string("unexpected character '") + char(c) + "': it is not part of Java");
      advance();
      t.kind = Tok::Op;
    }
  }

  void number(Token& t) {
    bool floating = false;
    if (peek() == '0' && (peek(1) == 'x' || peek(1) == 'X')) {
      advance(), advance();
      while (isHex(peek()) || peek() == '_') advance();
      if (peek() == '.' || peek() == 'p' || peek() == 'P')
        diag_.error(t.pos, "a hexadecimal floating-point literal: write the number in decimal");
    } else if (peek() == '0' && (peek(1) == 'b' || peek(1) == 'B')) {
      advance(), advance();
      while (peek() == '0' || peek() == '1' || peek() == '_') advance();
    } else {
      while (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '_') advance();
      if (peek() == '.') floating = true, advance();  // 1.5, 1., 1.f (no member of a number)
      while (std::isdigit(static_cast<unsigned char>(peek())) || peek() == '_') advance();
      if (peek() == 'e' || peek() == 'E') {
        floating = true;
        advance();
        if (peek() == '+' || peek() == '-') advance();
        if (!std::isdigit(static_cast<unsigned char>(peek()))) diag_.error(t.pos, "a number's exponent has no digits");
        while (std::isdigit(static_cast<unsigned char>(peek()))) advance();
      }
    }
    char suffix = peek();
    if (suffix == 'L' || suffix == 'l') {
      advance();
      t.kind = floating ? Tok::Float : Tok::Long;
      if (floating) diag_.error(t.pos, "a floating-point number cannot end in L");
    } else if (suffix == 'f' || suffix == 'F') {
      advance();
      t.kind = Tok::Float;
    } else if (suffix == 'd' || suffix == 'D') {
      advance();
      t.kind = Tok::Double;
    } else {
      t.kind = floating ? Tok::Float : Tok::Int;  // Processing: 1.5 is a float
    }
    if (isIdentPart(static_cast<unsigned char>(peek())))
      diag_.error(here(), "a number runs into a name: put a space or an operator between them");
  }

  // One escape (JLS 3.10.7), appended as UTF-8; returns the code unit.
  std::uint32_t escape() {
    advance();  // the backslash
    char e = peek();
    Pos at = here();
    if (i_ < s_.size()) advance();
    switch (e) {
      case 'n': return '\n';
      case 't': return '\t';
      case 'b': return '\b';
      case 'r': return '\r';
      case 'f': return '\f';
      case 's': return ' ';
      case '0': case '1': case '2': case '3': case '4': case '5': case '6': case '7': {
        std::uint32_t v = std::uint32_t(e - '0');
        int max = e <= '3' ? 2 : 1;
        for (int k = 0; k < max && peek() >= '0' && peek() <= '7'; k++) v = v * 8 + std::uint32_t(peek() - '0'), advance();
        return v;
      }
      case '\'': return '\'';
      case '"': return '"';
      case '\\': return '\\';
      case 'u': {
        while (peek() == 'u') advance();
        std::uint32_t v = 0;
        for (int k = 0; k < 4; k++) {
          if (!isHex(peek())) {
            diag_.error(at, "\\u needs four hexadecimal digits");
            return '?';
          }
          v = v * 16 + std::uint32_t(std::stoi(std::string(1, peek()), nullptr, 16));
          advance();
        }
        return v;
      }
      default:
        diag_.error(at, std::string("unknown escape \\") + e + " (Java knows \\n \\t \\b \\r \\f \\s \\' \\\" \\\\ \\uXXXX)");
        return '?';
    }
  }

  // Reads one character of a literal (UTF-8 in the source) as a code point.
  std::uint32_t sourceChar() {
    unsigned char c = static_cast<unsigned char>(peek());
    std::uint32_t cp = c;
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
    if (len > 1) cp = c & (0x7F >> len);
    advance();
    for (int k = 1; k < len && i_ < s_.size(); k++) cp = (cp << 6) | (static_cast<unsigned char>(peek()) & 0x3F), advance();
    return cp;
  }

  void string(Token& t) {
    t.kind = Tok::String;
    if (s_.compare(i_, 3, "\"\"\"") == 0) {  // a text block: one message, then skipped whole
      diag_.error(t.pos, "a text block (\"\"\"): write one string per line and join them with + \"\\n\" +");
      for (int k = 0; k < 3; k++) advance();
      while (i_ < s_.size() && s_.compare(i_, 3, "\"\"\"") != 0) advance();
      for (int k = 0; k < 3 && i_ < s_.size(); k++) advance();
      return;
    }
    advance();
    std::string value;
    while (i_ < s_.size() && peek() != '"' && peek() != '\n') {
      if (peek() == '\\') {
        std::uint32_t cp = escape();
        // a surrogate pair written as two \u escapes
        if (cp >= 0xD800 && cp < 0xDC00 && peek() == '\\' && peek(1) == 'u') {
          std::uint32_t lo = escape();
          cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
        }
        appendUtf8(value, cp);
      } else {
        appendUtf8(value, sourceChar());
      }
    }
    if (peek() != '"') diag_.error(t.pos, "a string is not closed on its line: add the closing \"");
    else advance();
    t.value = value;
  }

  void character(Token& t) {
    t.kind = Tok::Char;
    advance();
    std::uint32_t cp = 0;
    if (peek() == '\\') cp = escape();
    else if (peek() != '\'' && peek() != '\n') cp = sourceChar();
    else diag_.error(t.pos, "an empty character literal ''");
    if (cp > 0xFFFF) diag_.error(t.pos, "this character does not fit in a Java char (use a String)");
    if (peek() != '\'') {
      diag_.error(t.pos, "a character literal holds one character: use \"double quotes\" for text");
      while (i_ < s_.size() && peek() != '\'' && peek() != '\n') advance();
    }
    if (peek() == '\'') advance();
    t.value = std::to_string(cp);
  }

  // #RRGGBB is 0xFFRRGGBB, #AARRGGBB is 0xAARRGGBB (Processing's preprocessor).
  void color(Token& t) {
    t.kind = Tok::Color;
    advance();
    std::size_t from = i_;
    while (isHex(peek())) advance();
    std::size_t n = i_ - from;
    if ((n != 6 && n != 8) || isIdentPart(static_cast<unsigned char>(peek()))) {
      diag_.error(t.pos, "a colour is # and 6 hexadecimal digits (#FF8800), or 8 with alpha first (#80FF8800)");
      t.value = "0";
      return;
    }
    std::uint32_t v = std::uint32_t(std::stoul(s_.substr(from, n), nullptr, 16));
    if (n == 6) v |= 0xFF000000u;
    t.value = std::to_string(v);
  }

  int tab_;
  const std::string& s_;
  Diagnostics& diag_;
  std::size_t i_ = 0, start_ = 0, lineStart_ = 0;
  int line_ = 1, col_ = 1;
};

}  // namespace

Lexed lex(int tab, const std::string& text, Diagnostics& diag) { return Lexer(tab, text, diag).run(); }

}  // namespace pde2cpp
