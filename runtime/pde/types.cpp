// types.cpp - interned types, their Java names, and Java's widening conversions (JLS 5.1).
#include "types.h"

#include "library.h"

namespace pde2cpp {

std::string Type::java() const {
  switch (kind) {
    case Error: return "<error>";
    case Void: return "void";
    case Boolean: return "boolean";
    case Byte: return "byte";
    case Short: return "short";
    case Char: return "char";
    case Int: return color ? "color" : "int";
    case Long: return "long";
    case Float: return "float";
    case Double: return "double";
    case Null: return "null";
    case String: return "String";
    case Array: return elem->java() + "[]";
    case Class: return cls->name;
    case Boxed:
      switch (elem->kind) {
        case Int: return "Integer";
        case Char: return "Character";
        case Boolean: return "Boolean";
        case Float: return "Float";
        case Double: return "Double";
        case Long: return "Long";
        case Byte: return "Byte";
        default: return "Short";
      }
    case Lib: {
      std::string s = lib->name;
      if (!args.empty()) {
        s += "<";
        for (std::size_t i = 0; i < args.size(); i++) s += (i ? ", " : "") + args[i]->java();
        s += ">";
      }
      return s;
    }
  }
  return "?";
}

const Type* Types::intern(Type t, const std::string& key) {
  auto it = byKey_.find(key);
  if (it != byKey_.end()) return it->second;
  all_.push_back(std::move(t));
  byKey_[key] = &all_.back();
  return &all_.back();
}

const Type* Types::prim(Type::Kind k) {
  if (k == Type::String) return lib(libClass("String"));  // one String type, with its methods
  Type t;
  t.kind = k;
  return intern(t, "p" + std::to_string(int(k)));
}
const Type* Types::color() {
  Type t;
  t.kind = Type::Int;
  t.color = true;
  return intern(t, "color");
}
const Type* Types::array(const Type* elem) {
  Type t;
  t.kind = Type::Array;
  t.elem = elem->color ? prim(Type::Int) : elem;  // color[] is int[] (the same type)
  return intern(t, "a" + std::to_string(reinterpret_cast<std::uintptr_t>(t.elem)));
}
const Type* Types::cls(ClassInfo* c) {
  Type t;
  t.kind = Type::Class;
  t.cls = c;
  return intern(t, "c" + std::to_string(reinterpret_cast<std::uintptr_t>(c)));
}
const Type* Types::lib(const LibClass* l, std::vector<const Type*> args) {
  Type t;
  t.kind = l->name == "String" ? Type::String : Type::Lib;
  t.lib = l;
  std::string key = "l" + l->name;
  for (const Type*& a : args) {
    if (a->color) a = prim(Type::Int);
    key += "," + std::to_string(reinterpret_cast<std::uintptr_t>(a));
  }
  t.args = std::move(args);
  return intern(t, key);
}
const Type* Types::boxed(const Type* p) {
  Type t;
  t.kind = Type::Boxed;
  t.elem = p->color ? prim(Type::Int) : p;
  return intern(t, "b" + std::to_string(int(t.elem->kind)));
}

bool ClassInfo::isSubtypeOf(const ClassInfo* other) const {
  if (this == other) return true;
  if (base && base->isSubtypeOf(other)) return true;
  for (const ClassInfo* i : interfaces)
    if (i->isSubtypeOf(other)) return true;
  return false;
}

int rank(Type::Kind k) {
  switch (k) {
    case Type::Byte: return 1;
    case Type::Short: return 2;
    case Type::Char: return 2;
    case Type::Int: return 3;
    case Type::Long: return 4;
    case Type::Float: return 5;
    case Type::Double: return 6;
    default: return 0;
  }
}

// JLS 4.10: subtyping among reference types (every reference is an Object).
bool isSubtype(const Type* from, const Type* to) {
  if (from == to) return true;
  if (from->kind == Type::Null) return to->isReference();
  if (to->kind == Type::Lib && to->lib->name == "Object") return from->isReference();
  if (from->kind == Type::Class && to->kind == Type::Class) return from->cls->isSubtypeOf(to->cls);
  if (from->kind == Type::Array && to->kind == Type::Array)  // covariant for references
    return from->elem->isReference() && to->elem->isReference() && isSubtype(from->elem, to->elem);
  if (from->kind == Type::Lib && to->kind == Type::Lib && from->lib == to->lib) {
    if (from->args.size() != to->args.size()) return false;
    for (std::size_t i = 0; i < from->args.size(); i++)
      if (from->args[i] != to->args[i]) return false;  // invariant
    return true;
  }
  return false;
}

// JLS 5.1.2 widening primitive (char widens to int, not to short), or 5.1.5 widening reference.
bool widensTo(const Type* from, const Type* to) {
  if (from == to) return true;
  if (from->kind == to->kind && from->isPrimitive()) return true;  // int and color
  if (from->isPrimitive() && to->isPrimitive()) {
    if (from->kind == Type::Boolean || to->kind == Type::Boolean) return false;
    if (to->kind == Type::Char) return false;
    if (from->kind == Type::Char) return rank(to->kind) >= 3;
    if (to->kind == Type::Short) return from->kind == Type::Byte;
    return rank(from->kind) < rank(to->kind);
  }
  return isSubtype(from, to);
}

}  // namespace pde2cpp
