// types.h - Java's types as the checker sees them, the symbols names resolve to, and Java's
// conversions (JLS 5): widening, boxing, assignment with constant narrowing, promotion.
#pragma once

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ast.h"

namespace pde2cpp {

struct LibClass;
struct LibEntry;

struct Type {
  enum Kind { Error, Void, Boolean, Byte, Short, Char, Int, Long, Float, Double, Null, String, Array, Class, Lib, Boxed };
  Kind kind = Error;
  const Type* elem = nullptr;        // Array: element; Boxed: the primitive (Integer: int)
  ClassInfo* cls = nullptr;          // Class: a sketch's class or interface
  const LibClass* lib = nullptr;     // Lib: ArrayList, HashMap, IntList, Object, Map.Entry...
  std::vector<const Type*> args;     // Lib: type arguments
  bool color = false;                // an int spelled `color` (the same type; kept for the port)

  bool isError() const { return kind == Error; }
  bool isPrimitive() const { return kind >= Boolean && kind <= Double; }
  bool isNumeric() const { return kind >= Byte && kind <= Double; }
  bool isIntegral() const { return kind >= Byte && kind <= Long; }
  bool isFloating() const { return kind == Float || kind == Double; }
  bool isReference() const { return kind == Null || kind == String || kind == Array || kind == Class || kind == Lib || kind == Boxed; }
  // Java's name, for messages: int, float[], ArrayList<Ball>, Integer
  std::string java() const;
  // ... with "a" or "an": "an int", "a float[]"
  std::string a() const {
    std::string n = java();
    bool vowel = !n.empty() && std::string("aeiouAEIOU").find(n[0]) != std::string::npos;
    return (vowel ? "an " : "a ") + n;
  }
};

// Interned types: one object per type, so pointers compare.
class Types {
 public:
  const Type* prim(Type::Kind k);
  const Type* error() { return prim(Type::Error); }
  const Type* array(const Type* elem);
  const Type* cls(ClassInfo* c);
  const Type* lib(const LibClass* l, std::vector<const Type*> args = {});
  const Type* boxed(const Type* primitive);
  const Type* color();  // int, spelled color
  const Type* unboxed(const Type* t) { return t->kind == Type::Boxed ? t->elem : t; }
  const Type* box(const Type* t) { return t->isPrimitive() ? boxed(t) : t; }

 private:
  std::deque<Type> all_;
  std::map<std::string, const Type*> byKey_;
  const Type* intern(Type t, const std::string& key);
};

// A compile-time constant (JLS 15.29), for case labels, narrowing and constant divisors.
struct Constant {
  enum Kind { Int, Long, Float, Double, Bool, Char, String } kind;
  long i = 0;  // Int, Long, Char, Bool
  double d = 0;
  std::string s;
};

struct Var {
  enum Kind { Local, Param, Field, Global, Api } kind = Local;
  std::string name;
  std::string cpp;  // how the port spells it
  const Type* type = nullptr;
  bool isFinal = false, isStatic = false;
  ClassInfo* owner = nullptr;  // Field
  Pos pos;
  const LibEntry* api = nullptr;  // Api: its table entry
  std::optional<Constant> constant;
  bool assignedInLambda = false;
};

struct Func {
  enum Kind { Sketch, Method, Ctor, Api } kind = Sketch;
  std::string name;
  std::string cpp;
  std::vector<const Type*> params;
  std::vector<std::string> paramNames;
  const Type* ret = nullptr;
  ClassInfo* owner = nullptr;      // Method / Ctor
  struct Method* decl = nullptr;   // a sketch's own function
  const LibEntry* api = nullptr;   // Api: the table entry
  const LibClass* libOwner = nullptr;
  bool isStatic = false, isAbstract = false;
  bool isVirtual = false;          // overridden somewhere, or an interface's, or abstract
  Func* overrides = nullptr;       // the base method this one overrides
  Effects effects;                 // of a call (the body's, through the calls it makes)
  bool thisEscapes = false;        // a constructor that hands `this` to other code
  bool isCallback = false;         // setup, draw, mousePressed, ...
};

struct ClassInfo {
  std::string name, cpp;
  ClassDecl* decl = nullptr;
  ClassInfo* base = nullptr;
  std::vector<ClassInfo*> interfaces;
  bool isInterface = false, isAbstract = false;
  std::vector<Var*> fields;
  std::vector<Func*> methods;
  std::vector<Func*> ctors;
  int tab = 0;
  bool isSubtypeOf(const ClassInfo* other) const;
};

// Java's conversions between types.
bool isSubtype(const Type* from, const Type* to);
bool widensTo(const Type* from, const Type* to);  // identity or widening primitive / reference
int rank(Type::Kind k);                            // byte < short < int < long < float < double

}  // namespace pde2cpp
