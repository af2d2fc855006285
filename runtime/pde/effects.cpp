// effects.cpp - what each expression reads and writes, and where Java's evaluation order needs
// temporaries in C++.
//
// Java evaluates operands left to right (JLS 15.7); C++ leaves the order of a call's arguments
// and of a binary operator's operands unspecified, and evaluates an assignment's right side
// first (C++17). The order is only visible when one operand writes something another reads or
// writes, or throws where another prints: `new Cube(int(random(20)), int(random(20)))` (both
// draw from the random generator), `total += addAndCount()`. Such operands are marked to be
// evaluated first (Expr::hoist); elsewhere the port keeps the sketch's own expression.
#include <algorithm>
#include <functional>
#include <set>

#include "check.h"

namespace pde2cpp {

namespace {
void merge(std::vector<const Var*>& into, const std::vector<const Var*>& from) {
  for (const Var* v : from)
    if (std::find(into.begin(), into.end(), v) == into.end()) into.push_back(v);
}
bool shared(const std::vector<const Var*>& a, const std::vector<const Var*>& b) {
  for (const Var* v : a)
    if (std::find(b.begin(), b.end(), v) != b.end()) return true;
  return false;
}
}  // namespace

void Effects::add(const Effects& o) {
  reads |= o.reads;
  writes |= o.writes;
  throws = throws || o.throws;
  merge(localsRead, o.localsRead);
  merge(localsWritten, o.localsWritten);
  merge(globalsRead, o.globalsRead);
  merge(globalsWritten, o.globalsWritten);
}

bool conflict(const Effects& a, const Effects& b) {
  if ((a.writes & (b.reads | b.writes)) || (b.writes & a.reads)) return true;
  // a Java exception stops the sketch: what was printed before it is seen
  if ((a.throws && (b.writes & kOutput)) || (b.throws && (a.writes & kOutput))) return true;
  return shared(a.localsWritten, b.localsRead) || shared(a.localsWritten, b.localsWritten) ||
         shared(b.localsWritten, a.localsRead) || shared(a.globalsWritten, b.globalsRead) ||
         shared(a.globalsWritten, b.globalsWritten) || shared(b.globalsWritten, a.globalsRead);
}

namespace {

bool sameEffects(const Effects& a, const Effects& b) {
  return a.reads == b.reads && a.writes == b.writes && a.throws == b.throws &&
         a.globalsRead.size() == b.globalsRead.size() && a.globalsWritten.size() == b.globalsWritten.size();
}

class EffectPass {
 public:
  explicit EffectPass(Model& m) : m_(m) {}

  // The effects of calling f (dynamic dispatch: f or any override of it).
  Effects callee(const Func* f) {
    Effects e = f->effects;
    if (f->isVirtual)
      for (const Func& g : m_.funcs)
        for (const Func* o = g.overrides; o; o = o->overrides)
          if (o == f) e.add(g.effects);
    return e;
  }

  // Effects of creating an object: the class's field initialisers and the constructor, up the chain.
  Effects construct(const ClassInfo* ci, const Func* ctor) {
    Effects e;
    for (const ClassInfo* k = ci; k; k = k->base) e.add(initEffects(k));
    if (ctor) e.add(ctor->effects);
    for (const ClassInfo* k = ci->base; k; k = k->base)
      for (const Func* c : k->ctors)
        if (c->params.empty()) e.add(c->effects);
    return e;
  }

  Effects initEffects(const ClassInfo* ci) {
    Effects e;
    for (Field& f : ci->decl->fields)
      for (Declarator& d : f.decl.vars)
        if (d.init) e.add(d.init->eff);
    return e;
  }

  void setOrder(Expr& e, const std::vector<const Effects*>& ops, const std::vector<int>& index) {
    e.hoist.clear();
    for (std::size_t i = 0; i + 1 < ops.size(); i++)
      for (std::size_t j = i + 1; j < ops.size(); j++)
        if (conflict(*ops[i], *ops[j])) {
          if (index[i] >= 0) e.hoist.push_back(index[i]);
          break;
        }
  }

