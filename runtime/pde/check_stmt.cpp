// check_stmt.cpp - statements: scopes, Java's reachability rules (JLS 14.22: no statement after
// return, a value returned on every path), loops, switch (fall-through marked for the port).
#include <algorithm>

#include "check_impl.h"

namespace pde2cpp {

Var* Checker::declareLocal(const std::string& name, const Type* t, Pos pos, Ctx& c, Var::Kind kind, bool isFinal) {
  for (auto& scope : c.scopes)
    if (scope.count(name)) {
      d_.error(pos, "the variable " + name + " is already declared here (Java does not let a local hide another)");
      break;
    }
  m_.vars.emplace_back();
  Var* v = &m_.vars.back();
  v->kind = kind;
  v->name = name;
  v->cpp = cppKeyword(name) ? name + "_" : name;
  v->type = t;
  v->pos = pos;
  v->isFinal = isFinal;
  c.scopes.back()[name] = v;
  if (c.names) c.names->insert(v->cpp);
  return v;
}

void Checker::fieldInit(Declarator& v, Var* var, Ctx& c) {
  if (!var) return;
  if (v.init->kind == EK::ArrayLit) {
    if (var->type->kind != Type::Array) {
      d_.error(v.init->pos, "{ ... } gives an array, but " + v.name + " is " + var->type->a());
      return;
    }
    arrayLit(*v.init, var->type, c);
  } else {
    expr(*v.init, c, var->type);
    require(*v.init, var->type, "the value of " + v.name);
  }
  if (var->isFinal && var->type->isPrimitive()) var->constant = constant(*v.init);
  if (var->isFinal && var->type->kind == Type::String) var->constant = constant(*v.init);
}

void Checker::body(Func* f, Method& md) {
  Ctx c;
  std::set<std::string>& names = m_.namesIn[f];
  c.names = &names;
  c.func = f;
  c.cls = f->owner;
  c.isStatic = f->isStatic;
  c.isCtor = md.isCtor;
  c.ret = f->ret;
  c.scopes.emplace_back();
  for (std::size_t i = 0; i < md.params.size(); i++) {
    Param& p = md.params[i];
    p.var = declareLocal(p.name, f->params[i], p.pos, c, Var::Param, p.isFinal);
  }
  std::set<std::string> calls;
  c.calls = &calls;
  std::size_t firstVar = m_.vars.size();
  bool completes = block(md.body->body, c, false);
  // Java keeps variables and functions apart (a local `abs` and abs(x)); C++ does not.
  for (std::size_t i = firstVar; i < m_.vars.size(); i++) {
    Var& v = m_.vars[i];
    if ((v.kind == Var::Local || v.kind == Var::Param) && calls.count(v.name)) v.cpp = v.name + "_";
  }
  for (Param& p : md.params)
    if (calls.count(p.name)) p.var->cpp = p.name + "_";
  if (completes && f->ret && f->ret->kind != Type::Void && !f->ret->isError())
    d_.error(md.body->end, md.name + "() must return " + f->ret->a() + " on every path: add a return at the end");
}

bool Checker::block(std::vector<StmtP>& body, Ctx& c, bool newScope) {
  if (newScope) c.scopes.emplace_back();
  bool reachable = true;
  for (auto& s : body) {
    if (!reachable) {
      d_.error(s->pos, "this statement can never run (it comes after a return, break, continue or throw): remove it");
      reachable = true;  // one message
    }
    reachable = stmt(*s, c);
  }
  if (newScope) c.scopes.pop_back();
  return reachable;
}

void Checker::localDecl(VarDecl& d, Ctx& c) {
  const Type* t = resolveType(d.type);
  for (Declarator& v : d.vars) {
    const Type* vt = t;
    for (int i = 0; i < v.extraDims; i++) vt = T.array(vt);
    // the initialiser is checked before the name exists (int x = x; is an error in Java)
    if (v.init) {
      if (v.init->kind == EK::ArrayLit) {
        if (vt->kind != Type::Array) d_.error(v.init->pos, "{ ... } gives an array, but " + v.name + " is " + vt->a());
        else arrayLit(*v.init, vt, c);
      } else {
        expr(*v.init, c, vt);
        require(*v.init, vt, "the value of " + v.name);
      }
    }
    v.var = declareLocal(v.name, vt, v.pos, c, Var::Local, d.isFinal);
    if (v.init && d.isFinal && (vt->isPrimitive() || vt->kind == Type::String)) v.var->constant = constant(*v.init);
  }
}

namespace {
bool isTrue(const std::optional<Constant>& k) { return k && k->kind == Constant::Bool && k->i; }

// Does `s` contain a break that leaves the loop or switch it is in (not one inside a nested one)?
bool breaksOut(const Stmt& s, const std::string& label, int depth) {
  switch (s.kind) {
    case SK::Break: return (depth == 0 && s.label.empty()) || (!label.empty() && s.label == label);
    case SK::While: case SK::Do: case SK::For: case SK::ForEach:
      for (auto& b : s.body)
        if (breaksOut(*b, label, depth + 1)) return true;
      return false;
    case SK::Switch:
      for (auto& cs : s.cases)
        for (auto& b : cs.body)
          if (breaksOut(*b, label, depth + 1)) return true;
      return false;
    default:
      for (auto& b : s.body)
        if (breaksOut(*b, label, depth)) return true;
      for (auto& b : s.init)
        if (breaksOut(*b, label, depth)) return true;
      return false;
  }
}
}  // namespace

bool Checker::stmt(Stmt& s, Ctx& c) {
  auto cond = [&](Expr& e, const char* what) {
    const Type* t = expr(e, c);
    if (!t->isError() && T.unboxed(t)->kind != Type::Boolean) {
      std::string hint = t->isNumeric() ? " (Java has no true numbers: compare, as in x != 0)" : "";
      d_.error(e.pos, std::string("the condition of ") + what + " is " + t->a() + ", not a boolean" + hint);
    }
  };
  switch (s.kind) {
    case SK::Block: return block(s.body, c, true);
    case SK::Empty: return true;
    case SK::Local: localDecl(s.decl, c); return true;
    case SK::Expr: expr(*s.expr, c); return true;
    case SK::If: {
      cond(*s.expr, "if");
      if (s.body[0]->kind == SK::Local) d_.error(s.body[0]->pos, "a declaration as the whole body of an if: put it in { }");
      bool a = stmt(*s.body[0], c);
      bool b = s.body.size() > 1 ? stmt(*s.body[1], c) : true;
      return a || b;
    }
    case SK::While: case SK::Do: {
      if (s.kind == SK::While) cond(*s.expr, "while");
      c.loops++;
      c.scopes.emplace_back();
      bool bodyEnds = stmt(*s.body[0], c);
      c.scopes.pop_back();
      c.loops--;
      if (s.kind == SK::Do) cond(*s.expr, "do ... while");
      bool forever = isTrue(constant(*s.expr));
      (void)bodyEnds;
      return !forever || breaksOut(*s.body[0], "", 0);
    }
    case SK::For: {
      c.scopes.emplace_back();
      for (auto& i : s.init) stmt(*i, c);
      if (s.expr) cond(*s.expr, "for");
      c.loops++;
      stmt(*s.body[0], c);
      c.loops--;
      for (auto& u : s.update) expr(*u, c);
      c.scopes.pop_back();
      bool forever = !s.expr || isTrue(constant(*s.expr));
      return !forever || breaksOut(*s.body[0], "", 0);
    }
    case SK::ForEach: {
      const Type* list = expr(*s.expr, c);
      const Type* elem = list->isError() ? list : iterElement(list, *this);
      if (!elem) {
        d_.error(s.expr->pos, "for (x : ...) walks an array or a list, and this is " + list->a());
        elem = T.error();
      }
      c.scopes.emplace_back();
      const Type* declared = resolveType(s.decl.type);
      if (!elem->isError() && !declared->isError() && !assignable(elem, declared, nullptr))
        d_.error(s.decl.type.pos, "the elements are " + elem->java() + ", not " + declared->java());
      s.decl.vars[0].var = declareLocal(s.decl.vars[0].name, declared, s.decl.vars[0].pos, c, Var::Local, s.decl.isFinal);
      c.loops++;
      stmt(*s.body[0], c);
      c.loops--;
      c.scopes.pop_back();
      return true;
    }
    case SK::Return: {
      if (!c.ret) {
        d_.error(s.pos, "return outside a function");
        return false;
      }
      if (c.ret->kind == Type::Void) {
        if (s.expr) {
          expr(*s.expr, c);
          d_.error(s.expr->pos, "a void function returns no value: write return; (or give the function a return type)");
        }
      } else if (!s.expr) {
        d_.error(s.pos, "this function returns " + c.ret->a() + ": write return and a value");
      } else {
        expr(*s.expr, c, c.ret);
        require(*s.expr, c.ret, "the returned value");
      }
      return false;
    }
    case SK::Break:
      if (s.label.empty() && c.loops == 0 && c.switches == 0) d_.error(s.pos, "break outside a loop or a switch");
      if (!s.label.empty() && std::find(c.labels.begin(), c.labels.end(), s.label) == c.labels.end())
        d_.error(s.pos, "break " + s.label + ": no statement around it has that label");
      return false;
    case SK::Continue:
      if (c.loops == 0) d_.error(s.pos, "continue outside a loop");
      if (!s.label.empty() && std::find(c.labels.begin(), c.labels.end(), s.label) == c.labels.end())
        d_.error(s.pos, "continue " + s.label + ": no loop around it has that label");
      return false;
    case SK::Labeled: {
      c.labels.push_back(s.label);
      Stmt& inner = *s.body[0];
      if (inner.kind != SK::For && inner.kind != SK::While && inner.kind != SK::Do && inner.kind != SK::ForEach)
        d_.error(s.pos, "a label on something other than a loop: not supported; label the loop");
      bool r = stmt(inner, c);
      c.labels.pop_back();
      return r || breaksOut(inner, s.label, 0);
    }
    case SK::Switch: return switchStmt(s, c);
    case SK::Throw: {  // (its value is not checked: the statement itself is what the port lacks)
      d_.error(s.pos, "throw: not supported; print a message and call exit() instead (or let Java's own exception stop the sketch)");
      return false;
    }
  }
  return true;
}

bool Checker::switchStmt(Stmt& s, Ctx& c) {
  const Type* t = T.unboxed(expr(*s.expr, c));
  bool ok = t->isError() || t->kind == Type::Int || t->kind == Type::Char || t->kind == Type::Short ||
            t->kind == Type::Byte || t->kind == Type::String;
  if (!ok) d_.error(s.expr->pos, "switch on a " + t->java() + ": Java switches on int, char or String (use if ... else if)");
  c.switches++;
  c.scopes.emplace_back();  // a switch's body is one block in Java
  bool hasDefault = false, lastCompletes = true, anyBreak = false;
  std::vector<Constant> seen;
  for (std::size_t i = 0; i < s.cases.size(); i++) {
    SwitchCase& cs = s.cases[i];
    if (cs.labels.empty()) {
      if (hasDefault) d_.error(cs.pos, "a second default in one switch");
      hasDefault = true;
    }
    for (auto& l : cs.labels) {
      const Type* lt = expr(*l, c);
      auto k = constant(*l);
      if (lt->isError()) continue;
      if (!k) {
        d_.error(l->pos, "a case label must be a constant (a literal or a final variable set to one)");
        continue;
      }
      if (!t->isError() && !assignable(lt, t, l.get()))
        d_.error(l->pos, "case " + lt->java() + " in a switch on " + t->java());
      for (const Constant& o : seen)
        if (o.kind == k->kind && o.i == k->i && o.s == k->s) d_.error(l->pos, "this case appears twice in the switch");
      seen.push_back(*k);
    }
    bool completes = true;
    for (auto& b : cs.body) {
      if (!completes) {
        d_.error(b->pos, "this statement can never run (it comes after a break, return or continue)");
        completes = true;
      }
      completes = stmt(*b, c);
      if (breaksOut(*b, "", 0)) anyBreak = true;
    }
    cs.fallsThrough = completes && !cs.body.empty() && i + 1 < s.cases.size();
    lastCompletes = completes;
  }
  c.scopes.pop_back();
  c.switches--;
  return lastCompletes || !hasDefault || anyBreak;
}

}  // namespace pde2cpp
