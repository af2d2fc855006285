// emit_stmt.cpp - statements, and Java's evaluation order where C++'s differs.
//
// effects.cpp marks the operands that Java must evaluate before others (Expr::hoist). Where the
// expression runs once per statement, those operands become named temporaries just before the
// statement, in Java's order, as a careful hand port would write them:
//
//   cubes[i] = new Cube(int(random(-10, 10)), int(random(-10, 10)), ...);
//     ->  int w = pde::toInt(random(-10, 10));
//         int h = pde::toInt(random(-10, 10));  ...
//         cubes[i] = new Cube(w, h, ...);
//
// Where it may not run (after && or ||, in ? :, in a loop's condition) the expression gets its
// own scope: [&] { int w = ...; return new Cube(w, ...); }().
#include <algorithm>

#include "emit_impl.h"

namespace pde2cpp {

std::string Emitter::tempName(const std::string& base) {
  std::string b = base.empty() || cppKeyword(base) ? "value" : base;
  const std::set<std::string>* used = nullptr;
  if (auto it = m_.namesIn.find(func_); it != m_.namesIn.end()) used = &it->second;
  std::string n = b;
  for (int k = 2;; k++) {
    bool taken = temps_.count(n) || m_.globalNames.count(n) || (used && used->count(n)) || reservedInCpp(n);
    for (const Var* v : m_.globals) taken = taken || v->cpp == n;
    if (!taken) break;
    n = b + std::to_string(k);
  }
  temps_.insert(n);
  return n;
}

namespace {
// An operand that no later operand can change: it needs no temporary. (A local can be changed,
// as in slots[k] = k++ + k: effects.cpp marks it then.)
bool simpleOperand(const Expr& e) {
  return e.kind == EK::Literal || e.kind == EK::This || (e.kind == EK::Name && e.var && e.var->constant);
}
}  // namespace

// Plans the temporaries of `e` (Java order), appending their declarations to `out`.
void planOrder(Emitter& em, Expr& e, bool conditional, std::vector<std::string>& out);

void planOrder(Emitter& em, Expr& e, bool conditional, std::vector<std::string>& out) {
  if (!e.hoist.empty() && conditional) {
    em.inLambda_.insert(&e);
    return;
  }
  if (!e.hoist.empty()) em.planned_.insert(&e);  // its order is settled: written as planned
  bool logical = e.kind == EK::Binary && (e.text == "&&" || e.text == "||");
  auto declare = [&](Expr& k, const std::string& base, const Type* type) {
    if (em.tempOf_.count(&k)) return;
    std::string n = em.tempName(base);
    const Type* t = type && (k.t->kind == Type::Null || !k.t) ? type : k.t;
    out.push_back(em.typeFor(t) + " " + n + " = " + em.expr(k, true) + ";");
    em.tempOf_[&k] = n;
  };
  if (e.kind == EK::Assign && !e.hoist.empty()) {
    Expr& target = *e.kids[0];
    // what the right side cannot change stays in place
    auto changedLater = [&](const Expr& k) { return !simpleOperand(k) && conflict(k.eff, e.kids[1]->eff); };
    if (target.kind == EK::Index) {
      planOrder(em, *target.kids[0], conditional, out);
      planOrder(em, *target.kids[1], conditional, out);
      if (changedLater(*target.kids[0])) declare(*target.kids[0], "array", nullptr);
      if (changedLater(*target.kids[1])) declare(*target.kids[1], "index", nullptr);
    } else if (target.kind == EK::Field) {
      planOrder(em, *target.kids[0], conditional, out);
      if (changedLater(*target.kids[0])) declare(*target.kids[0], "object", nullptr);
    }
    if (e.text != "=") declare(target, "old", nullptr);  // Java reads it before the right side
    planOrder(em, *e.kids[1], conditional, out);
    return;
  }
  for (std::size_t i = 0; i < e.kids.size(); i++) {
    if (!e.kids[i]) continue;
    Expr& k = *e.kids[i];
    bool cond = conditional || (logical && i == 1) || (e.kind == EK::Cond && i > 0);
    planOrder(em, k, cond, out);
    if (std::find(e.hoist.begin(), e.hoist.end(), int(i)) == e.hoist.end() || simpleOperand(k)) continue;
    std::string base = "value";
    const Type* param = nullptr;
    if ((e.kind == EK::Call || e.kind == EK::New) && e.func) {
      std::size_t p = e.kind == EK::Call ? i - 1 : i;
      if (p < e.func->paramNames.size()) base = e.func->paramNames[p], param = e.func->params[p];
    } else if (e.kind == EK::Call && (e.text == "println" || e.text == "print")) {
      base = "value";
    } else if (e.kind == EK::Binary) {
      base = "first";
    }
    declare(k, base, param);
  }
  if (e.init) planOrder(em, *e.init, conditional, out);
}

std::vector<std::string> Emitter::hoistFor(Expr* root, const Effects* before) {
  (void)before;
  std::vector<std::string> out;
  if (root) planOrder(*this, *root, false, out);
  return out;
}

// [&] { T a = ...; return f(a, ...); }(): an expression with its own evaluation order.
std::string Emitter::lambdaFor(const Expr& e) {
  Expr& me = const_cast<Expr&>(e);
  inLambda_.erase(&e);
  std::vector<std::string> temps;
  std::vector<int> saved = me.hoist;
  planOrder(*this, me, false, temps);
  std::string body = expr(e);
  std::string s = "[&] { ";
  for (const std::string& t : temps) s += t + " ";
  s += (e.t && e.t->kind != Type::Void ? "return " : "") + body + "; }()";
  return s;
}

void Emitter::marker(Pos at) {
  if (opt_.print) return;
  line("pde::line = " + std::to_string(at.line) + ";", at);
}

void Emitter::body(Stmt& block, Func* f, Method* md) {
  bool empty = block.body.empty() || (block.body.size() == 1 && md && md->isCtor && !(f->kind == Func::Ctor && f->thisEscapes) &&
                                      block.body[0]->kind == SK::Expr && block.body[0]->expr->kind == EK::Call &&
                                      !block.body[0]->expr->kids[0] &&
                                      (block.body[0]->expr->text == "super" || block.body[0]->expr->text == "this"));
  if (empty && opt_.print && !(f->isCallback && f->name == "setup" && (!prologue_.empty() || m_.has("settings")))) {
    // an empty body: {} on the header's line
    if (!block.body.empty()) commentsBefore(block.body[0]->pos);
    commentsBefore(Pos{block.end.tab, block.end.line, block.end.col - 1});
    out_.pop_back();
    out_ += "}\n";
    trailingComments(block.end);
    return;
  }
  depth_++;
  prevStmtEnd_ = block.pos;
  if (!opt_.print) {
    std::string name = f->kind == Func::Ctor ? "new " + f->owner->name : f->owner ? f->owner->name + "." + f->name : f->name;
    line("pde::Frame frame_(\"" + name + "\", \"" + m_.sketch.tabs[std::size_t(block.pos.tab)].name + "\");");
  }
  if (f->kind == Func::Ctor && f->thisEscapes)
    line("pde::Hold hold(this);  // keeps this object alive while the constructor hands it to other code");
  if (f->isCallback && f->name == "setup") {
    setupPrologue();
    if (m_.has("settings")) line("settings();");
  }
  std::size_t first = 0;
  if (md && md->isCtor && !block.body.empty()) {
    Stmt& s = *block.body[0];
    if (s.kind == SK::Expr && s.expr->kind == EK::Call && !s.expr->kids[0] && (s.expr->text == "super" || s.expr->text == "this")) {
      commentsBefore(s.pos);
      first = 1;
    }
  }
  for (std::size_t i = first; i < block.body.size(); i++) stmt(*block.body[i]);
  commentsBefore(Pos{block.end.tab, block.end.line, block.end.col - 1});
  depth_--;
  line("}", Pos{block.end.tab, block.end.line, block.end.col - 1});
  trailingComments(block.end);
}

namespace {
// A statement that fits after `if (...)` on one line.
bool oneLiner(const Stmt& s) {
  return s.kind == SK::Expr || s.kind == SK::Return || s.kind == SK::Break || s.kind == SK::Continue || s.kind == SK::Empty;
}
}  // namespace

// The body of an if, else or loop after `header`. Returns true if a { is open (the caller
// writes the }).
std::string Emitter::takeLabel() {
  std::string l = loopLabel_;
  loopLabel_.clear();
  return l;
}

void Emitter::closeLoop(bool open, const std::string& label, const Stmt& body) {
  if (!label.empty() && usesLabel(body, label, SK::Continue)) line(label + "_continue:;");
  if (open) line("}");
}

bool Emitter::usesLabel(const Stmt& s, const std::string& label, SK kind) const {
  if (s.kind == kind && s.label == label) return true;
  for (auto& b : s.body)
    if (usesLabel(*b, label, kind)) return true;
  for (auto& c : s.cases)
    for (auto& b : c.body)
      if (usesLabel(*b, label, kind)) return true;
  return false;
}

bool Emitter::opened(Stmt& b, const std::string& header, Pos headerPos, bool forceBraces) {
  if (b.kind == SK::Block) {
    line(header + " {", headerPos);
    trailingComments(headerPos);
    depth_++;
    prevStmtEnd_ = b.pos;
    for (auto& s : b.body) stmt(*s);
    commentsBefore(Pos{b.end.tab, b.end.line, b.end.col - 1});
    depth_--;
    return true;
  }
  bool needsBraces = forceBraces || b.kind == SK::Local || (!opt_.print && stmtNeedsMarker(b) && b.pos.line != headerPos.line);
  if (!needsBraces && oneLiner(b)) {
    std::vector<std::string> temps = b.expr ? hoistFor(b.expr.get(), nullptr) : std::vector<std::string>{};
    if (temps.empty()) {
      std::string text = simpleText(b);
      if (b.pos.line == headerPos.line) {
        line(header + " " + text, headerPos);
      } else {
        line(header, headerPos);
        depth_++;
        commentsBefore(b.pos);
        line(text, b.pos);
        depth_--;
      }
      trailingComments(b.end);
      return false;
    }
    for (auto& t : temps) tempLines_.push_back(t);
  }
  line(header + " {", headerPos);
  depth_++;
  stmt(b);
  depth_--;
  return true;
}

bool Emitter::stmtNeedsMarker(const Stmt& s) const {
  if (s.expr && s.expr->eff.throws) return true;
  for (auto& d : s.decl.vars)
    if (d.init && d.init->eff.throws) return true;
  return false;
}

// An expression statement, return, break or continue, as one line of text (no temporaries).
std::string Emitter::simpleText(Stmt& s) {
  switch (s.kind) {
    case SK::Expr: statementTop_.insert(s.expr.get()); return expr(*s.expr) + ";";
    case SK::Return: return s.expr ? "return " + expr(*s.expr, true) + ";" : "return;";
    case SK::Break: return s.label.empty() ? "break;" : "goto " + s.label + "_break;";
    case SK::Continue: return s.label.empty() ? "continue;" : "goto " + s.label + "_continue;";
    default: return ";";
  }
}

void Emitter::localDecl(Stmt& s) {
  VarDecl& d = s.decl;
  // Declarators with temporaries are written one by one (each after its own temporaries).
  std::size_t i = 0;
  while (i < d.vars.size()) {
    const Type* t = d.vars[i].var->type;
    std::vector<std::string> parts;
    bool throws = false;
    std::size_t j = i;
    for (; j < d.vars.size() && d.vars[j].var->type == t; j++) {
      Declarator& v = d.vars[j];
      std::vector<std::string> temps = v.init && v.init->kind != EK::ArrayLit ? hoistFor(v.init.get(), nullptr) : std::vector<std::string>{};
      if (!temps.empty()) {
        if (!parts.empty()) break;  // the earlier ones first
        for (auto& tl : temps) line(tl, v.pos);
      }
      std::string p = v.var->cpp;
      if (v.init) p += " = " + (v.init->kind == EK::ArrayLit ? arrayLit(*v.init, t) : expr(*v.init));
      // Java rejects reading a local before it is set; C++ would read garbage: give it Java's zero
      else if (t->kind == Type::Boolean) p += " = false";
      else if (t->isPrimitive()) p += " = 0";
      if (v.init && v.init->eff.throws) throws = true;
      parts.push_back(p);
      if (!temps.empty()) {
        j++;
        break;
      }
    }
    bool isConst = d.isFinal && (t->isPrimitive() || t->kind == Type::String);
    for (std::size_t k = i; k < j; k++)
      if (!d.vars[k].init) isConst = false;
    std::string text = (isConst ? "const " : "") + typeFor(t) + " ";
    for (std::size_t k = 0; k < parts.size(); k++) text += (k ? ", " : "") + parts[k];
    std::string mark = !opt_.print && throws ? "pde::line = " + std::to_string(s.pos.line) + "; " : "";
    line(mark + text + ";", d.vars[i].pos.line ? d.vars[i].pos : s.pos);
    i = j;
  }
  trailingComments(s.end);
}

void Emitter::stmt(Stmt& s) {
  // the student's blank lines between statements (and their comments) stay
  int first = firstCommentLine(s.pos);
  if (prevStmtEnd_.tab == s.pos.tab && prevStmtEnd_.line > 0 && first > prevStmtEnd_.line + 1 && !lastLineBlank())
    raw("\n");
  int lastComment = commentsBefore(s.pos);
  if (lastComment > 0 && s.pos.line > lastComment + 1 && !lastLineBlank()) raw("\n");
  prevStmtEnd_ = s.pos;
  stmtBody(s);
  prevStmtEnd_ = s.end;
}

void Emitter::stmtBody(Stmt& s) {
  std::string mark = !opt_.print && stmtNeedsMarker(s) ? "pde::line = " + std::to_string(s.pos.line) + "; " : "";
  for (const std::string& t : tempLines_) line(t, s.pos);
  tempLines_.clear();
  switch (s.kind) {
    case SK::Block:
      line("{", s.pos);
      depth_++;
      prevStmtEnd_ = s.pos;
      for (auto& b : s.body) stmt(*b);
      commentsBefore(Pos{s.end.tab, s.end.line, s.end.col - 1});
      depth_--;
      line("}");
      return;
    case SK::Empty: line(";", s.pos); return;
    case SK::Local: localDecl(s); return;
    case SK::Expr: case SK::Return: {
      for (const std::string& t : hoistFor(s.expr.get(), nullptr)) line(t, s.pos);
      line(mark + simpleText(s), s.pos);
      trailingComments(s.end);
      return;
    }
    case SK::Break: case SK::Continue:
      line(simpleText(s), s.pos);
      trailingComments(s.end);
      return;
    case SK::If: {
      for (const std::string& t : hoistFor(s.expr.get(), nullptr)) line(t, s.pos);
      Stmt* cur = &s;
      std::string prefix = mark;
      for (;;) {
        bool open = opened(*cur->body[0], prefix + "if (" + expr(*cur->expr) + ")", cur->pos);
        if (cur->body.size() < 2) {
          if (open) line("}");
          return;
        }
        Stmt& e = *cur->body[1];
        if (e.kind == SK::If) {
          commentsBefore(e.pos);
          prefix = open ? "} else " : "else ";
          if (!open) prefix = "else ";
          cur = &e;
          // an else-if's condition runs only when the ifs before it failed: no temporaries before them
          std::vector<std::string> ignored;
          planOrder(*this, *e.expr, true, ignored);
          continue;
        }
        bool open2 = opened(e, open ? "} else" : "else", e.pos);
        if (open2) line("}");
        return;
      }
    }
    case SK::While: {
      std::string label = takeLabel();
      std::string c = loopCondition(*s.expr, s.pos);
      closeLoop(opened(*s.body[0], "while (" + c + ")", s.pos, !label.empty()), label, *s.body[0]);
      return;
    }
    case SK::Do: {
      std::string label = takeLabel();
      line("do {", s.pos);
      depth_++;
      Stmt& b = *s.body[0];
      prevStmtEnd_ = b.pos;
      if (b.kind == SK::Block) {
        for (auto& x : b.body) stmt(*x);
        commentsBefore(Pos{b.end.tab, b.end.line, b.end.col - 1});
      } else {
        stmt(b);
      }
      if (!label.empty() && usesLabel(b, label, SK::Continue)) line(label + "_continue:;");
      depth_--;
      line("} while (" + loopCondition(*s.expr, s.expr->pos) + ");", s.expr->pos);
      return;
    }
    case SK::For: {
      std::string label = takeLabel();
      std::string init;
      for (auto& i : s.init) {
        if (i->kind == SK::Local) {
          for (const std::string& t : hoistFor(i->decl.vars[0].init.get(), nullptr)) line(t, s.pos);
          const Type* t = i->decl.vars[0].var->type;
          init = typeFor(t) + " ";
          for (std::size_t k = 0; k < i->decl.vars.size(); k++) {
            Declarator& v = i->decl.vars[k];
            init += (k ? ", " : "") + v.var->cpp + (v.init ? " = " + expr(*v.init) : "");
          }
        } else {
          for (const std::string& t : hoistFor(i->expr.get(), nullptr)) line(t, s.pos);
          init += (init.empty() ? "" : ", ") + expr(*i->expr);
        }
      }
      std::string cond = s.expr ? loopCondition(*s.expr, s.pos) : "";
      std::string update;
      for (auto& u : s.update) {
        std::vector<std::string> ignored;
        if (!u->hoist.empty()) inLambda_.insert(u.get());
        else planOrder(*this, *u, true, ignored);
        update += (update.empty() ? "" : ", ") + expr(*u);
      }
      std::string header = mark + "for (" + init + "; " + cond + "; " + update + ")";
      closeLoop(opened(*s.body[0], header, s.pos, !label.empty()), label, *s.body[0]);
      return;
    }
    case SK::ForEach: {
      std::string label = takeLabel();
      for (const std::string& t : hoistFor(s.expr.get(), nullptr)) line(t, s.pos);
      // a list's iterator throws ConcurrentModificationException at the for's line (it keeps it)
      if (!opt_.print && mark.empty() && s.expr->t && s.expr->t->kind == Type::Lib)
        mark = "pde::line = " + std::to_string(s.pos.line) + "; ";
      Declarator& v = s.decl.vars[0];
      std::string header = mark + "for (" + std::string(s.decl.isFinal ? "const " : "") + typeFor(v.var->type) + " " +
                           v.var->cpp + " : " + expr(*s.expr) + ")";
      closeLoop(opened(*s.body[0], header, s.pos, !label.empty()), label, *s.body[0]);
      return;
    }
    case SK::Labeled: {
      // break L / continue L: C++ has no labelled loops; a goto to just after the loop, or to
      // the end of its body, does the same.
      loopLabel_ = s.label;
      stmt(*s.body[0]);
      loopLabel_.clear();
      if (usesLabel(*s.body[0], s.label, SK::Break)) line(s.label + "_break:;");
      return;
    }
    case SK::Switch: switchStmt(s); return;
    case SK::Throw: return;
  }
}

// A loop's condition runs again after the body: the line marker goes inside it.
std::string Emitter::loopCondition(Expr& c, Pos at) {
  std::vector<std::string> ignored;
  if (!c.hoist.empty()) inLambda_.insert(&c);
  else planOrder(*this, c, true, ignored);
  std::string s = expr(c);
  if (!opt_.print && c.eff.throws) s = "(pde::line = " + std::to_string(at.line) + ", " + s + ")";
  return s;
}

namespace {

// A break that leaves the switch from inside a case (not inside a loop or switch of its own).
bool breaksOut(const Stmt& s) {
  if (s.kind == SK::Break) return s.label.empty();
  if (s.kind == SK::While || s.kind == SK::Do || s.kind == SK::For || s.kind == SK::ForEach || s.kind == SK::Switch)
    return false;
  for (const auto& b : s.body)
    if (breaksOut(*b)) return true;
  return false;
}

bool endsWithBreak(const SwitchCase& c) {
  return !c.body.empty() && c.body.back()->kind == SK::Break && c.body.back()->label.empty();
}

// A switch on a String reads best as a chain of equals(); that chain means what Java's jump
// means only when no case runs on into the next one and no break leaves from inside a case.
// Cases with no statements share the next case's (case "a": case "b": ...).
bool chainable(const Stmt& s) {
  for (std::size_t i = 0; i < s.cases.size(); i++) {
    const SwitchCase& c = s.cases[i];
    if (c.body.empty()) continue;
    if (c.fallsThrough) return false;
    for (std::size_t k = 0; k + (endsWithBreak(c) ? 1 : 0) < c.body.size(); k++)
      if (breaksOut(*c.body[k])) return false;
  }
  return true;
}

}  // namespace

void Emitter::switchStmt(Stmt& s) {
  for (const std::string& t : hoistFor(s.expr.get(), nullptr)) line(t, s.pos);
  std::string mark = !opt_.print && stmtNeedsMarker(s) ? "pde::line = " + std::to_string(s.pos.line) + "; " : "";
  std::string subject = expr(*s.expr);
  bool text = s.expr->t && s.expr->t->kind == Type::String;
  if (text) {
    // the equals() below throw NullPointerException for a null text, as Java's switch does:
    // the line marker goes before them whatever the subject
    if (!opt_.print) mark = "pde::line = " + std::to_string(s.pos.line) + "; ";
    if (!(s.expr->kind == EK::Name && s.expr->var && (s.expr->var->kind == Var::Local || s.expr->var->kind == Var::Param))) {
      std::string n = tempName("text");
      line(mark + "String " + n + " = " + subject + ";", s.pos);
      subject = n;
      mark.clear();
    } else if (!mark.empty() && chainable(s)) {
      line(mark.substr(0, mark.size() - 1), s.pos);
      mark.clear();
    }
    if (chainable(s)) {
      // C++ switches on numbers only: a chain of equals(), each case's last break left out
      std::string prefix, cond;
      const SwitchCase* deflt = nullptr;
      bool groupHasDefault = false;
      for (SwitchCase& c : s.cases) {
        groupHasDefault = groupHasDefault || c.labels.empty();
        for (auto& l : c.labels) cond += (cond.empty() ? "" : " || ") + subject + ".equals(" + expr(*l) + ")";
        if (c.body.empty()) continue;  // its labels join the next case's
        if (groupHasDefault) {
          deflt = &c;
        } else {
          line(prefix + "if (" + cond + ") {", c.pos);
          depth_++;
          prevStmtEnd_ = c.pos;
          for (auto& b : c.body)
            if (!(&b == &c.body.back() && endsWithBreak(c))) stmt(*b);
          depth_--;
          prefix = "} else ";
        }
        cond.clear();
        groupHasDefault = false;
      }
      if (deflt) {
        line(prefix.empty() ? "{" : "} else {", deflt->pos);
        depth_++;
        prevStmtEnd_ = deflt->pos;
        for (auto& b : deflt->body)
          if (!(&b == &deflt->body.back() && endsWithBreak(*deflt))) stmt(*b);
        depth_--;
      }
      if (!prefix.empty() || deflt) line("}");
      return;
    }
    // a case runs on into the next, or a break leaves from inside one: Java's jump, to the
    // number of the case whose label the text equals
    std::string which = tempName("which"), pick;
    for (std::size_t i = 0; i < s.cases.size(); i++)
      for (auto& l : s.cases[i].labels) pick += subject + ".equals(" + expr(*l) + ") ? " + std::to_string(i) + " : ";
    line(mark + "int " + which + " = " + pick + "-1;", s.pos);
    subject = which;
    mark.clear();
  }
  line(mark + "switch (" + subject + ") {", s.pos);
  depth_++;
  for (std::size_t i = 0; i < s.cases.size(); i++) {
    SwitchCase& c = s.cases[i];
    commentsBefore(c.pos);
    if (c.labels.empty()) {
      line("default:", c.pos);
    } else if (text) {
      line("case " + std::to_string(i) + ":", c.pos);
    } else {
      for (auto& l : c.labels) line("case " + expr(*l) + ":", c.pos);
    }
    bool declares = false;
    for (auto& b : c.body) declares = declares || b->kind == SK::Local;
    depth_++;
    if (declares) line("{");
    if (declares) depth_++;
    prevStmtEnd_ = c.pos;
    for (auto& b : c.body) stmt(*b);
    if (declares) depth_--;
    if (declares) line("}");
    if (c.fallsThrough) line("[[fallthrough]];  // no break: Java runs on into the next case");
    depth_--;
  }
  commentsBefore(Pos{s.end.tab, s.end.line, s.end.col - 1});
  depth_--;
  line("}");
}

}  // namespace pde2cpp
