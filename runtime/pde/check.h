// check.h - the checked sketch: every name resolved to its symbol, every expression typed with
// Java's rules (overloads as javac picks them, conversions, promotion, constants), Java's
// compile-time errors reported as javac would (with what to do), and the C++ names the port uses.
#pragma once

#include <deque>
#include <optional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ast.h"
#include "library.h"
#include "types.h"

namespace pde2cpp {

struct Model {
  explicit Model(Sketch& s) : sketch(s) {}
  Sketch& sketch;
  Types types;
  std::deque<Var> vars;
  std::deque<Func> funcs;
  std::deque<ClassInfo> classes;
  std::map<std::string, ClassInfo*> classByName;
  std::vector<Var*> globals;                       // the sketch's fields, in order
  std::multimap<std::string, Func*> sketchFuncs;   // the sketch's functions
  std::multimap<std::string, Func*> apiFuncs;      // Processing's
  std::map<std::string, Var*> apiVars;
  std::map<std::pair<const LibEntry*, const Type*>, Func*> libFuncs;  // library methods per receiver type
  std::set<std::string> globalNames;               // C++ names at the port's top level
  bool has(const char* callback) const;
  // Names a temporary may not take in a function (everything it mentions).
  std::map<const Func*, std::set<std::string>> namesIn;
  std::vector<Func*> userFuncs;                    // every function and method with a body
  std::vector<std::pair<Func*, Method*>> bodies;
};

// Checks the whole sketch; returns false (with messages) if javac would reject it, or if it uses
// Java that the port does not support.
bool check(Model& m, Diagnostics& diag);

// The effects of each expression and function (after check): decides where Java's evaluation
// order needs temporaries in the port.
void computeEffects(Model& m);

// The value of a compile-time constant expression (JLS 15.29), after check().
std::optional<Constant> constantOf(const Expr& e);

// C++: a name that the port cannot use as written (a keyword, or declared by processing.h,
// pde/java.h or the C library they include).
bool reservedInCpp(const std::string& name);
// C++ keywords only: what a local, a parameter or a member cannot be called.
bool cppKeyword(const std::string& name);

// The C++ spelling of a Java type (Array<float>, Ref<Ball>, Ref<ArrayList<Ball>>, String).
std::string cppType(const Type* t);
// The same inside a container's type arguments, where a class is named bare (ArrayList<Ball>).
std::string cppElem(const Type* t);

}  // namespace pde2cpp
