// check_call.cpp - names and members (javac's scopes), calls (javac's overload choice, JLS
// 15.12), Processing's functions whose types no one signature gives, and new (objects, arrays).
#include <algorithm>

#include "check_impl.h"

namespace pde2cpp {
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

}  // namespace pde2cpp
