// parser_impl.h - the recursive-descent parser shared by parser.cpp (members, statements) and
// parser_expr.cpp (expressions and types). Internal to pde2cpp.
#pragma once

#include <string>

#include "parser.h"

namespace pde2cpp {

class Parser {
 public:
  Parser(const Lexed& lexed, Sketch& sketch, Diagnostics& diag) : toks_(lexed.tokens), sketch_(sketch), diag_(diag) {}
  // (a copy: closing type arguments splits a >> token in two)
  void tab();

  // --- tokens ---
  const Token& cur() const { return toks_[i_]; }
  const Token& at(std::size_t k) const { return toks_[std::min(i_ + k, toks_.size() - 1)]; }
  bool is(const char* text) const { return (cur().kind == Tok::Op || cur().kind == Tok::Ident) && cur().text == text; }
  bool isOp(const char* text) const { return cur().kind == Tok::Op && cur().text == text; }
  bool atEnd() const { return cur().kind == Tok::End; }
  bool accept(const char* text) {
    if (!is(text)) return false;
    i_++;
    return true;
  }
  void expect(const char* text, const char* what);
  std::string ident(const char* what);
  Pos prevEnd() const { return i_ > 0 ? toks_[i_ - 1].end : cur().pos; }
  // Reports `message` at `at` unless this construct already has one; the parse goes on.
  void error(Pos at, const std::string& message);
  // Skips to the end of the statement or member the error was in.
  void recover();
  void skipConstruct(std::size_t start);

  // --- types (parser_expr.cpp) ---
  bool isPrimitive(const std::string& s) const;
  bool startsType() const;
  TypeName type(const char* what);
  bool tryType(TypeName& out);  // a type, then a name: a declaration ahead (restores on failure)
  void typeArgs(TypeName& t);
  int dims();

  // --- expressions (parser_expr.cpp) ---
  ExprP expr();
  ExprP assignment();
  ExprP conditional();
  ExprP binary(int minPrec);
  ExprP unary();
  ExprP postfix(ExprP e);
  ExprP primary();
  ExprP creator(Pos at);
  ExprP arrayLit();
  std::vector<ExprP> arguments();
  bool castAhead() const;
  ExprP make(EK kind, Pos pos);

  // --- statements and members (parser.cpp) ---
  StmtP statement();
  StmtP block();
  StmtP localDecl(TypeName type, bool isFinal, Pos pos);
  void declarators(VarDecl& d, bool needInit);
  StmtP forStatement(Pos pos);
  StmtP switchStatement(Pos pos);
  StmtP simple(SK kind, Pos pos);
  Modifiers modifiers();
  template <class F>
  void oneItem(F parse);
  void member(ClassDecl* owner);  // owner null: the sketch
  void addMethod(ClassDecl* owner, std::unique_ptr<Method> m);
  std::unique_ptr<ClassDecl> classDecl(Modifiers mods, Pos pos, ClassDecl* outer);
  std::unique_ptr<Method> method(Modifiers mods, TypeName ret, std::string name, Pos pos, ClassDecl* owner);
  void params(Method& m);

  std::vector<Token> toks_;
  std::size_t i_ = 0;
  Sketch& sketch_;
  Diagnostics& diag_;
  int lastErrorLine_ = -1;
  bool recovering_ = false;
  int depth_ = 0;  // nesting of expressions and statements (a guard against runaway input)
};

}  // namespace pde2cpp
