// check_expr.cpp - expressions: names, members, calls (javac's overload choice), new, arrays,
// operators with Java's promotions, assignments with Java's conversions, casts, constants.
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

// ---- names -------------------------------------------------------------------------------------------
Var* Checker::lookupLocal(const std::string& n, Ctx& c) const {
  for (auto it = c.scopes.rbegin(); it != c.scopes.rend(); ++it)
    if (auto f = it->find(n); f != it->end()) return f->second;
  return nullptr;
}

Var* Checker::lookupField(ClassInfo* cls, const std::string& n) const {
  for (ClassInfo* k = cls; k; k = k->base) {
    for (Var* v : k->fields)
      if (v->name == n) return v;
    for (ClassInfo* i : k->interfaces)
      if (Var* v = lookupField(i, n)) return v;
  }
  return nullptr;
}

void Checker::collectMethods(ClassInfo* cls, const std::string& n, std::vector<Func*>& out) const {
  for (Func* f : cls->methods)
    if (f->name == n && std::find_if(out.begin(), out.end(), [&](Func* g) { return g->params == f->params; }) == out.end())
      out.push_back(f);  // an override hides what it overrides
  if (cls->base) collectMethods(cls->base, n, out);
  for (ClassInfo* i : cls->interfaces) collectMethods(i, n, out);
}

const Type* Checker::name(Expr& e, Ctx& c) {
  const std::string& n = e.text;
  if (c.names) c.names->insert(n);
  if (Var* v = lookupLocal(n, c)) {
    e.var = v;
    return v->type;
  }
  if (c.cls) {
    if (Var* v = lookupField(c.cls, n)) {
      if (c.isStatic && !v->isStatic)
        return fail(e.pos, "the field " + n + " belongs to each " + c.cls->name + " object; a static method has none (make the method not static)");
      e.var = v;
      return v->type;
    }
    for (ClassDecl* o = c.cls->decl->outer; o; o = o->outer)
      if (o->info && lookupField(o->info, n))
        return fail(e.pos, n + " is a field of the enclosing class " + o->name +
                               ": a class inside a class cannot use it in the C++ port; pass it in, or move the class to the top level");
  }
  if (!m_.sketch.staticMode)
    for (Var* v : m_.globals)
      if (v->name == n) {
        if (c.cls && c.isStatic && !v->isStatic)
          return fail(e.pos, "the sketch's variable " + n + " in a static method: remove static from the method");
        e.var = v;
        return v->type;
      }
  if (auto it = m_.apiVars.find(n); it != m_.apiVars.end()) {
    e.var = it->second;
    if (it->second->api->missing) return fail(e.pos, n + " is Processing's, but not in this runtime yet");
    // Java's renderer names are Strings ("processing.opengl.PGraphics3D"); processing.h's are
    // numbers, so anywhere but in size() the port would print or compare something else.
    if (it->second->api->kind == LibEntry::Constant && it->second->api->ret == "String" && !allowedUse_.count(&e))
      return fail(e.pos, n + " names a renderer: the C++ port takes it only as size()'s third argument, size(w, h, " + n + ")");
    if (n == "pixels" && !allowedUse_.count(&e))
      return fail(e.pos, "pixels as a whole array: the C++ port has pixels[i] and pixels.length (copy it element by element)");
    return it->second->type;
  }
  if (auto it = m_.classByName.find(n); it != m_.classByName.end()) {
    e.staticRef = true;
    e.cls = it->second;
    return T.cls(it->second);
  }
  if (const LibClass* l = libClass(n == "String" ? "String.static" : n); l && (l->isStatic || l->typeParams.empty())) {
    e.staticRef = true;  // Math.PI, Integer.parseInt(s), PVector.sub(a, b)
    return T.lib(l);
  }
  if (m_.sketchFuncs.count(n) || m_.apiFuncs.count(n)) return fail(e.pos, n + " is a function: call it as " + n + "(...)");
  if (n == "pixels") return fail(e.pos, "pixels[] is not in this runtime yet");
  if (m_.sketch.staticMode && c.cls)
    for (const auto& s : m_.sketch.statements)
      if (s->kind == SK::Local)
        for (const Declarator& d : s->decl.vars)
          if (d.name == n)
            return fail(e.pos, n + " is a variable of the sketch's static-mode code (setup()'s): a class cannot see it; "
                               "make the sketch active (put the code in void setup() { ... }) so that " + n + " is a field");
  return fail(e.pos, "unknown name " + n + " (not a variable, field or constant here)");
}

