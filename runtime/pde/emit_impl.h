// emit_impl.h - the C++ writer shared by emit.cpp (the file's layout, classes, functions,
// comments, #line), emit_stmt.cpp (statements, Java's evaluation order) and emit_expr.cpp
// (expressions). Internal to pde2cpp.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "emit.h"

namespace pde2cpp {

class Emitter {
 public:
  Emitter(Model& m, const std::vector<Lexed>& lexed, const EmitOptions& opt);
  std::string run();

  // --- output (emit.cpp) ---
  void line(const std::string& text, Pos at = Pos{});  // one line at the current indentation
  void raw(const std::string& text);                   // text as is (ends with \n)
  void syncLine(Pos at);                               // #line before text from `at`
  void assignComments();
  int commentsBefore(Pos at);                          // the sketch's comments that belong to `at`
  int firstCommentLine(Pos at) const;
  void trailingComments(Pos end);                      // comments on `end`'s line after it
  std::string indent() const { return std::string(std::size_t(depth_) * 2, ' '); }
  std::string fileOf(int tab) const;

  // --- layout (emit.cpp) ---
  void globals();
  void prototypes();
  void classes();
  void classDef(ClassInfo* c);
  void method(Func* f, Method& md, bool inClass, bool outOfLine);
  std::string signature(Func* f, Method& md, bool inClass, bool qualified);
  void functions();
  void setupPrologue();
  bool staticSafe(const Expr& e) const;
  bool needsLater(const Method& md, const ClassInfo* c) const;

  // --- statements (emit_stmt.cpp) ---
  void body(Stmt& block, Func* f, Method* md);
  void stmt(Stmt& s);
  void stmtBody(Stmt& s);
  bool opened(Stmt& b, const std::string& header, Pos headerPos, bool forceBraces = false);
  std::string takeLabel();
  void closeLoop(bool open, const std::string& label, const Stmt& body);
  bool usesLabel(const Stmt& s, const std::string& label, SK kind) const;
  bool stmtNeedsMarker(const Stmt& s) const;
  std::string simpleText(Stmt& s);
  std::string loopCondition(Expr& c, Pos at);
  void localDecl(Stmt& s);
  void switchStmt(Stmt& s);
  void marker(Pos at);  // build form: pde::line = N;
  // Java's order: temporaries before the statement for the operands marked by effects.cpp.
  std::vector<std::string> hoistFor(Expr* root, const Effects* before);
  bool hoistable(Expr& root, Expr& node, const Effects* before);
  void collectHoists(Expr& e, std::vector<Expr*>& out);
  std::string tempName(const std::string& base);

  // --- expressions (emit_expr.cpp) ---
  std::string expr(const Expr& e, bool exact = false);
  std::string exprBody(const Expr& e, bool exact);
  std::string literal(const Expr& e, bool exact);
  std::string name(const Expr& e, bool exact);
  std::string field(const Expr& e);
  std::string call(const Expr& e);
  std::string callArgs(const Expr& e, std::size_t first, const Func* f, bool overloaded);
  std::string arg(const Expr& a, const Type* param, bool cast);
  std::string printCall(const Expr& e);
  std::string convertCall(const Expr& e);
  std::string newObject(const Expr& e);
  std::string newArray(const Expr& e);
  std::string arrayLit(const Expr& e, const Type* arrayType);
  std::string binary(const Expr& e);
  std::string assign(const Expr& e);
  std::string cast(const Expr& e);
  std::string receiver(const Expr& r);  // "b->", "s.", "Ball::"
  std::string lambdaFor(const Expr& e);  // an operand order that needs its own scope
  bool overloaded(const Func* f) const;
  std::string typeFor(const Type* t) const { return cppType(t); }

  Model& m_;
  const std::vector<Lexed>& lexed_;
  EmitOptions opt_;
  std::string out_;
  int depth_ = 0;
  int outLine_ = 1;        // the output's next line
  int mappedTab_ = -1;     // where #line says the output is
  int mappedLine_ = 0;     // the source line the output's next line maps to
  std::vector<std::vector<Pos>> owner_;   // per tab, per comment: the construct it belongs to
  std::vector<std::vector<bool>> emitted_;
  std::vector<const ClassInfo*> writtenClasses_;
  Func* func_ = nullptr;                  // the function being written
  const ClassInfo* cls_ = nullptr;
  std::set<std::string> temps_;           // temporaries of the function being written
  std::map<const Expr*, std::string> tempOf_;  // hoisted operand -> its temporary
  std::set<const Expr*> inLambda_;        // nodes written with their own evaluation order
  std::set<const Expr*> planned_;         // nodes whose temporaries are planned (or need none)
  std::string loopLabel_;                 // the label of the loop being written (break/continue L)
  std::vector<std::string> tempLines_;    // temporaries for the next statement (an if's body)
  std::vector<Expr*> prologue_;           // field initialisers run at the start of setup()
  std::vector<std::pair<Func*, Method*>> later_;  // methods written after every class
  std::set<const Expr*> statementTop_;    // calls that are a whole statement (their value unused)
  std::set<const Expr*> receiverUse_;     // expressions written as a receiver (a.b, a->b)
  Pos prevStmtEnd_;                       // the end of the statement written last (blank lines)
  bool lastLineBlank() const { return out_.size() >= 2 && out_[out_.size() - 1] == '\n' && out_[out_.size() - 2] == '\n'; }
};

}  // namespace pde2cpp
