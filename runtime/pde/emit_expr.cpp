// emit_expr.cpp - expressions in C++ with Java's meaning: the sketch's own expression where C++
// means the same, a pde/java.h helper where it does not (int division by a value not known to be
// safe, >>>, float-to-int casts, String's +), and the student's line breaks kept.
#include <algorithm>
#include <cstdlib>

#include "emit_impl.h"

namespace pde2cpp {

namespace {

std::string hex8(unsigned long v) {
  static const char* d = "0123456789ABCDEF";
  std::string s;
  for (int i = 7; i >= 0; i--) s += d[(v >> (4 * i)) & 15];
  return s;
}

// A C++ string literal for UTF-8 text.
std::string quoted(const std::string& utf8) {
  std::string s = "\"";
  for (std::size_t i = 0; i < utf8.size(); i++) {
    unsigned char c = static_cast<unsigned char>(utf8[i]);
    switch (c) {
      case '"': s += "\\\""; break;
      case '\\': s += "\\\\"; break;
      case '\n': s += "\\n"; break;
      case '\t': s += "\\t"; break;
      case '\r': s += "\\r"; break;
      case '?': s += (i + 1 < utf8.size() && utf8[i + 1] == '?') ? "\\?" : "?"; break;  // no trigraphs
      default:
        if (c < 0x20 || c == 0x7F) {
          const char* oct = "01234567";
          s += std::string("\\") + oct[(c >> 6) & 7] + oct[(c >> 3) & 7] + oct[c & 7];
        } else {
          s += char(c);
        }
    }
  }
  return s + "\"";
}

std::string charLiteral(unsigned long cp, bool exact) {
  std::string p = exact ? "u" : "";
  switch (cp) {
    case '\n': return p + "'\\n'";
    case '\t': return p + "'\\t'";
    case '\r': return p + "'\\r'";
    case '\\': return p + "'\\\\'";
    case '\'': return p + "'\\''";
    case 0: return p + "'\\0'";
  }
  if (cp >= 0x20 && cp < 0x7F) return p + "'" + char(cp) + "'";
  if (cp >= 0xA0 && !(cp >= 0xD800 && cp < 0xE000)) {
    std::string u;
    if (cp < 0x800) {
      u += char(0xC0 | (cp >> 6));
      u += char(0x80 | (cp & 0x3F));
    } else {
      u += char(0xE0 | (cp >> 12));
      u += char(0x80 | ((cp >> 6) & 0x3F));
      u += char(0x80 | (cp & 0x3F));
    }
    return "u'" + u + "'";
  }
  return "char16_t(" + std::to_string(cp) + ")";
}

bool simple(const Expr& e) {
  return e.kind == EK::Literal || e.kind == EK::This ||
         (e.kind == EK::Name && e.var && (e.var->kind == Var::Local || e.var->kind == Var::Param || e.var->isFinal));
}

bool isStringLiteral(const Expr& e) { return e.kind == EK::Literal && e.lit == Lit::String; }

}  // namespace

bool Emitter::overloaded(const Func* f) const {
  if (!f) return false;
  int n = 0;
  auto count = [&](const Func* g) {
    if (g->name == f->name && g->params.size() == f->params.size()) n++;
  };
  if (f->kind == Func::Api && !f->libOwner) {
    for (auto [it, end] = m_.apiFuncs.equal_range(f->name); it != end; ++it) count(it->second);
    for (auto [it, end] = m_.sketchFuncs.equal_range(f->name); it != end; ++it) count(it->second);
  } else if (f->kind == Func::Api) {
    for (const LibEntry& e : f->libOwner->members)
      if (e.name == f->name && e.params.size() == f->params.size()) n++;
  } else if (f->owner) {
    for (const Func* g : f->kind == Func::Ctor ? f->owner->ctors : f->owner->methods) count(g);
  } else {
    for (auto [it, end] = m_.sketchFuncs.equal_range(f->name); it != end; ++it) count(it->second);
    for (auto [it, end] = m_.apiFuncs.equal_range(f->name); it != end; ++it) count(it->second);
  }
  return n > 1;
}

namespace {
// Inside a class, a sketch-level name that the class also has as a member needs ::.
bool memberNamed(const ClassInfo* c, const std::string& n) {
  for (; c; c = c->base) {
    for (const Var* v : c->fields)
      if (v->cpp == n) return true;
    for (const Func* f : c->methods)
      if (f->cpp == n) return true;
  }
  return false;
}
}  // namespace

std::string Emitter::expr(const Expr& e, bool exact) {
  if (auto it = tempOf_.find(&e); it != tempOf_.end()) return it->second;
  if (inLambda_.count(&e)) return lambdaFor(e);
  if (!e.hoist.empty() && !planned_.count(&e)) {
    // operands that Java evaluates first, in a place the statement planner did not reach
    bool missing = false;
    if (e.kind == EK::Assign) {
      const Expr& t = *e.kids[0];
      for (auto& k : t.kids)
        if (k && !simple(*k) && !tempOf_.count(k.get()) && t.kind != EK::Name) missing = true;
      if (e.text != "=" && !tempOf_.count(&t)) missing = true;
    } else {
      for (int i : e.hoist)
        if (!simple(*e.kids[std::size_t(i)]) && !tempOf_.count(e.kids[std::size_t(i)].get())) missing = true;
    }
    if (missing) return lambdaFor(e);
  }
  std::string s = exprBody(e, exact);
  if (e.parens) s = "(" + s + ")";
  return s;
}

std::string Emitter::exprBody(const Expr& e, bool exact) {
  switch (e.kind) {
    case EK::Literal: return literal(e, exact);
    case EK::Name: return name(e, exact);
    case EK::Field: return field(e);
    case EK::Call: return call(e);
    case EK::New: return newObject(e);
    case EK::NewArray: return newArray(e);
    case EK::ArrayLit: return arrayLit(e, e.t);
    case EK::Index: return expr(*e.kids[0]) + "[" + expr(*e.kids[1]) + "]";
    case EK::Unary: {
      const Expr& k = *e.kids[0];
      if (e.text == "-" && k.kind == EK::Literal && k.text == "2147483648") return "(-2147483647 - 1)";
      std::string s = expr(k);
      if (!s.empty() && (s[0] == '-' || s[0] == '+') && (e.text == "-" || e.text == "+")) s = " " + s;
      return e.text + s;
    }
    case EK::PreIncDec: return e.text + expr(*e.kids[0]);
    case EK::PostIncDec: return expr(*e.kids[0]) + e.text;
    case EK::Binary: {
      std::string s = binary(e);
      if (exact && e.t && e.t->kind == Type::Boolean && (e.text == "&" || e.text == "|" || e.text == "^")) s = "bool(" + s + ")";
      return s;
    }
    case EK::Assign: return assign(e);
    case EK::Cond: {
      std::string s = expr(*e.kids[0]) + " ? " + expr(*e.kids[1], exact) + " : " + expr(*e.kids[2], exact);
      if (exact && e.t && (e.t->kind == Type::Char || e.t->kind == Type::Byte || e.t->kind == Type::Short))
        s = typeFor(e.t) + "(" + s + ")";
      return s;
    }
    case EK::Cast: return cast(e);
    case EK::InstanceOf: {
      const Type* t = nullptr;
      for (auto& c : m_.classes)
        if (c.name == e.type.name) t = m_.types.cls(&c);
      return "pde::instanceOf<" + (t ? t->cls->cpp : e.type.name) + ">(" + expr(*e.kids[0]) + ")";
    }
    case EK::This: return "this";
    case EK::Super: return "";
  }
  return "";
}

std::string Emitter::literal(const Expr& e, bool exact) {
  std::string t = e.text;
  std::replace(t.begin(), t.end(), '_', '\'');
  switch (e.lit) {
    case Lit::Int: {
      auto k = constantOf(e);
      bool radix = t.size() > 1 && t[0] == '0';
      if (radix && k && k->i < 0) return "int(" + t + ")";  // 0xFFFF0000 is a negative int in Java
      return t;
    }
    case Lit::Long: {
      if (t.back() == 'l') t.back() = 'L';
      auto k = constantOf(e);
      if (t.size() > 1 && t[0] == '0' && k && k->i < 0) return "long(" + t.substr(0, t.size() - 1) + "UL)";
      return t;
    }
    case Lit::Float: case Lit::Double: {
      t.erase(std::remove(t.begin(), t.end(), '\''), t.end());
      if (!t.empty() && (t.back() == 'f' || t.back() == 'F' || t.back() == 'd' || t.back() == 'D')) t.pop_back();
      if (t.find_first_of(".eE") == std::string::npos) t += ".0";
      if (t.back() == '.') t += "0";
      return e.lit == Lit::Float ? t + "f" : t;
    }
    case Lit::Char: return charLiteral(std::stoul(e.value), exact);
    case Lit::String: return quoted(e.value);
    case Lit::Bool: return e.text;
    case Lit::Null: return "nullptr";
    case Lit::Color: return "int(0x" + hex8(std::stoul(e.value)) + ")";
  }
  return t;
}

std::string Emitter::name(const Expr& e, bool exact) {
  if (e.staticRef) return e.cls ? e.cls->cpp : "";
  const Var* v = e.var;
  if (!v) return e.text;
  if (v->kind == Var::Api) {
    if (exact && v->api && !v->api->cppType.empty()) return typeFor(v->type) + "(" + v->cpp + ")";
    return v->cpp;
  }
  if (v->kind == Var::Global && cls_ && memberNamed(cls_, v->cpp)) return "::" + v->cpp;
  if (v->kind == Var::Field && v->isStatic && v->owner && cls_ != v->owner) return v->owner->cpp + "::" + v->cpp;
  return v->cpp;
}

std::string Emitter::receiver(const Expr& r) {
  receiverUse_.insert(&r);
  if (r.kind == EK::This) return "this->";
  if (r.kind == EK::Super) return r.t && r.t->kind == Type::Class ? r.t->cls->cpp + "::" : "";
  if (r.staticRef) return r.cls ? r.cls->cpp + "::" : "";
  const Type* t = r.t;
  if (t->kind == Type::String) return (isStringLiteral(r) ? "String(" + expr(r) + ")" : expr(r)) + ".";
  if (t->kind == Type::Array) return expr(r) + ".";
  if (t->kind == Type::Lib && !t->lib->byRef) return expr(r) + ".";
  if (r.kind == EK::New) return typeFor(t) + "(" + expr(r) + ")->";  // owned, so freed after use
  // a PVector method's result is a C++ PVector (or PVector&, the vector itself), not a Ref; a
  // collection's get() (or any other library method giving an object) gives a Ref
  if (r.kind == EK::Call && r.func && r.func->kind == Func::Api && r.func->libOwner &&
      r.func->libOwner->name == "PVector" && t->kind == Type::Lib && r.func->ret == t)
    return expr(r) + ".";
  return expr(r) + "->";
}

std::string Emitter::field(const Expr& e) {
  const Expr& r = *e.kids[0];
  if (!e.var && r.var && r.var->kind == Var::Api) return expr(r) + ".length";  // pixels.length
  if (!e.var) return expr(r) + ".length()";  // an array's length
  if (r.staticRef) {
    if (e.var->kind == Var::Api) return e.var->cpp;
    return (r.cls ? r.cls->cpp : r.text) + "::" + e.var->cpp;
  }
  return receiver(r) + e.var->cpp;
}

std::string Emitter::arg(const Expr& a, const Type* param, bool castIt) {
  std::string s = expr(a, true);
  if (castIt && param && a.t && a.t != param && a.t->isPrimitive() && param->isPrimitive() && a.t->kind != param->kind) {
    if (a.kind == EK::Literal && a.lit == Lit::Int && param->kind == Type::Float && a.text.find_first_not_of("0123456789") == std::string::npos)
      return a.text + ".0f";  // sqrt(2): Java's sqrt(2.0f)
    s = typeFor(param) + "(" + s + ")";
  }
  return s;
}

// The arguments, with the student's line breaks kept (a C++ error then names the right line).
std::string Emitter::callArgs(const Expr& e, std::size_t first, const Func* f, bool over) {
  std::string s;
  int lastLine = e.pos.line;
  for (std::size_t i = first; i < e.kids.size(); i++) {
    const Expr& a = *e.kids[i];
    const Type* param = f && i - first < f->params.size() ? f->params[i - first] : nullptr;
    if (i > first) s += a.pos.line > lastLine ? ",\n" + indent() + "    " : ", ";
    else if (a.pos.line > lastLine) s += "\n" + indent() + "    ";
    s += arg(a, param, over);
    lastLine = std::max(lastLine, a.end.line);
  }
  return s;
}

// println(x) / print(x): processing.h's prints a String, an int, a long or a boolean as Java
// does; any other value goes through pde::str() (Java 17's text of floats, chars as characters).
std::string Emitter::printCall(const Expr& e) {
  bool line = e.text == "println";
  std::string fn = line ? "println" : "print";
  std::vector<const Expr*> as;
  for (std::size_t i = 1; i < e.kids.size(); i++) as.push_back(e.kids[i].get());
  if (as.empty()) return line ? "println()" : "print(\"\")";
  auto direct = [](const Type* t) {
    const Type* u = t->kind == Type::Boxed ? t->elem : t;
    return u->kind == Type::String || u->kind == Type::Int || u->kind == Type::Long || u->kind == Type::Boolean;
  };
  if (as.size() == 1) {
    const Expr& a = *as[0];
    const Type* t = a.t;
    if (direct(t)) return fn + "(" + expr(a, true) + ")";
    if (t->kind == Type::Array && e.kids[0] == nullptr && line) {
      if (t->elem->isPrimitive()) return "printArray(" + expr(a) + ")";  // println(int[]): Processing prints each element
      return fn + "(pde::spaced(" + expr(a) + "))";                       // println(Object...): joined by spaces
    }
    return fn + "(pde::str(" + expr(a, true) + "))";
  }
  std::string s = "pde::str(" + expr(*as[0], true) + ")";
  for (std::size_t i = 1; i < as.size(); i++) s += " + \" \" + " + expr(*as[i], true);
  return fn + "(" + s + ")";
}

std::string Emitter::convertCall(const Expr& e) {
  const Expr& a = *e.kids[1];
  const Type* from = a.t->kind == Type::Boxed ? a.t->elem : a.t;
  std::string x = expr(a);
  const std::string& n = e.text;
  bool floating = from->isFloating();
  if (n == "int") {
    if (floating) return "pde::toInt(" + x + ")";
    if (from->kind == Type::String) return "pde::parseInt(" + x + ")";
    if (from->kind == Type::Boolean) return "(" + x + " ? 1 : 0)";
    return "int(" + x + ")";
  }
  if (n == "float") {
    if (from->kind == Type::String) return "pde::parseFloat(" + x + ")";
    return "float(" + x + ")";
  }
  if (n == "boolean") {
    if (from->kind == Type::String) return "pde::parseBoolean(" + x + ")";
    if (from->kind == Type::Boolean) return x;
    return "(" + x + " != 0)";
  }
  if (n == "char") return floating ? "char16_t(pde::toInt(" + x + "))" : "char16_t(" + x + ")";
  return floating ? "int8_t(pde::toInt(" + x + "))" : "int8_t(" + x + ")";  // byte
}

std::string Emitter::call(const Expr& e) {
  const Expr* recv = e.kids[0].get();
  const std::string& n = e.text;
  bool printer = (n == "println" || n == "print") && (!e.func || (e.func->kind == Func::Api && !e.func->libOwner) ||
                                                     (e.func->libOwner && e.func->libOwner->name == "PrintStream"));
  if (printer && (!e.func || e.func->name == "println" || e.func->name == "print") &&
      (!recv || recv->kind == EK::Field))
    return printCall(e);
  if (!recv && n == "printArray" && (!e.func || e.func->kind == Func::Api)) return "printArray(" + expr(*e.kids[1]) + ")";
  if (!recv && !e.func && (n == "int" || n == "float" || n == "boolean" || n == "char" || n == "byte")) return convertCall(e);
  if (!e.func && recv && n == "clone") return receiver(*recv) + "clone()";  // an array's copy
  if (!e.func) {  // Processing's array functions
    std::string fn = n == "arraycopy" ? "arrayCopy" : n;
    std::string s = "pde::" + fn + "(";
    for (std::size_t i = 1; i < e.kids.size(); i++) s += (i > 1 ? ", " : "") + expr(*e.kids[i], true);
    return s + ")";
  }
  const Func* f = e.func;
  bool over = overloaded(f);
  if (f->kind == Func::Api) {
    std::string cpp = f->cpp;
    if (f->libOwner && f->libOwner->name == "ArrayList" && n == "remove" && f->params[0]->kind == Type::Lib &&
        recv && recv->t && !recv->t->args.empty() && recv->t->args[0]->kind == Type::Boxed)
      cpp = "removeElement";  // remove(Object) on a list of Integer: not remove(int index)
    // a pattern ("std::sqrt($0)"), or a whole expression without arguments ("long(millis())")
    if (cpp.find('$') != std::string::npos || (!cpp.empty() && cpp.back() == ')')) {
      std::string s;
      for (std::size_t i = 0; i < cpp.size(); i++) {
        if (cpp[i] == '$' && i + 1 < cpp.size() && cpp[i + 1] == 'r') {
          std::string r = receiver(*recv);
          s += r.substr(0, r.size() - (r.size() >= 2 && r.compare(r.size() - 2, 2, "->") == 0 ? 2 : 1));
          i++;
        } else if (cpp[i] == '$' && i + 1 < cpp.size() && std::isdigit(static_cast<unsigned char>(cpp[i + 1]))) {
          std::size_t k = std::size_t(cpp[i + 1] - '0') + 1;
          const Type* param = k - 1 < f->params.size() ? f->params[k - 1] : nullptr;
          s += k < e.kids.size() ? arg(*e.kids[k], param, param && param->isFloating()) : "";
          i++;
        } else {
          s += cpp[i];
        }
      }
      return s;
    }
    std::string head = recv && !recv->staticRef ? receiver(*recv) + cpp : cpp;
    if (f->isStatic && f->libOwner && !f->libOwner->cpp.empty()) head = f->libOwner->cpp + "::" + cpp;  // PVector::sub
    std::string s = head + "(" + callArgs(e, 1, f, over || f->api->floatArgs) + ")";
    // Java's v.add(w) is v itself: used as a value, the port names v again (C++ returns PVector&,
    // which a Ref would copy): (v->add(w), v), or through a temporary when v is an expression
    if (f->api->returnsThis && !statementTop_.count(&e) && !receiverUse_.count(&e) && recv) {
      const Expr* root = recv;
      while (root->kind == EK::Call && root->func && root->func->api && root->func->api->returnsThis && root->kids[0])
        root = root->kids[0].get();
      if (simple(*root) || (root->kind == EK::Name && root->var) ||
          (root->kind == EK::Field && root->kids[0]->kind == EK::This)) {
        s = "(" + s + ", " + expr(*root) + ")";
      } else {
        std::string self = tempName("self");
        std::string rootText = expr(*root);
        tempOf_[root] = self;
        receiverUse_.erase(&e);
        statementTop_.insert(&e);  // written once more, now as a statement of the lambda
        s = "[&] { " + typeFor(root->t) + " " + self + " = " + rootText + "; " + expr(e) + "; return " + self + "; }()";
        tempOf_.erase(root);
      }
    }
    return s;
  }
  std::string head;
  if (!recv) {
    if (f->owner && f->isStatic && cls_ != f->owner) head = f->owner->cpp + "::" + f->cpp;
    else if (!f->owner && cls_ && memberNamed(cls_, f->cpp)) head = "::" + f->cpp;
    else head = f->cpp;
  } else if (recv->kind == EK::Super) {
    head = (f->owner ? f->owner->cpp : "Object") + "::" + f->cpp;
  } else {
    head = receiver(*recv) + f->cpp;
  }
  return head + "(" + callArgs(e, 1, f, over) + ")";
}

std::string Emitter::newObject(const Expr& e) {
  const Type* t = e.t;
  if (t->kind == Type::Class) return "new " + t->cls->cpp + "(" + callArgs(e, 0, e.func, overloaded(e.func)) + ")";
  return "new " + cppElem(t) + "(" + callArgs(e, 0, e.func, false) + ")";
}

std::string Emitter::newArray(const Expr& e) {
  if (e.init) return typeFor(e.t) + arrayLit(*e.init, e.t);
  const Type* elem = e.t;
  for (std::size_t i = 0; i < e.kids.size(); i++) elem = elem->elem;
  std::string s = "newArray<" + cppElem(elem) + ">(";
  for (std::size_t i = 0; i < e.kids.size(); i++) s += (i ? ", " : "") + expr(*e.kids[i]);
  return s + ")";
}

std::string Emitter::arrayLit(const Expr& e, const Type* arrayType) {
  const Type* elem = arrayType ? arrayType->elem : nullptr;
  std::string s = "{";
  int lastLine = e.pos.line;
  for (std::size_t i = 0; i < e.kids.size(); i++) {
    const Expr& k = *e.kids[i];
    std::string v;
    if (k.kind == EK::ArrayLit) {
      v = arrayLit(k, elem);
    } else {
      v = expr(k, true);
      // braces do not narrow in C++: an int that is not a small constant is converted by name
      if (elem && k.t && elem->isFloating() && (k.t->isIntegral() || (k.t->kind == Type::Double && elem->kind == Type::Float))) {
        auto c = constantOf(k);
        if (!c || c->i > (1L << 24) || c->i < -(1L << 24) || k.t->kind == Type::Double) v = typeFor(elem) + "(" + v + ")";
      }
    }
    if (i > 0) s += k.pos.line > lastLine ? ",\n" + indent() + "    " : ", ";
    s += v;
    lastLine = std::max(lastLine, k.end.line);
  }
  return s + "}";
}

std::string Emitter::binary(const Expr& e) {
  const Expr &a = *e.kids[0], &b = *e.kids[1];
  const std::string& op = e.text;
  auto joined = [&](const std::string& l, const std::string& o, const std::string& r) {
    bool broken = b.pos.line > a.end.line && b.pos.line > 0;
    return l + " " + o + (broken ? "\n" + indent() + "    " : " ") + r;
  };
  auto refOperand = [&](const Expr& x) {
    std::string s = expr(x, true);
    if (x.kind == EK::This) return typeFor(x.t) + "(this)";
    if (x.kind == EK::New && x.t && x.t->kind == Type::Class) return typeFor(x.t) + "(" + s + ")";
    return s;
  };
  if (e.t && e.t->kind == Type::String) {
    // Java's + on text. C++ needs a String on the left of the first +: "x = " + x would add to a pointer.
    auto isCppString = [&](const Expr& x) {
      if (tempOf_.count(&x)) return x.t->kind == Type::String;
      return x.t->kind == Type::String && !isStringLiteral(x) && !(x.kind == EK::Cond) &&
             !(x.kind == EK::Call && x.func && x.func->kind == Func::Api && !x.func->libOwner && x.func->cpp.rfind("pde::", 0) != 0);
    };
    std::string l = refOperand(a), r = refOperand(b);
    if (!isCppString(a) && !isCppString(b)) l = isStringLiteral(a) && !a.parens ? "String(" + l + ")" : "pde::str(" + l + ")";
    return joined(l, "+", r);
  }
  if (op == "==" || op == "!=") return joined(refOperand(a), op, refOperand(b));
  bool integral = e.t && e.t->isIntegral();
  auto cppOf = [&](const Expr& x) { return x.t->kind == Type::Boxed ? x.t->elem : x.t; };
  if ((op == "/" || op == "%") && integral) {
    auto k = constantOf(b);
    bool safe = k && (k->kind == Constant::Int || k->kind == Constant::Long || k->kind == Constant::Char) && k->i != 0 && k->i != -1;
    if (safe) return joined(expr(a), op, expr(b));
    std::string fn = op == "/" ? "pde::div" : "pde::mod";
    bool sameTypes = cppOf(a)->kind == e.t->kind && cppOf(b)->kind == e.t->kind;
    if (!sameTypes) fn += "<" + typeFor(e.t) + ">";
    return fn + "(" + expr(a) + ", " + expr(b) + ")";
  }
  if (op == "%" && e.t && e.t->isFloating()) {
    auto conv = [&](const Expr& x) {
      std::string s = expr(x);
      return cppOf(x)->kind == e.t->kind ? s : typeFor(e.t) + "(" + s + ")";
    };
    return "std::fmod(" + conv(a) + ", " + conv(b) + ")";
  }
  if (op == "<<" || op == ">>" || op == ">>>") {
    auto k = constantOf(b);
    int bits = e.t->kind == Type::Long ? 64 : 32;
    bool countOk = k && k->i >= 0 && k->i < bits;
    auto ka = constantOf(a);
    bool leftOk = op != "<<" || (ka && ka->i >= 0 && ka->i < (1L << 16));
    if (op != ">>>" && countOk && leftOk) return joined(expr(a), op, expr(b));
    std::string fn = op == "<<" ? "pde::shl" : op == ">>" ? "pde::shr" : "pde::ushr";
    std::string left = expr(a);
    if (cppOf(a)->kind != e.t->kind) left = typeFor(e.t) + "(" + left + ")";
    std::string count = expr(b);
    if (cppOf(b)->kind == Type::Long) count = "int(" + count + ")";
    return fn + "(" + left + ", " + count + ")";
  }
  return joined(expr(a), op, expr(b));
}

std::string Emitter::assign(const Expr& e) {
  const Expr &target = *e.kids[0], &value = *e.kids[1];
  std::string t = expr(target), v = expr(value, target.t && target.t->kind == Type::String);
  if (auto it = tempOf_.find(&target); it != tempOf_.end()) {
    // Java read the old value before the right side (held in a temporary): t = old op v
    std::string w = exprBody(target, false);
    std::string op = e.text.substr(0, e.text.size() - 1);
    (void)w;
  }
  if (e.text == "=") return t + " = " + v;
  std::string op = e.text.substr(0, e.text.size() - 1);
  const Type* lt = target.t->kind == Type::Boxed ? target.t->elem : target.t;
  const Type* rt = value.t->kind == Type::Boxed ? value.t->elem : value.t;
  if (lt->kind == Type::String) return t + " += " + v;
  // The target written once: a name, a field of a simple object, an element at a simple index.
  bool once = target.kind == EK::Name || (target.kind == EK::Field && simple(*target.kids[0])) ||
              (target.kind == EK::Index && simple(*target.kids[0]) && simple(*target.kids[1]));
  std::string old = tempOf_.count(&target) ? tempOf_.at(&target) : t;
  bool oldHoisted = tempOf_.count(&target) > 0;
  auto rewrite = [&](const std::string& computed) -> std::string {
    // Java: x op= y is x = (T)(x op y)
    if (once || oldHoisted) return exprBody(target, false) + " = " + computed;
    return "[&](" + typeFor(lt) + "& target) { target = " + [&] {
      std::string c = computed;
      std::size_t at;
      while ((at = c.find("\x01")) != std::string::npos) c.replace(at, 1, "target");
      return c;
    }() + "; }(" + t + ")";
  };
  std::string self = once || oldHoisted ? old : std::string("\x01");
  if (lt->isIntegral() && rt->isFloating()) {
    std::string arith = op == "%" ? "std::fmod(" + self + ", " + v + ")" : self + " " + op + " " + v;
    std::string conv = lt->kind == Type::Long ? "pde::toLong(" + arith + ")" : "pde::toInt(" + arith + ")";
    if (lt->kind == Type::Char || lt->kind == Type::Byte || lt->kind == Type::Short) conv = typeFor(lt) + "(" + conv + ")";
    return rewrite(conv);
  }
  if ((op == "/" || op == "%") && lt->isIntegral()) {
    auto k = constantOf(value);
    bool safe = k && k->i != 0 && k->i != -1 && (k->kind == Constant::Int || k->kind == Constant::Long || k->kind == Constant::Char);
    if (!safe || oldHoisted) {
      Type::Kind pk = lt->kind == Type::Long || rt->kind == Type::Long ? Type::Long : Type::Int;
      std::string fn = std::string(op == "/" ? "pde::div" : "pde::mod") + "<" + (pk == Type::Long ? "long" : "int") + ">";
      std::string r = fn + "(" + self + ", " + v + ")";
      if (lt->kind != pk) r = typeFor(lt) + "(" + r + ")";
      return rewrite(r);
    }
  }
  if (op == "<<" || op == ">>" || op == ">>>") {
    auto k = constantOf(value);
    int bits = lt->kind == Type::Long ? 64 : 32;
    if (op != ">>>" && op != "<<" && k && k->i >= 0 && k->i < bits && !oldHoisted) return t + " " + e.text + " " + v;
    std::string fn = op == "<<" ? "pde::shl" : op == ">>" ? "pde::shr" : "pde::ushr";
    std::string count = rt->kind == Type::Long ? "int(" + v + ")" : v;
    std::string r = fn + "(" + (lt->kind == Type::Long || lt->kind == Type::Int ? self : "int(" + self + ")") + ", " + count + ")";
    if (lt->kind != Type::Long && lt->kind != Type::Int) r = typeFor(lt) + "(" + r + ")";
    return rewrite(r);
  }
  if (oldHoisted) {
    std::string r = old + " " + op + " " + v;
    if (lt->kind == Type::Char || lt->kind == Type::Byte || lt->kind == Type::Short) r = typeFor(lt) + "(" + r + ")";
    return rewrite(r);
  }
  return t + " " + e.text + " " + v;
}

std::string Emitter::cast(const Expr& e) {
  const Type* to = e.t;
  const Expr& x = *e.kids[0];
  const Type* from = x.t->kind == Type::Boxed ? x.t->elem : x.t;
  std::string s = expr(x);
  if (to->isPrimitive()) {
    bool floating = from->isFloating();
    switch (to->kind) {
      case Type::Int: return floating ? "pde::toInt(" + s + ")" : "int(" + s + ")";
      case Type::Long: return floating ? "pde::toLong(" + s + ")" : "long(" + s + ")";
      case Type::Char: case Type::Byte: case Type::Short:
        return typeFor(to) + "(" + (floating ? "pde::toInt(" + s + ")" : s) + ")";
      case Type::Float: return "float(" + s + ")";
      case Type::Double: return "double(" + s + ")";
      default: return s;
    }
  }
  if (to->kind == Type::Class && from->kind == Type::Class && !from->cls->isSubtypeOf(to->cls))
    return "pde::cast<" + to->cls->cpp + ">(" + s + ")";
  if (to->kind == Type::Class && from->kind == Type::Lib) return "pde::cast<" + to->cls->cpp + ">(" + s + ")";
  return s;
}

// ---- C++ types -----------------------------------------------------------------------------------------
std::string cppElem(const Type* t) {
  switch (t->kind) {
    case Type::Class: return t->cls->cpp;
    case Type::Boxed: return cppType(t->elem);
    case Type::Lib:
      if (t->lib->byRef || !t->lib->cpp.empty()) {
        std::string s = t->lib->cpp;
        if (!t->args.empty()) {
          s += "<";
          for (std::size_t i = 0; i < t->args.size(); i++) s += (i ? ", " : "") + cppElem(t->args[i]);
          s += ">";
        }
        return s;
      }
      return "auto";
    default: return cppType(t);
  }
}

std::string cppType(const Type* t) {
  switch (t->kind) {
    case Type::Error: return "/*error*/int";
    case Type::Void: return "void";
    case Type::Boolean: return "boolean";
    case Type::Byte: return "int8_t";
    case Type::Short: return "short";
    case Type::Char: return "char16_t";
    case Type::Int: return "int";
    case Type::Long: return "long";
    case Type::Float: return "float";
    case Type::Double: return "double";
    case Type::Null: return "std::nullptr_t";
    case Type::String: return "String";
    case Type::Array: return "Array<" + cppElem(t->elem) + ">";
    case Type::Class: return "Ref<" + t->cls->cpp + ">";
    case Type::Boxed: return cppType(t->elem);
    case Type::Lib: return t->lib->byRef ? "Ref<" + cppElem(t) + ">" : cppElem(t);
  }
  return "int";
}

}  // namespace pde2cpp