const Type* Checker::field(Expr& e, Ctx& c) {
  Expr& r = *e.kids[0];
  if (e.text == "length") allowedUse_.insert(&r);  // pixels.length
  // this.x: not `this` handed to other code
  const Type* rt = r.kind == EK::This && c.cls && !c.isStatic ? (r.t = T.cls(c.cls)) : expr(r, c);
  if (rt->isError()) return rt;
  const std::string& n = e.text;
  if (r.staticRef) {
    if (rt->kind == Type::Class) {
      for (ClassInfo* k = rt->cls; k; k = k->base)
        for (Var* v : k->fields)
          if (v->name == n) {
            if (!v->isStatic) return fail(e.pos, n + " belongs to each " + rt->cls->name + " object: use an object, not the class");
            e.var = v;
            return v->type;
          }
      return fail(e.pos, rt->cls->name + " has no static field " + n);
    }
    for (const LibEntry& m : rt->lib->members)
      if (m.kind == LibEntry::StaticField && m.name == n) {
        m_.vars.emplace_back();
        Var* v = &m_.vars.back();
        v->kind = Var::Api;
        v->name = n;
        v->cpp = m.cpp.empty() ? n : m.cpp;
        v->type = specType(m.ret, {});
        v->api = &m;
        v->isFinal = true;
        v->isStatic = true;
        if (n == "MAX_VALUE" || n == "MIN_VALUE") {
          Constant k;
          if (v->type->kind == Type::Int) k.kind = Constant::Int, k.i = n == "MAX_VALUE" ? 2147483647L : -2147483648L;
          if (v->type->kind == Type::Int) v->constant = k;
        }
        e.var = v;
        return v->type;
      }
    return fail(e.pos, rt->java() + " has no field " + n);
  }
  if (rt->kind == Type::Array) {
    if (n == "length") return T.prim(Type::Int);
    return fail(e.pos, "an array has only .length, not ." + n);
  }
  if (rt->kind == Type::Class) {
    if (Var* v = lookupField(rt->cls, n)) {
      e.var = v;
      return v->type;
    }
    return fail(e.pos, rt->cls->name + " has no field " + n);
  }
  if (rt->kind == Type::Lib) {
    for (const LibEntry& m : rt->lib->members)
      if (m.kind == LibEntry::Field && m.name == n) {
        auto key = std::make_pair(&m, rt);
        auto it = libVars_.find(key);
        if (it == libVars_.end()) {
          m_.vars.emplace_back();
          Var* v = &m_.vars.back();
          v->kind = Var::Field;
          v->name = n;
          v->cpp = m.cpp.empty() ? n : m.cpp;
          v->type = specType(m.ret, substOf(rt));
          it = libVars_.emplace(key, v).first;
        }
        e.var = it->second;
        return it->second->type;
      }
  }
  if (rt->kind == Type::String && n == "length") return fail(e.pos, "a String's length is a method: write .length()");
  if (rt->isPrimitive()) return fail(e.pos, rt->a() + " has no fields (." + n + ")");
  return fail(e.pos, rt->java() + " has no field " + n);
}

// ---- calls ---------------------------------------------------------------------------------------------
std::vector<Expr*> Checker::args(Expr& e, Ctx& c, std::size_t first) {
  std::vector<Expr*> out;
  for (std::size_t i = first; i < e.kids.size(); i++) {
    expr(*e.kids[i], c);
    out.push_back(e.kids[i].get());
  }
  return out;
}