  // `this.x = ...` (or x = ... for a field of this) in a constructor writes the new object only.
  bool ownField(const Expr& target) const {
    if (!ctorOf_ || !target.var || target.var->kind != Var::Field || target.var->isStatic) return false;
    if (target.kind == EK::Name) return true;
    return target.kind == EK::Field && target.kids[0]->kind == EK::This;
  }

  Effects expr(Expr& e) {
    Effects r;
    for (auto& k : e.kids)
      if (k) r.add(expr(*k));
    if (e.init) r.add(expr(*e.init));
    switch (e.kind) {
      case EK::Name:
        if (e.var) {
          if (e.var->kind == Var::Local || e.var->kind == Var::Param) r.localsRead.push_back(e.var);
          else if (e.var->kind == Var::Api) r.reads |= e.var->isFinal ? 0 : (e.var->api ? e.var->api->reads : 0u);
          else if (e.var->isFinal && e.var->constant) break;
          else if (e.var->kind == Var::Global || e.var->isStatic) r.globalsRead.push_back(e.var);
          else r.reads |= kVars;  // a field of this object
        }
        break;
      case EK::Field:
        if (e.var) {
          if (e.var->isFinal && e.var->constant) {
          } else if (e.var->isStatic && e.var->kind == Var::Field) {
            r.globalsRead.push_back(e.var);
          } else if (e.var->kind != Var::Api) {
            r.reads |= kVars;
          }
          if (!e.kids[0]->staticRef && e.kids[0]->kind != EK::This) r.throws = true;
        } else {
          r.throws = true;  // array.length: null
        }
        break;
      case EK::Index: r.reads |= kVars; r.throws = true; break;
      case EK::Call: {
        std::vector<const Effects*> ops;
        std::vector<int> index;
        for (std::size_t i = 1; i < e.kids.size(); i++) ops.push_back(&e.kids[i]->eff), index.push_back(int(i));
        Effects check;
        Expr* recv = e.kids[0].get();
        bool mayBeNull = recv && !recv->staticRef && recv->kind != EK::This && recv->kind != EK::Super && recv->t &&
                         recv->t->isReference();
        if (mayBeNull) {
          check.throws = true;  // Java checks the object after the arguments
          ops.push_back(&check);
          index.push_back(-1);
          r.throws = true;
        }
        setOrder(e, ops, index);
        if (e.func) {
          if (e.func->kind == Func::Api) {
            r.reads |= e.func->effects.reads;
            r.writes |= e.func->effects.writes;
            r.throws = r.throws || e.func->effects.throws;
          } else {
            Effects c = callee(e.func);
            c.localsRead.clear();
            c.localsWritten.clear();
            r.add(c);
          }
        } else if (e.text == "int" || e.text == "float" || e.text == "char" || e.text == "byte" || e.text == "boolean") {
          // pure conversions
        } else {
          r.reads |= kVars;  // the array functions read the array
          r.throws = true;
          if (e.text == "arrayCopy" || e.text == "arraycopy") r.writes |= kVars;
        }
        break;
      }
      case EK::New: {
        std::vector<const Effects*> ops;
        std::vector<int> index;
        for (std::size_t i = 0; i < e.kids.size(); i++) ops.push_back(&e.kids[i]->eff), index.push_back(int(i));
        setOrder(e, ops, index);
        if (e.t && e.t->kind == Type::Class) {
          Effects c = construct(e.t->cls, e.func);
          c.localsRead.clear();
          c.localsWritten.clear();
          r.add(c);
        } else if (e.func) {
          r.throws = r.throws || e.func->effects.throws;
        }
        break;
      }
      case EK::NewArray: r.throws = true; break;
      case EK::PreIncDec: case EK::PostIncDec: write(*e.kids[0], r, true); break;
      case EK::Binary: {
        const std::string& op = e.text;
        if (op != "&&" && op != "||") {
          std::vector<const Effects*> ops = {&e.kids[0]->eff, &e.kids[1]->eff};
          setOrder(e, ops, {0, 1});
        }
        if ((op == "/" || op == "%") && e.t && e.t->isIntegral()) {
          auto k = constantOf(*e.kids[1]);  // a constant divisor other than 0 and -1 cannot fail
          if (!k || k->i == 0 || k->i == -1) r.throws = true;
        }
        if (op == "+" && e.t && e.t->kind == Type::String)
          for (auto& k : e.kids)
            if (k->t && (k->t->kind == Type::Class || k->t->kind == Type::Lib)) r.reads |= kVars;  // toString()
        break;
      }
      case EK::Assign: {
        Expr& target = *e.kids[0];
        bool compound = e.text != "=";
        // what Java evaluates before the right side: the target's object, array and index
        Effects parts;
        if (target.kind == EK::Field && !target.kids[0]->staticRef) parts.add(target.kids[0]->eff);
        if (target.kind == EK::Index) parts.add(target.kids[0]->eff), parts.add(target.kids[1]->eff);
        if (compound) parts.add(target.eff);
        e.hoist.clear();
        if (conflict(parts, e.kids[1]->eff) && (compound || target.kind != EK::Name)) e.hoist.push_back(0);
        // the target itself was counted as a read by kids: a plain = does not read it
        if (!compound) {
          r = Effects();
          if (target.kind == EK::Field && !target.kids[0]->staticRef) r.add(target.kids[0]->eff);
          if (target.kind == EK::Index) r.add(target.kids[0]->eff), r.add(target.kids[1]->eff);
          r.add(e.kids[1]->eff);
        }
        if ((e.text == "/=" || e.text == "%=") && target.t && target.t->isIntegral()) r.throws = true;
        write(target, r, compound);
        break;
      }
      case EK::Cast:
        if (e.t && (e.t->kind == Type::Class)) r.throws = true;
        break;
      default: break;
    }
    e.eff = r;
    return r;
  }

