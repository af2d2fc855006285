// check_expr.cpp - expressions: operators with Java's promotions, assignments with Java's
// conversions, casts, literals and constants (names, calls and new: check_call.cpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "check_impl.h"

namespace pde2cpp {

const Type* iterElement(const Type* t, Checker& c) {
  if (t->kind == Type::Array) return t->elem;
  if ((t->kind == Type::Lib) && !t->lib->iterElem.empty()) return c.specType(t->lib->iterElem, c.substOf(t));
  return nullptr;
}

// ---- conversions ------------------------------------------------------------------------------------
namespace {
bool fits(long v, Type::Kind k) {
  switch (k) {
    case Type::Byte: return v >= -128 && v <= 127;
    case Type::Short: return v >= -32768 && v <= 32767;
    case Type::Char: return v >= 0 && v <= 65535;
    case Type::Int: return true;
    default: return false;
  }
}
}  // namespace

// JLS 5.2: assignment contexts (widening, boxing then widening reference, unboxing then widening,
// and a constant int narrowed to byte, short or char when it fits).
bool Checker::assignable(const Type* from, const Type* to, const Expr* e) const {
  if (from->isError() || to->isError()) return true;
  if (widensTo(from, to)) return true;
  if (from->isPrimitive() && to->kind == Type::Boxed) return from->kind == to->elem->kind;
  if (from->isPrimitive() && to->kind == Type::Lib && to->lib->name == "Object") return true;
  if (from->kind == Type::Boxed && to->isPrimitive()) return widensTo(from->elem, to);
  if (e && to->isPrimitive() && (to->kind == Type::Byte || to->kind == Type::Short || to->kind == Type::Char) &&
      (from->kind == Type::Int || from->kind == Type::Short || from->kind == Type::Char || from->kind == Type::Byte)) {
    auto k = constant(*e);
    if (k && (k->kind == Constant::Int || k->kind == Constant::Char)) return fits(k->i, to->kind);
  }
  return false;
}

void Checker::require(Expr& e, const Type* to, const std::string& context) {
  if (e.t && e.t->kind == Type::Null && to->kind == Type::Boxed) {
    d_.error(e.pos, "null as " + to->a() + ": the port keeps " + to->java() + " values as plain " + to->elem->java() +
                        "s, which cannot be null; use a separate boolean (or containsKey() for a map)");
    return;
  }
  if (!e.t || e.t->isError() || to->isError() || assignable(e.t, to, &e)) return;
  std::string hint;
  if (e.t->isFloating() && to->isIntegral()) hint = ": write int(...) to drop the fraction";
  else if (e.t->kind == Type::Double && to->kind == Type::Float) hint = ": write (float) ... (or leave the d off the number)";
  else if (e.t->isNumeric() && to->kind == Type::String) hint = ": write str(...) or \"\" + ...";
  else if (e.t->kind == Type::String && to->isNumeric()) hint = std::string(": write ") + (to->isIntegral() ? "int(...)" : "float(...)");
  else if (e.t->kind == Type::Long && to->kind == Type::Int) hint = ": write (int) ...";
  d_.error(e.pos, context + " is " + e.t->a() + ", and " + to->a() + " is needed" + hint);
}

const Type* Checker::promote(const Type* a, const Type* b) const {
  a = T.unboxed(a);
  b = T.unboxed(b);
  if (a->kind == Type::Double || b->kind == Type::Double) return T.prim(Type::Double);
  if (a->kind == Type::Float || b->kind == Type::Float) return T.prim(Type::Float);
  if (a->kind == Type::Long || b->kind == Type::Long) return T.prim(Type::Long);
  return T.prim(Type::Int);
}

// ---- constants (JLS 15.29), with Java's arithmetic ----------------------------------------------------
namespace {
Type::Kind promotedKind(const Type* a, const Type* b) {
  auto k = [](const Type* t) { return t->kind == Type::Boxed ? t->elem->kind : t->kind; };
  Type::Kind x = k(a), y = k(b);
  if (x == Type::Double || y == Type::Double) return Type::Double;
  if (x == Type::Float || y == Type::Float) return Type::Float;
  if (x == Type::Long || y == Type::Long) return Type::Long;
  return Type::Int;
}
}  // namespace

std::optional<Constant> Checker::constant(const Expr& e) const { return constantOf(e); }

std::optional<Constant> constantOf(const Expr& e) {
  auto num = [](const Constant& k) { return k.kind == Constant::Float || k.kind == Constant::Double ? k.d : double(k.i); };
  switch (e.kind) {
    case EK::Literal: {
      Constant k;
      switch (e.lit) {
        case Lit::Int: case Lit::Long: {
          std::string t = e.text;
          t.erase(std::remove(t.begin(), t.end(), '_'), t.end());
          if (!t.empty() && (t.back() == 'L' || t.back() == 'l')) t.pop_back();
          int base = 10;
          std::size_t skip = 0;
          if (t.size() > 1 && t[0] == '0' && (t[1] == 'x' || t[1] == 'X')) base = 16, skip = 2;
          else if (t.size() > 1 && t[0] == '0' && (t[1] == 'b' || t[1] == 'B')) base = 2, skip = 2;
          else if (t.size() > 1 && t[0] == '0') base = 8, skip = 1;
          unsigned long long v = std::strtoull(t.c_str() + skip, nullptr, base);
          k.kind = e.lit == Lit::Int ? Constant::Int : Constant::Long;
          k.i = e.lit == Lit::Int ? long(std::int32_t(std::uint32_t(v))) : long(v);
          if (e.lit == Lit::Int && base == 10 && v == 2147483648ULL) k.i = 2147483648L;  // only under unary minus
          return k;
        }
        case Lit::Float: k.kind = Constant::Float; k.d = double(std::strtof(e.text.c_str(), nullptr)); return k;
        case Lit::Double: k.kind = Constant::Double; k.d = std::strtod(e.text.c_str(), nullptr); return k;
        case Lit::Char: k.kind = Constant::Char; k.i = std::stol(e.value); return k;
        case Lit::Bool: k.kind = Constant::Bool; k.i = e.text == "true"; return k;
        case Lit::String: k.kind = Constant::String; k.s = e.value; return k;
        case Lit::Color: k.kind = Constant::Int; k.i = long(std::int32_t(std::uint32_t(std::stoul(e.value)))); return k;
        case Lit::Null: return std::nullopt;
      }
      return std::nullopt;
    }
    case EK::Name: case EK::Field:
      if (e.var && e.var->constant) return e.var->constant;
      return std::nullopt;
    case EK::Unary: {
      auto a = constantOf(*e.kids[0]);
      if (!a) return std::nullopt;
      Constant k = *a;
      if (k.kind == Constant::Char) k.kind = Constant::Int;
      if (e.text == "-") {
        if (k.kind == Constant::Int) k.i = long(std::int32_t(std::uint32_t(0) - std::uint32_t(k.i)));
        else if (k.kind == Constant::Long) k.i = long(std::uint64_t(0) - std::uint64_t(k.i));
        else if (k.kind == Constant::Float) k.d = double(-float(k.d));
        else if (k.kind == Constant::Double) k.d = -k.d;
        else return std::nullopt;
      } else if (e.text == "~") {
        if (k.kind != Constant::Int && k.kind != Constant::Long) return std::nullopt;
        k.i = k.kind == Constant::Int ? long(~std::int32_t(k.i)) : ~k.i;
      } else if (e.text == "!") {
        if (k.kind != Constant::Bool) return std::nullopt;
        k.i = !k.i;
      } else if (k.kind == Constant::Bool || k.kind == Constant::String) {
        return std::nullopt;
      }
      return k;
    }
    case EK::Cast: {
      auto a = constantOf(*e.kids[0]);
      if (!a || !e.t) return std::nullopt;
      Constant k;
      double v = num(*a);
      bool fromFloat = a->kind == Constant::Float || a->kind == Constant::Double;
      switch (e.t->kind) {
        case Type::Int: k.kind = Constant::Int; k.i = fromFloat ? (std::isnan(v) ? 0 : long(std::max(-2147483648.0, std::min(2147483647.0, std::trunc(v))))) : long(std::int32_t(a->i)); return k;
        case Type::Long: k.kind = Constant::Long; k.i = fromFloat ? long(std::trunc(v)) : a->i; return k;
        case Type::Char: k.kind = Constant::Char; k.i = long(std::uint16_t(fromFloat ? long(v) : a->i)); return k;
        case Type::Byte: k.kind = Constant::Int; k.i = long(std::int8_t(fromFloat ? long(v) : a->i)); return k;
        case Type::Short: k.kind = Constant::Int; k.i = long(std::int16_t(fromFloat ? long(v) : a->i)); return k;
        case Type::Float: k.kind = Constant::Float; k.d = double(float(v)); return k;
        case Type::Double: k.kind = Constant::Double; k.d = v; return k;
        case Type::String: if (a->kind == Constant::String) return a; return std::nullopt;
        case Type::Boolean: if (a->kind == Constant::Bool) return a; return std::nullopt;
        default: return std::nullopt;
      }
    }
    case EK::Binary: {
      auto a = constantOf(*e.kids[0]), b = constantOf(*e.kids[1]);
      if (!a || !b || !e.t) return std::nullopt;
      Constant k;
      const std::string& op = e.text;
      if (e.t->kind == Type::String) return std::nullopt;  // folded by the compiler anyway
      if (a->kind == Constant::Bool && b->kind == Constant::Bool) {
        k.kind = Constant::Bool;
        if (op == "&&" || op == "&") k.i = a->i && b->i;
        else if (op == "||" || op == "|") k.i = a->i || b->i;
        else if (op == "^" || op == "!=") k.i = a->i != b->i;
        else if (op == "==") k.i = a->i == b->i;
        else return std::nullopt;
        return k;
      }
      if (a->kind == Constant::Bool || b->kind == Constant::Bool || a->kind == Constant::String || b->kind == Constant::String)
        return std::nullopt;
      Type::Kind pk = e.t->kind == Type::Boolean ? promotedKind(e.kids[0]->t, e.kids[1]->t) : e.t->kind;
      if (op == "<<" || op == ">>" || op == ">>>") pk = e.t->kind;
      bool cmp = op == "<" || op == ">" || op == "<=" || op == ">=" || op == "==" || op == "!=";
      if (pk == Type::Float || pk == Type::Double) {
        double x = num(*a), y = num(*b), r;
        if (pk == Type::Float) x = double(float(x)), y = double(float(y));
        if (cmp) {
          k.kind = Constant::Bool;
          k.i = op == "<" ? x < y : op == ">" ? x > y : op == "<=" ? x <= y : op == ">=" ? x >= y : op == "==" ? x == y : x != y;
          return k;
        }
        if (op == "+") r = x + y;
        else if (op == "-") r = x - y;
        else if (op == "*") r = x * y;
        else if (op == "/") r = x / y;
        else if (op == "%") r = std::fmod(x, y);
        else return std::nullopt;
        if (pk == Type::Float) {
          float fx = float(x), fy = float(y), fr;
          fr = op == "+" ? fx + fy : op == "-" ? fx - fy : op == "*" ? fx * fy : op == "/" ? fx / fy : std::fmod(fx, fy);
          r = double(fr);
        }
        k.kind = pk == Type::Float ? Constant::Float : Constant::Double;
        k.d = r;
        return k;
      }
      bool isLong = pk == Type::Long;
      auto wrap = [&](std::uint64_t v) { return isLong ? long(v) : long(std::int32_t(std::uint32_t(v))); };
      std::uint64_t x = std::uint64_t(a->i), y = std::uint64_t(b->i);
      long sx = a->i, sy = b->i;
      if (!isLong) sx = long(std::int32_t(sx)), sy = long(std::int32_t(sy));
      if (cmp) {
        k.kind = Constant::Bool;
        k.i = op == "<" ? sx < sy : op == ">" ? sx > sy : op == "<=" ? sx <= sy : op == ">=" ? sx >= sy : op == "==" ? sx == sy : sx != sy;
        return k;
      }
      k.kind = isLong ? Constant::Long : Constant::Int;
      int mask = isLong ? 63 : 31;
      if (op == "+") k.i = wrap(x + y);
      else if (op == "-") k.i = wrap(x - y);
      else if (op == "*") k.i = wrap(x * y);
      else if (op == "/" || op == "%") {
        if (sy == 0) return std::nullopt;  // ArithmeticException at run time: not a constant
        if (sy == -1) k.i = op == "/" ? wrap(std::uint64_t(0) - std::uint64_t(sx)) : 0;
        else k.i = op == "/" ? sx / sy : sx % sy;
      } else if (op == "&") k.i = wrap(x & y);
      else if (op == "|") k.i = wrap(x | y);
      else if (op == "^") k.i = wrap(x ^ y);
      else if (op == "<<") k.i = wrap(x << (sy & mask));
      else if (op == ">>") k.i = isLong ? sx >> (sy & mask) : long(std::int32_t(sx) >> (sy & mask));
      else if (op == ">>>") k.i = isLong ? long(x >> (sy & mask)) : long(std::int32_t(std::uint32_t(x) >> (sy & mask)));
      else return std::nullopt;
      return k;
    }
    case EK::Cond: {
      auto c = constantOf(*e.kids[0]);
      if (!c || c->kind != Constant::Bool) return std::nullopt;
      auto a = constantOf(*e.kids[1]), b = constantOf(*e.kids[2]);
      if (!a || !b) return std::nullopt;
      return c->i ? a : b;
    }
    default: return std::nullopt;
  }
}

// ---- operators ---------------------------------------------------------------------------------------
bool Checker::isVariable(const Expr& e) const {
  if (e.kind == EK::Name || e.kind == EK::Field) return e.var != nullptr;
  return e.kind == EK::Index;
}

void Checker::checkWritable(Expr& e, Ctx& c) {
  (void)c;
  if (!isVariable(e)) {
    if (e.t && !e.t->isError()) d_.error(e.pos, "only a variable, a field or an array element can be assigned");
    return;
  }
  if (e.var && e.var->kind == Var::Api)
    d_.error(e.pos, e.var->name + " is Processing's own" + (e.var->isFinal ? " constant" : " variable") + ": the sketch cannot set it");
  else if (e.var && e.var->isFinal)
    d_.error(e.pos, e.var->name + " is final: it cannot be assigned again");
  if (e.kind == EK::Field && e.kids[0]->t && e.kids[0]->t->kind == Type::Array)
    d_.error(e.pos, "an array's length cannot be assigned");
}

const Type* Checker::unary(Expr& e, Ctx& c) {
  Expr& k = *e.kids[0];
  if (e.text == "-" && k.kind == EK::Literal && k.lit == Lit::Int && k.text == "2147483648") k.value = "negated";
  const Type* a = T.unboxed(expr(k, c));
  if (a->isError()) return a;
  if (e.kind == EK::PreIncDec || e.kind == EK::PostIncDec) {
    checkWritable(*e.kids[0], c);
    if (!a->isNumeric()) return fail(e.pos, e.text + " on a " + a->java());
    return e.kids[0]->t;
  }
  if (e.text == "!") {
    if (a->kind != Type::Boolean) return fail(e.pos, "! needs a boolean, and this is " + a->a());
    return a;
  }
  if (!a->isNumeric()) return fail(e.pos, e.text + " needs a number, and this is " + a->a());
  if (e.text == "~" && !a->isIntegral()) return fail(e.pos, "~ needs an integer, and this is " + a->a());
  return promote(a, T.prim(Type::Int));
}

const Type* Checker::binary(Expr& e, Ctx& c) {
  const Type* a = expr(*e.kids[0], c);
  const Type* b = expr(*e.kids[1], c);
  if (a->isError() || b->isError()) return T.error();
  const std::string& op = e.text;
  if (op == "+" && (a->kind == Type::String || b->kind == Type::String)) {
    if (a->kind == Type::Void || b->kind == Type::Void) return fail(e.pos, "a function that returns nothing (void) in a + of text");
    return T.prim(Type::String);
  }
  const Type *ua = T.unboxed(a), *ub = T.unboxed(b);
  if (op == "&&" || op == "||") {
    if (ua->kind != Type::Boolean || ub->kind != Type::Boolean)
      return fail(e.pos, op + " joins two booleans, and here is " + (ua->kind != Type::Boolean ? ua : ub)->a());
    return T.prim(Type::Boolean);
  }
  if (op == "==" || op == "!=") {
    if (ua->isNumeric() && ub->isNumeric() && (a->isPrimitive() || b->isPrimitive())) return T.prim(Type::Boolean);
    if (ua->kind == Type::Boolean && ub->kind == Type::Boolean && (a->isPrimitive() || b->isPrimitive())) return T.prim(Type::Boolean);
    if (a->isReference() && b->isReference()) {
      if ((a->kind == Type::Boxed && b->kind == Type::Null) || (b->kind == Type::Boxed && a->kind == Type::Null))
        return fail(e.pos, op + " null on " + (a->kind == Type::Boxed ? a : b)->a() + ": the port keeps these as plain numbers, "
                               "never null (a map's get() of a missing key stops the sketch): test map.containsKey(key) first");
      if (a->kind == Type::Null || b->kind == Type::Null) return T.prim(Type::Boolean);
      if (a->kind == Type::String && b->kind == Type::String)
        return fail(e.pos, op + " on two Strings compares which objects they are, not their text, and the answer depends on "
                               "how Java stored them: write a.equals(b)" + std::string(op == "!=" ? " (with !)" : ""));
      if (a->kind == Type::Boxed || b->kind == Type::Boxed)
        return fail(e.pos, op + " on two " + a->java() + " objects compares identities (Java keeps only small values "
                               "unique): compare their values, as in a.intValue() == b, or store them as " + ua->java());
      if (!isSubtype(a, b) && !isSubtype(b, a) && !(a->kind == Type::Class && b->kind == Type::Class &&
                                                    (a->cls->isInterface || b->cls->isInterface)))
        return fail(e.pos, a->a() + " and a " + b->java() + " can never be the same object");
      return T.prim(Type::Boolean);
    }
    return fail(e.pos, "cannot compare a " + a->java() + " with a " + b->java() + " using " + op);
  }
  if (op == "&" || op == "|" || op == "^") {
    if (ua->kind == Type::Boolean && ub->kind == Type::Boolean) return T.prim(Type::Boolean);
    if (ua->isIntegral() && ub->isIntegral()) return promote(ua, ub);
    return fail(e.pos, op + " needs two integers or two booleans, and here are a " + a->java() + " and a " + b->java());
  }
  if (!ua->isNumeric() || !ub->isNumeric()) {
    const Type* bad = !ua->isNumeric() ? a : b;
    std::string hint = bad->kind == Type::String ? " (only + joins text)" : "";
    return fail(e.pos, op + " needs numbers, and here is " + bad->a() + hint);
  }
  if (op == "<<" || op == ">>" || op == ">>>") {
    if (!ua->isIntegral() || !ub->isIntegral()) return fail(e.pos, op + " shifts an integer by an integer");
    return promote(ua, T.prim(Type::Int));
  }
  if (op == "<" || op == ">" || op == "<=" || op == ">=") return T.prim(Type::Boolean);
  return promote(ua, ub);
}

const Type* Checker::assign(Expr& e, Ctx& c) {
  Expr& lhs = *e.kids[0];
  const Type* lt = expr(lhs, c);
  if (lhs.var && lhs.var->kind == Var::Local) {
  }
  if (e.text == "=") {
    if (e.kids[1]->kind == EK::ArrayLit) return fail(e.kids[1]->pos, "{ ... } after =: write new " + lt->java() + " { ... }");
    expr(*e.kids[1], c, lt);
    checkWritable(lhs, c);
    require(*e.kids[1], lt, "the value assigned");
    return lt;
  }
  const Type* rt = expr(*e.kids[1], c);
  checkWritable(lhs, c);
  if (lt->isError() || rt->isError()) return T.error();
  std::string op = e.text.substr(0, e.text.size() - 1);
  const Type *ul = T.unboxed(lt), *ur = T.unboxed(rt);
  if (op == "+" && lt->kind == Type::String) {
    if (rt->kind == Type::Void) return fail(e.kids[1]->pos, "this returns nothing (void)");
    return lt;
  }
  if (op == "&" || op == "|" || op == "^") {
    if ((ul->kind == Type::Boolean && ur->kind == Type::Boolean) || (ul->isIntegral() && ur->isIntegral())) return lt;
    return fail(e.pos, e.text + " needs two integers or two booleans");
  }
  if (!ul->isNumeric() || !ur->isNumeric()) return fail(e.pos, e.text + " needs numbers, and here are a " + lt->java() + " and a " + rt->java());
  if ((op == "<<" || op == ">>" || op == ">>>") && (!ul->isIntegral() || !ur->isIntegral()))
    return fail(e.pos, e.text + " shifts an integer by an integer");
  return lt;  // compound assignment narrows back to the variable's type (JLS 15.26.2)
}

const Type* Checker::cast(Expr& e, Ctx& c) {
  const Type* to = resolveType(e.type);
  const Type* from = expr(*e.kids[0], c, to);
  if (to->isError() || from->isError()) return T.error();
  const Type* uf = T.unboxed(from);
  if (to->isPrimitive()) {
    if (to->kind == Type::Boolean) {
      if (uf->kind != Type::Boolean) return fail(e.pos, "(boolean) of a " + from->java() + ": compare instead, as x != 0");
      return to;
    }
    if (uf->isNumeric()) return to;
    if (from->kind == Type::String) return fail(e.pos, "(" + to->java() + ") of a String: write " + (to->isIntegral() ? "int(s)" : "float(s)"));
    return fail(e.pos, "cannot cast a " + from->java() + " to " + to->java());
  }
  if (to->kind == Type::Boxed && from->isPrimitive()) {
    if (from->kind != to->elem->kind) return fail(e.pos, "cannot cast a " + from->java() + " to " + to->java());
    return to;
  }
  if (from->isPrimitive()) {
    if (to->kind == Type::String) return fail(e.pos, "(String) of a " + from->java() + ": write str(x) or \"\" + x");
    return fail(e.pos, "cannot cast a " + from->java() + " to " + to->java());
  }
  if (isSubtype(from, to) || isSubtype(to, from)) return to;
  if (to->kind == Type::Class && from->kind == Type::Class && (to->cls->isInterface || from->cls->isInterface)) return to;
  return fail(e.pos, from->a() + " can never be a " + to->java());
}

const Type* Checker::literal(Expr& e) {
  switch (e.lit) {
    case Lit::Int: {
      auto k = constant(e);
      std::string t = e.text;
      if (k && k->i == 2147483648L) {
        if (e.value == "negated") return T.prim(Type::Int);
        return fail(e.pos, "2147483648 is too large for an int (only -2147483648 can be written): add L for a long");
      }
      unsigned long long v = 0;
      t.erase(std::remove(t.begin(), t.end(), '_'), t.end());
      bool hex = t.size() > 1 && (t[1] == 'x' || t[1] == 'X' || t[1] == 'b' || t[1] == 'B' || t[0] == '0');
      v = std::strtoull(t.c_str() + (t.size() > 1 && (t[1] == 'x' || t[1] == 'X' || t[1] == 'b' || t[1] == 'B') ? 2 : 0),
                        nullptr, t.size() > 1 && (t[1] == 'x' || t[1] == 'X') ? 16 : t.size() > 1 && (t[1] == 'b' || t[1] == 'B') ? 2 : t[0] == '0' ? 8 : 10);
      if ((hex && v > 0xFFFFFFFFULL) || (!hex && v > 2147483647ULL))
        return fail(e.pos, "the number " + e.text + " is too large for an int: add L for a long (" + e.text + "L)");
      return T.prim(Type::Int);
    }
    case Lit::Long: return T.prim(Type::Long);
    case Lit::Float: {
      float f = std::strtof(e.text.c_str(), nullptr);
      if (std::isinf(f)) return fail(e.pos, "the number " + e.text + " is too large for a float (add d for a double)");
      return T.prim(Type::Float);
    }
    case Lit::Double: return T.prim(Type::Double);
    case Lit::Char: return T.prim(Type::Char);
    case Lit::String: return T.prim(Type::String);
    case Lit::Bool: return T.prim(Type::Boolean);
    case Lit::Null: return T.prim(Type::Null);
    case Lit::Color: return T.color();
  }
  return T.error();
}

const Type* Checker::expr(Expr& e, Ctx& c, const Type* expected) {
  const Type* t = T.error();
  switch (e.kind) {
    case EK::Literal: t = literal(e); break;
    case EK::Name: t = name(e, c); break;
    case EK::Field: t = field(e, c); break;
    case EK::Call: t = call(e, c); break;
    case EK::New: t = newObject(e, c, expected); break;
    case EK::NewArray: t = newArray(e, c); break;
    case EK::ArrayLit:
      t = fail(e.pos, "{ ... } here: write new int[] { ... } (with the element type)");
      break;
    case EK::Index: {
      allowedUse_.insert(e.kids[0].get());  // pixels[i]
      const Type* a = expr(*e.kids[0], c);
      const Type* i = T.unboxed(expr(*e.kids[1], c));
      if (a->isError()) break;
      if (a->kind != Type::Array) {
        t = fail(e.pos, "[ ] on a " + a->java() + (a->kind == Type::Lib || a->kind == Type::String ? ": use .get(i) (or .charAt(i))" : ": only an array has elements"));
        break;
      }
      if (!i->isError() && !(i->isIntegral() && i->kind != Type::Long))
        d_.error(e.kids[1]->pos, "an index is an int, not a " + i->java() + (i->isFloating() ? ": write int(...)" : ""));
      t = a->elem;
      break;
    }
    case EK::Unary: case EK::PreIncDec: case EK::PostIncDec: t = unary(e, c); break;
    case EK::Binary: t = binary(e, c); break;
    case EK::Assign: t = assign(e, c); break;
    case EK::Cond: {
      const Type* k = T.unboxed(expr(*e.kids[0], c));
      if (!k->isError() && k->kind != Type::Boolean) d_.error(e.kids[0]->pos, "the condition before ? is " + k->a() + ", not a boolean");
      const Type* a = expr(*e.kids[1], c, expected);
      const Type* b = expr(*e.kids[2], c, expected);
      if (a->isError() || b->isError()) break;
      const Type *ua = T.unboxed(a), *ub = T.unboxed(b);
      if (a == b) t = a;
      else if (ua->isNumeric() && ub->isNumeric()) {
        // JLS 15.25: a constant int that fits the other side's byte/short/char keeps that type
        if ((ua->kind == Type::Char || ua->kind == Type::Byte || ua->kind == Type::Short) && ub->kind == Type::Int && assignable(b, ua, e.kids[2].get())) t = ua;
        else if ((ub->kind == Type::Char || ub->kind == Type::Byte || ub->kind == Type::Short) && ua->kind == Type::Int && assignable(a, ub, e.kids[1].get())) t = ub;
        else t = promote(ua, ub);
      } else if (ua->kind == Type::Boolean && ub->kind == Type::Boolean) t = T.prim(Type::Boolean);
      else if (a->kind == Type::Null && b->isReference()) t = b;
      else if (b->kind == Type::Null && a->isReference()) t = a;
      else if (isSubtype(a, b)) t = b;
      else if (isSubtype(b, a)) t = a;
      else t = fail(e.pos, "the two sides of ? : are a " + a->java() + " and a " + b->java() + ": make them one type");
      break;
    }
    case EK::Cast: t = cast(e, c); break;
    case EK::InstanceOf: {
      const Type* a = expr(*e.kids[0], c);
      const Type* to = resolveType(e.type);
      if (!a->isError() && !to->isError()) {
        if (!a->isReference() || !to->isReference()) d_.error(e.pos, "instanceof tests an object's class");
        else if (to->kind == Type::Lib && !to->args.empty()) d_.error(e.pos, "instanceof " + to->java() + ": Java cannot test type arguments");
      }
      t = T.prim(Type::Boolean);
      break;
    }
    case EK::This:
      if (!c.cls) t = fail(e.pos, "this outside a class's method: the sketch itself has no value in the C++ port");
      else if (c.isStatic) t = fail(e.pos, "this in a static method");
      else t = T.cls(c.cls);
      if (c.isCtor && c.func) c.func->thisEscapes = true;  // refined by the emitter: `this.x` does not escape
      break;
    case EK::Super: t = fail(e.pos, "super is used as super.method() or super(...)"); break;
  }
  e.t = t;
  return t;
}

}  // namespace pde2cpp