// javac's choice (JLS 15.12.2): applicable without boxing, else with it; then the most specific.
Func* Checker::choose(std::vector<Func*> cands, std::vector<Expr*>& args, Pos at, const std::string& what) {
  for (Expr* a : args)
    if (a->t->isError()) return nullptr;
  std::vector<Func*> ok;
  for (int phase = 1; phase <= 2 && ok.empty(); phase++)
    for (Func* f : cands) {
      if (f->params.size() != args.size()) continue;
      bool all = true;
      for (std::size_t i = 0; i < args.size() && all; i++) {
        const Type *from = args[i]->t, *to = f->params[i];
        all = phase == 1 ? (widensTo(from, to) || to->isError()) : assignable(from, to, nullptr) || to->isError();
      }
      if (all) ok.push_back(f);
    }
  auto sig = [&](const std::vector<const Type*>& ps) {
    std::string s = "(";
    for (std::size_t i = 0; i < ps.size(); i++) s += (i ? ", " : "") + ps[i]->java();
    return s + ")";
  };
  if (ok.empty()) {
    std::vector<const Type*> given;
    for (Expr* a : args) given.push_back(a->t);
    std::string msg = "no " + what + sig(given);
    bool missingOnly = !cands.empty();
    for (Func* f : cands) missingOnly = missingOnly && f->api && f->api->missing;
    if (missingOnly) {
      d_.error(at, what + "() is Processing's, but not in this runtime yet");
      return nullptr;
    }
    if (!cands.empty()) {
      msg += "; there is ";
      for (std::size_t i = 0; i < cands.size() && i < 6; i++) msg += (i ? ", " : "") + what + sig(cands[i]->params);
      for (std::size_t i = 0; i < args.size(); i++)
        if (args[i]->t->isFloating())
          for (Func* f : cands)
            if (f->params.size() == args.size() && f->params[i]->isIntegral()) {
              msg += " (an int is needed where a " + args[i]->t->java() + " is given: int(...) drops the fraction)";
              i = args.size();
              break;
            }
    }
    d_.error(at, msg);
    return nullptr;
  }
  auto moreSpecific = [](Func* a, Func* b) {
    for (std::size_t i = 0; i < a->params.size(); i++)
      if (!widensTo(a->params[i], b->params[i])) return false;
    return true;
  };
  std::vector<Func*> best;
  for (Func* f : ok) {
    bool maximal = true;
    for (Func* g : ok)
      if (g != f && moreSpecific(g, f) && !moreSpecific(f, g)) maximal = false;
    if (maximal) best.push_back(f);
  }
  if (best.size() > 1) {
    // an override and what it overrides are one method
    std::vector<Func*> distinct;
    for (Func* f : best)
      if (std::find_if(distinct.begin(), distinct.end(), [&](Func* g) { return g->params == f->params; }) == distinct.end())
        distinct.push_back(f);
    if (distinct.size() > 1) {
      d_.error(at, "the call " + what + "(...) is ambiguous: it fits " + what + sig(best[0]->params) + " and " + what +
                       sig(best[1]->params) + " alike; cast an argument to pick one");
      return nullptr;
    }
  }
  Func* f = best[0];
  if (f->api && f->api->missing) {
    d_.error(at, what + "() is Processing's, but not in this runtime yet");
    return nullptr;
  }
  return f;
}