  void write(Expr& target, Effects& r, bool reads) {
    if (target.kind == EK::Name && target.var && (target.var->kind == Var::Local || target.var->kind == Var::Param)) {
      r.localsWritten.push_back(target.var);
      if (reads) r.localsRead.push_back(target.var);
      return;
    }
    if ((target.kind == EK::Name || target.kind == EK::Field) && target.var &&
        (target.var->kind == Var::Global || (target.var->kind == Var::Field && target.var->isStatic))) {
      r.globalsWritten.push_back(target.var);
      if (reads) r.globalsRead.push_back(target.var);
      return;
    }
    if (target.kind == EK::Index) r.throws = true;
    if (target.kind == EK::Field && !target.kids[0]->staticRef && target.kids[0]->kind != EK::This) r.throws = true;
    if (ownField(target)) return;
    r.writes |= kVars;
    r.reads |= kVars;
  }

  Effects stmt(Stmt& s) {
    Effects r;
    if (s.expr) r.add(expr(*s.expr));
    for (auto& d : s.decl.vars)
      if (d.init) r.add(expr(*d.init));
    for (auto& b : s.body) r.add(stmt(*b));
    for (auto& b : s.init) r.add(stmt(*b));
    for (auto& u : s.update) r.add(expr(*u));
    for (auto& c : s.cases) {
      for (auto& l : c.labels) r.add(expr(*l));
      for (auto& b : c.body) r.add(stmt(*b));
    }
    return r;
  }

  void run() {
    // user functions: iterate to a fixed point (a call's effects are its body's, through its calls)
    for (int round = 0; round < 50; round++) {
      bool changed = false;
      for (auto& [f, md] : m_.bodies) {
        ctorOf_ = md->isCtor ? f->owner : nullptr;
        Effects e = stmt(*md->body);
        e.localsRead.clear();
        e.localsWritten.clear();
        if (!sameEffects(e, f->effects)) {
          f->effects = e;
          changed = true;
        }
      }
      ctorOf_ = nullptr;
      for (Field& fd : m_.sketch.fields)
        for (Declarator& d : fd.decl.vars)
          if (d.init) expr(*d.init);
      for (ClassInfo& ci : m_.classes) {
        ctorOf_ = &ci;
        for (Field& fd : ci.decl->fields)
          for (Declarator& d : fd.decl.vars)
            if (d.init) expr(*d.init);
      }
      ctorOf_ = nullptr;
      for (auto& s : m_.sketch.statements) stmt(*s);
      if (!changed) break;
    }
  }

 private:
  Model& m_;
  const ClassInfo* ctorOf_ = nullptr;
};

}  // namespace

void computeEffects(Model& m) { EffectPass(m).run(); }

}  // namespace pde2cpp
