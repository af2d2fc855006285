// ast.h - the syntax tree of a sketch: what the parser builds and the checker annotates with
// types, the symbols each name means, and the effects that fix evaluation order.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "source.h"

namespace pde2cpp {

struct Type;
struct Var;
struct Func;
struct ClassInfo;

// Reads and writes of the world outside a function's locals, by region: an expression's
// evaluation order matters only where one side writes a region the other reads or writes.
// kVars is the objects' fields and the arrays' and lists' elements; the sketch's own variables
// (and static fields) are followed one by one, as locals are.
enum Region : unsigned { kVars = 1, kRandom = 2, kOutput = 4, kDraw = 8 };
struct Effects {
  unsigned reads = 0, writes = 0;
  bool throws = false;                  // may stop the sketch with a Java exception
  std::vector<const Var*> localsRead, localsWritten;    // locals and parameters
  std::vector<const Var*> globalsRead, globalsWritten;  // the sketch's variables, static fields
  void add(const Effects& o);
  bool any() const { return reads || writes || throws || !localsRead.empty() || !localsWritten.empty(); }
  bool pure() const { return !writes && localsWritten.empty(); }
};
// Whether doing `a` then `b` can differ from doing `b` then `a`.
bool conflict(const Effects& a, const Effects& b);

// A type as written: float, Ball, ArrayList<Ball>, int[][], Map.Entry<String, Integer>.
struct TypeName {
  std::string name;  // empty: none (a constructor's return type)
  std::vector<TypeName> args;
  bool diamond = false;  // new ArrayList<>()
  int dims = 0;
  Pos pos;
  bool empty() const { return name.empty(); }
};

enum class EK {
  Literal,     // text: as written; lit says which kind
  Name,        // text: the name
  Field,       // kids[0].text
  Call,        // text: method name; kids[0]: receiver or null; kids[1..]: arguments
  New,         // type; kids: arguments
  NewArray,    // type (element, dims = total); kids: the given sizes; init: an ArrayLit or null
  ArrayLit,    // { a, b, c } (in an initialiser)
  Index,       // kids[0][kids[1]]
  Unary,       // text: + - ! ~
  PreIncDec,   // text: ++ --
  PostIncDec,  // text: ++ --
  Binary,      // text: operator; kids[0], kids[1]
  Assign,      // text: = += -= ...; kids[0] = kids[1]
  Cond,        // kids[0] ? kids[1] : kids[2]
  Cast,        // (type) kids[0]
  InstanceOf,  // kids[0] instanceof type
  This,
  Super,       // only as super.method()
};
enum class Lit { Int, Long, Float, Double, Char, String, Bool, Null, Color };

struct Expr;
using ExprP = std::unique_ptr<Expr>;
struct Expr {
  EK kind;
  Pos pos, end;
  std::string text;
  Lit lit = Lit::Int;
  std::string value;  // Literal: decoded value (string text, char code, colour ARGB)
  std::vector<ExprP> kids;
  TypeName type;
  ExprP init;  // NewArray's initialiser
  bool parens = false;  // written in parentheses (kept in the port)

  // --- set by the checker ---
  const Type* t = nullptr;
  Var* var = nullptr;          // Name / Field: the variable
  Func* func = nullptr;        // Call / New: the function or constructor chosen
  ClassInfo* cls = nullptr;    // Name: a class used for a static member (Math.PI, Ball.count)
  Effects eff;
  bool staticRef = false;      // a Name that names a class, not a value
  // Operands that Java evaluates before others they interact with, which C++ would not order:
  // Call/New: argument indices (into kids); Binary: {0}, the left side; Assign: {0}, the
  // target's array, index or object (and, for x op= y, its old value).
  std::vector<int> hoist;
};

struct Stmt;
using StmtP = std::unique_ptr<Stmt>;

struct Declarator {
  std::string name;
  Pos pos;
  int extraDims = 0;  // int a[] = ...
  ExprP init;
  Var* var = nullptr;
};
struct VarDecl {
  TypeName type;
  bool isFinal = false;
  bool isStatic = false;
  std::vector<Declarator> vars;
};

enum class SK { Block, Local, Expr, If, While, Do, For, ForEach, Return, Break, Continue, Switch, Empty, Labeled, Throw };

struct SwitchCase {
  std::vector<ExprP> labels;  // empty: default
  Pos pos;
  std::vector<StmtP> body;
  bool fallsThrough = false;  // set by the checker: the body can run into the next case
};

struct Stmt {
  SK kind;
  Pos pos, end;
  std::vector<StmtP> body;    // Block; If: [then, else?]; loops: [body]; Labeled: [stmt]
  ExprP expr;                 // Expr, If/While/Do condition, Return value, Switch subject, ForEach's list, Throw
  VarDecl decl;               // Local; ForEach's variable
  std::vector<StmtP> init;    // For
  std::vector<ExprP> update;  // For
  std::vector<SwitchCase> cases;
  std::string label;          // Break/Continue target, Labeled name
};

struct Modifiers {
  bool isStatic = false, isFinal = false, isAbstract = false, isPublic = false, isPrivate = false,
       isProtected = false, override = false;
};

struct Param {
  TypeName type;
  std::string name;
  Pos pos;
  bool isFinal = false;
  Var* var = nullptr;
};

struct ClassDecl;
struct Method {
  Modifiers mods;
  TypeName ret;  // empty for a constructor
  std::string name;
  Pos pos, end;
  std::vector<Param> params;
  StmtP body;  // null: abstract or in an interface
  bool isCtor = false;
  ClassDecl* owner = nullptr;  // null: a sketch function
  Func* func = nullptr;
};

struct Field {
  Modifiers mods;
  VarDecl decl;
  Pos pos, end;
};

struct ClassDecl {
  Modifiers mods;
  std::string name;
  Pos pos, end;
  bool isInterface = false;
  TypeName extends;
  std::vector<TypeName> implements;
  std::vector<Field> fields;
  std::vector<std::unique_ptr<Method>> methods;
  std::vector<std::unique_ptr<ClassDecl>> inner;
  ClassDecl* outer = nullptr;
  ClassInfo* info = nullptr;
  // members in source order, for the port: 'f' field, 'm' method, 'c' inner class (index into each)
  std::vector<std::pair<char, int>> order;
};

struct Import {
  std::string name;  // java.util.ArrayList, processing.core.*
  Pos pos;
};

// A sketch-level member, in the order of the tabs' text.
struct Member {
  enum Kind { FieldM, MethodM, ClassM, StatementM, ImportM } kind;
  int index;  // into the Sketch's vector of that kind
};

struct Sketch {
  std::vector<Tab> tabs;
  bool staticMode = false;  // no function at all: the whole text is setup()
  std::vector<Field> fields;
  std::vector<std::unique_ptr<Method>> methods;
  std::vector<std::unique_ptr<ClassDecl>> classes;
  std::vector<StmtP> statements;  // static mode
  std::vector<Import> imports;
  std::vector<Member> members;
};

}  // namespace pde2cpp