const Type* Checker::call(Expr& e, Ctx& c) {
  bool handled = false;
  const Type* special = specialCall(e, c, handled);
  if (handled) return special;
  Expr* recv = e.kids[0].get();
  std::vector<Func*> cands;
  std::string what = e.text;
  if (!recv && e.text == "size" && e.kids.size() == 4) allowedUse_.insert(e.kids[3].get());
  if (c.names) c.names->insert(e.text);
  if (c.calls && !recv) c.calls->insert(e.text);
  if (!recv) {
    if (e.text == "this" || e.text == "super") {
      if (!c.isCtor) return fail(e.pos, e.text + "(...) calls a constructor: only a constructor's first statement can");
      ClassInfo* target = e.text == "this" ? c.cls : c.cls->base;
      if (!target) return fail(e.pos, "super(...) in " + c.cls->name + ", which extends no class");
      cands = target->ctors;
      what = target->name;
    } else if (c.cls) {
      collectMethods(c.cls, e.text, cands);
      if (cands.empty())
        for (ClassDecl* o = c.cls->decl->outer; o; o = o->outer)
          if (o->info) {
            std::vector<Func*> outer;
            collectMethods(o->info, e.text, outer);
            if (!outer.empty())
              return fail(e.pos, e.text + "() is a method of the enclosing class " + o->name +
                                     ": a class inside a class cannot call it in the C++ port; move the class to the top level");
          }
    }
    if (cands.empty() && e.text != "this" && e.text != "super") {
      for (auto [it, end] = m_.sketchFuncs.equal_range(e.text); it != end; ++it) cands.push_back(it->second);
      for (auto [it, end] = m_.apiFuncs.equal_range(e.text); it != end; ++it) {
        bool overridden = false;
        for (Func* f : cands) overridden = overridden || f->params == it->second->params;
        if (!overridden) cands.push_back(it->second);
      }
    }
    if (cands.empty()) {
      for (Var* v : m_.globals)
        if (v->name == e.text) return fail(e.pos, e.text + " is a variable, not a function");
      return fail(e.pos, "unknown function " + e.text + "(...)");
    }
  } else if (recv->kind == EK::Super) {
    if (!c.cls || !c.cls->base) return fail(e.pos, "super." + e.text + "() outside a class that extends another");
    collectMethods(c.cls->base, e.text, cands);
    recv->t = T.cls(c.cls->base);
  } else {
    const Type* rt = recv->kind == EK::This && c.cls && !c.isStatic ? (recv->t = T.cls(c.cls)) : expr(*recv, c);
    if (rt->isError()) {
      args(e, c);
      return rt;
    }
    if (recv->staticRef && rt->kind == Type::Class) {
      std::vector<Func*> all;
      collectMethods(rt->cls, e.text, all);
      for (Func* f : all)
        if (f->isStatic) cands.push_back(f);
      if (cands.empty() && !all.empty())
        return fail(e.pos, e.text + "() belongs to each " + rt->cls->name + " object: call it on an object, not the class");
      what = rt->cls->name + "." + e.text;
    } else if (rt->kind == Type::Class) {
      collectMethods(rt->cls, e.text, cands);
      if (cands.empty())
        if (const LibClass* obj = libClass("Object"))
          for (const LibEntry& m : obj->members)
            if (m.name == e.text) cands.push_back(libFunc(m, T.lib(obj), obj));
    } else if (rt->kind == Type::Lib || rt->kind == Type::String) {
      for (const LibEntry& m : rt->lib->members)
        if (m.name == e.text && (recv->staticRef ? m.kind == LibEntry::StaticMethod : m.kind == LibEntry::Method))
          cands.push_back(libFunc(m, recv->staticRef ? nullptr : rt, rt->lib));
      if (recv->staticRef) what = (rt->lib->name == "String.static" ? "String" : rt->lib->name) + "." + e.text;
    } else if (rt->kind == Type::Array) {
      if (e.text == "clone" && e.kids.size() == 1) return rt;
      return fail(e.pos, "an array has no method " + e.text + "() (it has .length)");
    } else {
      return fail(e.pos, rt->a() + " has no methods (." + e.text + "())");
    }
    if (cands.empty()) return fail(e.pos, rt->java() + " has no method " + e.text + "()");
  }
  // IntList.shuffle(this): `this` is the sketch (PApplet), which has no other use in the port:
  // the one-parameter shuffle, whose C++ ignores its argument (it takes the sketch's random()).
  if (e.text == "shuffle" && e.kids.size() == 2 && e.kids[1]->kind == EK::This && !c.cls && recv)
    for (Func* f : cands)
      if (f->params.size() == 1) {
        e.kids[1]->t = T.error();
        e.func = f;
        return f->ret;
      }
  std::vector<Expr*> as = args(e, c);
  Func* f = choose(cands, as, e.pos, what);
  if (!f) return T.error();
  e.func = f;
  if (!recv && f->owner && !f->isStatic && c.isStatic && f->kind == Func::Method)
    return fail(e.pos, e.text + "() belongs to each object: a static method cannot call it without one");
  return f->ret;
}

