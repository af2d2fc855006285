// check_impl.h - the checker shared by check.cpp (declarations), check_stmt.cpp (statements)
// and check_expr.cpp (expressions). Internal to pde2cpp.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "check.h"

namespace pde2cpp {

using Subst = std::map<std::string, const Type*>;

struct Ctx {
  Func* func = nullptr;
  ClassInfo* cls = nullptr;  // the class whose method this is (null: a sketch function)
  bool isStatic = false;
  bool isCtor = false;
  const Type* ret = nullptr;
  std::vector<std::map<std::string, Var*>> scopes;
  int loops = 0, switches = 0;
  std::vector<std::string> labels;
  std::set<std::string>* names = nullptr;  // every name the function's port mentions
  std::set<std::string>* calls = nullptr;  // the functions it calls by a plain name
};

class Checker {
 public:
  Checker(Model& m, Diagnostics& d) : m_(m), d_(d), T(m.types) {}
  bool run();

  // --- declarations (check.cpp) ---
  void declareApi();
  void declareClasses();
  void declareMembers();
  void declareClassMembers(ClassInfo* c);
  Func* declareMethod(Method& md, ClassInfo* owner);
  void resolveOverrides();
  void assignNames();
  const Type* resolveType(const TypeName& t, bool allowVoid = false);
  const Type* specType(const std::string& spec, const Subst& s);
  Func* libFunc(const LibEntry& e, const Type* receiver, const LibClass* owner);
  Subst substOf(const Type* receiver) const;
  std::string uniqueGlobal(const std::string& name);

  // --- statements (check_stmt.cpp) ---
  void body(Func* f, Method& md);
  bool stmt(Stmt& s, Ctx& c);  // true: can complete normally (JLS 14.22)
  bool block(std::vector<StmtP>& body, Ctx& c, bool newScope);
  void localDecl(VarDecl& d, Ctx& c);
  Var* declareLocal(const std::string& name, const Type* t, Pos pos, Ctx& c, Var::Kind kind, bool isFinal);
  bool switchStmt(Stmt& s, Ctx& c);
  void fieldInit(Declarator& v, Var* var, Ctx& c);

  // --- expressions (check_expr.cpp) ---
  const Type* expr(Expr& e, Ctx& c, const Type* expected = nullptr);
  const Type* literal(Expr& e);
  const Type* name(Expr& e, Ctx& c);
  const Type* field(Expr& e, Ctx& c);
  const Type* call(Expr& e, Ctx& c);
  const Type* specialCall(Expr& e, Ctx& c, bool& handled);
  const Type* newObject(Expr& e, Ctx& c, const Type* expected);
  const Type* newArray(Expr& e, Ctx& c);
  void arrayLit(Expr& e, const Type* arrayType, Ctx& c);
  const Type* unary(Expr& e, Ctx& c);
  const Type* binary(Expr& e, Ctx& c);
  const Type* assign(Expr& e, Ctx& c);
  const Type* cast(Expr& e, Ctx& c);
  bool isVariable(const Expr& e) const;
  void checkWritable(Expr& e, Ctx& c);
  Var* lookupLocal(const std::string& n, Ctx& c) const;
  Var* lookupField(ClassInfo* cls, const std::string& n) const;
  void collectMethods(ClassInfo* cls, const std::string& n, std::vector<Func*>& out) const;
  Func* choose(std::vector<Func*> cands, std::vector<Expr*>& args, Pos at, const std::string& what);
  std::vector<Expr*> args(Expr& e, Ctx& c, std::size_t first = 1);
  bool assignable(const Type* from, const Type* to, const Expr* e) const;
  void require(Expr& e, const Type* to, const std::string& context);
  const Type* promote(const Type* a, const Type* b) const;
  std::optional<Constant> constant(const Expr& e) const;
  const Type* fail(Pos at, const std::string& message);

  Model& m_;
  Diagnostics& d_;
  // Where the names the port has only in one form may be: size(w, h, P3D)'s renderer (JAVA2D,
  // P2D, P3D), pixels[i] and pixels.length (pixels).
  std::set<const Expr*> allowedUse_;
  Types& T;
  std::map<const Type*, const Type*> iterCache_;
  std::map<std::pair<const LibEntry*, const Type*>, Var*> libVars_;  // PVector's x, y, z
};

// The element a for-each over `t` gives, or null if `t` is not iterable.
const Type* iterElement(const Type* t, Checker& c);

}  // namespace pde2cpp