// Processing's functions whose Java types no single signature gives: println/print take any value
// (println(a, b) joins with spaces), int()/float()/char()/byte()/boolean() convert, and the
// array functions keep their argument's type.
const Type* Checker::specialCall(Expr& e, Ctx& c, bool& handled) {
  handled = true;
  Expr* recv = e.kids[0].get();
  const std::string& n = e.text;
  bool systemOut = recv && recv->kind == EK::Field && recv->text == "out" && recv->kids[0]->kind == EK::Name &&
                   recv->kids[0]->text == "System" && !lookupLocal("System", c);
  if (((!recv && (n == "println" || n == "print")) || (systemOut && (n == "println" || n == "print"))) &&
      !m_.sketchFuncs.count(n)) {
    std::vector<Expr*> as = args(e, c);
    for (Expr* a : as)
      if (a->t->kind == Type::Void) d_.error(a->pos, "this call returns nothing (void): there is nothing to print");
    if (systemOut && as.size() > 1) d_.error(e.pos, "System.out." + n + "() takes one value: join them with +");
    for (auto [it, end] = m_.apiFuncs.equal_range("println"); it != end; ++it) e.func = it->second;
    return T.prim(Type::Void);
  }
  if (!recv && n == "printArray" && !m_.sketchFuncs.count(n)) {
    std::vector<Expr*> as = args(e, c);
    if (as.size() != 1 || (as[0]->t->kind != Type::Array && !as[0]->t->isError()))
      d_.error(e.pos, "printArray() takes one array");
    for (auto [it, end] = m_.apiFuncs.equal_range("printArray"); it != end; ++it) e.func = it->second;
    return T.prim(Type::Void);
  }
  if (!recv && (n == "int" || n == "float" || n == "boolean" || n == "char" || n == "byte")) {
    std::vector<Expr*> as = args(e, c);
    if (as.size() != 1) return fail(e.pos, n + "() converts one value");
    const Type* a = T.unboxed(as[0]->t);
    if (a->isError()) return a;
    static const std::map<std::string, Type::Kind> to = {{"int", Type::Int}, {"float", Type::Float}, {"boolean", Type::Boolean},
                                                         {"char", Type::Char}, {"byte", Type::Byte}};
    Type::Kind k = to.at(n);
    if (a->kind == Type::Array) {
      if (n != "int" && n != "float") return fail(e.pos, n + "() of an array: convert each element in a loop");
      return T.array(T.prim(k));
    }
    bool ok = a->isNumeric() || (a->kind == Type::String && n != "char" && n != "byte") ||
              (a->kind == Type::Boolean && (n == "int" || n == "boolean"));
    if (n == "boolean" && a->isFloating()) ok = false;
    if (!ok) return fail(e.pos, n + "() cannot convert a " + a->java());
    return T.prim(k);
  }
  static const char* arrayFns[] = {"append", "shorten", "expand", "concat", "subset", "reverse", "arrayCopy", "arraycopy"};
  bool sysCopy = recv && recv->kind == EK::Name && recv->text == "System" && n == "arraycopy";
  if ((!recv || sysCopy) && std::find(std::begin(arrayFns), std::end(arrayFns), n) != std::end(arrayFns) && !m_.sketchFuncs.count(n)) {
    if (n == "arraycopy" && !sysCopy) return handled = false, nullptr;
    std::vector<Expr*> as = args(e, c);
    if (as.empty() || as[0]->t->kind != Type::Array) {
      if (!as.empty() && as[0]->t->isError()) return T.error();
      return fail(e.pos, n + "() takes an array first");
    }
    const Type* arr = as[0]->t;
    auto needInts = [&](std::size_t from) {
      for (std::size_t i = from; i < as.size(); i++) require(*as[i], T.prim(Type::Int), std::string("an argument of ") + n + "()");
    };
    if (n == "append") {
      if (as.size() != 2) return fail(e.pos, "append(array, value)");
      require(*as[1], arr->elem, "the value appended");
    } else if (n == "shorten" || n == "reverse") {
      if (as.size() != 1) return fail(e.pos, n + "(array)");
    } else if (n == "expand") {
      if (as.size() > 2) return fail(e.pos, "expand(array) or expand(array, newSize)");
      needInts(1);
    } else if (n == "concat") {
      if (as.size() != 2 || as[1]->t != arr) return fail(e.pos, "concat(a, b) joins two arrays of one type");
    } else if (n == "subset") {
      if (as.size() < 2 || as.size() > 3) return fail(e.pos, "subset(array, start) or subset(array, start, count)");
      needInts(1);
    } else {  // arrayCopy(src, dst), (src, dst, n), (src, srcPos, dst, dstPos, n)
      if (as.size() == 5) {
        if (as[2]->t != arr) return fail(e.pos, n + "(): the two arrays must have one type");
        require(*as[1], T.prim(Type::Int), "srcPosition");
        require(*as[3], T.prim(Type::Int), "dstPosition");
        require(*as[4], T.prim(Type::Int), "length");
      } else if (as.size() == 2 || as.size() == 3) {
        if (as[1]->t != arr) return fail(e.pos, n + "(): the two arrays must have one type");
        needInts(2);
      } else {
        return fail(e.pos, n + "(src, dst), (src, dst, length) or (src, srcPos, dst, dstPos, length)");
      }
      Effects w;
      return T.prim(Type::Void);
    }
    return arr;
  }
  handled = false;
  return nullptr;
}

// ---- new --------------------------------------------------------------------------------------------------
const Type* Checker::newObject(Expr& e, Ctx& c, const Type* expected) {
  TypeName tn = e.type;
  if (tn.diamond) {
    if (!expected || expected->kind != Type::Lib || expected->lib != libClass(tn.name))
      return fail(e.pos, "new " + tn.name + "<>(): give the element type here, as new " + tn.name + "<Ball>()");
  }
  const Type* t = tn.diamond ? expected : resolveType(tn);
  if (t->isError()) {
    for (std::size_t i = 0; i < e.kids.size(); i++) expr(*e.kids[i], c);
    return t;
  }
  std::vector<Expr*> as;
  for (auto& k : e.kids) {
    expr(*k, c);
    as.push_back(k.get());
  }
  if (t->kind == Type::Class) {
    ClassInfo* ci = t->cls;
    if (ci->isInterface) return fail(e.pos, ci->name + " is an interface: create an object of a class that implements it");
    if (ci->isAbstract) return fail(e.pos, ci->name + " is abstract: create an object of a class that extends it");
    if (ci->ctors.empty()) {
      if (!as.empty()) return fail(e.pos, ci->name + " has no constructor that takes arguments");
      return t;
    }
    Func* f = choose(ci->ctors, as, e.pos, "new " + ci->name);
    if (!f) return T.error();
    e.func = f;
    return t;
  }
  if (t->kind == Type::Lib && t->lib->byRef) {
    std::vector<Func*> ctors;
    for (const LibEntry& m : t->lib->members)
      if (m.kind == LibEntry::Ctor) ctors.push_back(libFunc(m, t, t->lib));
    if (ctors.empty()) return fail(e.pos, "new " + t->java() + ": not supported");
    Func* f = choose(ctors, as, e.pos, "new " + t->lib->name);
    if (!f) return T.error();
    e.func = f;
    return t;
  }
  if (t->kind == Type::String) return fail(e.pos, "new String(...): write the text (\"...\") or str(...)");
  return fail(e.pos, "new " + t->java() + ": not supported");
}

void Checker::arrayLit(Expr& e, const Type* arrayType, Ctx& c) {
  e.t = arrayType;
  const Type* elem = arrayType->elem;
  for (auto& k : e.kids) {
    if (k->kind == EK::ArrayLit) {
      if (elem->kind != Type::Array) d_.error(k->pos, "{ ... } inside an array of " + elem->java());
      else arrayLit(*k, elem, c);
      continue;
    }
    expr(*k, c, elem);
    require(*k, elem, "an element");
  }
}

const Type* Checker::newArray(Expr& e, Ctx& c) {
  TypeName elemName = e.type;
  elemName.dims = 0;
  elemName.args = e.type.args;
  const Type* elem = resolveType(elemName);
  if (elem->isError()) return elem;
  if (elem->kind == Type::Lib && !elem->args.empty())
    return fail(e.pos, "an array of " + elem->java() + " (Java forbids generic arrays): use an ArrayList of them");
  const Type* t = elem;
  for (int i = 0; i < e.type.dims; i++) t = T.array(t);
  for (auto& k : e.kids) {
    const Type* st = T.unboxed(expr(*k, c));
    if (!st->isError() && !(st->isIntegral() && st->kind != Type::Long))
      d_.error(k->pos, "an array's size is an int, not a " + st->java() + (st->isFloating() ? ": write int(...)" : ""));
  }
  if (e.init) arrayLit(*e.init, t, c);
  return t;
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
