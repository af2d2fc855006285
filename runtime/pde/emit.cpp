// emit.cpp - the port's layout: includes, the sketch's variables, forward declarations, the
// classes (bases first), the functions in the sketch's order; comments kept where they were;
// #line directives in the build form.
//
// C++ needs a name declared before it is used, Java does not: so the port puts every variable
// of the sketch first, then a declaration of every function, then the classes, then the
// functions' bodies. Initialisers that call code (random(), new Ball()) run at the start of
// setup(), as Java runs them when the sketch object is made, before setup(): C++ would run them
// before main(), perhaps before the runtime they call is ready.
#include <algorithm>
#include <functional>

#include "emit_impl.h"

namespace pde2cpp {

Emitter::Emitter(Model& m, const std::vector<Lexed>& lexed, const EmitOptions& opt) : m_(m), lexed_(lexed), opt_(opt) {
  assignComments();
}

std::string Emitter::fileOf(int tab) const { return m_.sketch.tabs[std::size_t(tab)].path; }

// ---- output -------------------------------------------------------------------------------------------
void Emitter::raw(const std::string& text) {
  out_ += text;
  int n = int(std::count(text.begin(), text.end(), '\n'));
  outLine_ += n;
  mappedLine_ += n;
}

void Emitter::syncLine(Pos at) {
  if (opt_.print || at.line <= 0) return;
  if (mappedTab_ == at.tab && mappedLine_ == at.line) return;
  std::string path = fileOf(at.tab);
  std::string escaped;
  for (char c : path) escaped += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  out_ += "#line " + std::to_string(at.line) + " \"" + escaped + "\"\n";
  outLine_++;
  mappedTab_ = at.tab;
  mappedLine_ = at.line;
}

void Emitter::line(const std::string& text, Pos at) {
  syncLine(at);
  raw((text.empty() ? "" : indent() + text) + "\n");
}

namespace {
bool before(Pos a, Pos b) { return a.line < b.line || (a.line == b.line && a.col < b.col); }
bool same(Pos a, Pos b) { return a.tab == b.tab && a.line == b.line && a.col == b.col; }

// A comment's text, re-indented: the lines of a /* */ block keep their shape.
std::vector<std::string> commentLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t nl = text.find('\n', at);
    std::string l = text.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(l);
    if (nl == std::string::npos) break;
    at = nl + 1;
  }
  // strip the common indentation of the continuation lines
  std::size_t common = std::string::npos;
  for (std::size_t i = 1; i < lines.size(); i++) {
    std::size_t k = lines[i].find_first_not_of(" \t");
    if (k != std::string::npos) common = std::min(common, k);
  }
  for (std::size_t i = 1; i < lines.size(); i++)
    if (common != std::string::npos && lines[i].size() >= common) lines[i] = " " + lines[i].substr(common);
  return lines;
}

void starts(const Stmt& s, std::vector<Pos>& out) {
  out.push_back(s.pos);
  if (s.kind == SK::Block) out.push_back(Pos{s.end.tab, s.end.line, s.end.col - 1});  // its }
  for (auto& b : s.body) starts(*b, out);
  for (auto& b : s.init) starts(*b, out);
  for (auto& c : s.cases) {
    out.push_back(c.pos);
    for (auto& b : c.body) starts(*b, out);
  }
  if (s.kind == SK::Switch) out.push_back(Pos{s.end.tab, s.end.line, s.end.col - 1});
}
void starts(const Method& m, std::vector<Pos>& out) {
  out.push_back(m.pos);
  if (m.body) starts(*m.body, out);
}
void starts(const ClassDecl& c, std::vector<Pos>& out) {
  out.push_back(c.pos);
  out.push_back(Pos{c.end.tab, c.end.line, c.end.col - 1});
  for (auto& f : c.fields) out.push_back(f.pos);
  for (auto& m : c.methods) starts(*m, out);
  for (auto& i : c.inner) starts(*i, out);
}
}  // namespace

// Each comment belongs to the first construct (member, statement, closing brace) after it: it
// is written just before that construct, wherever the port puts it.
void Emitter::assignComments() {
  std::vector<std::vector<Pos>> all(lexed_.size());
  const Sketch& sk = m_.sketch;
  for (auto& f : sk.fields) all[std::size_t(f.pos.tab)].push_back(f.pos);
  for (auto& m : sk.methods) starts(*m, all[std::size_t(m->pos.tab)]);
  for (auto& c : sk.classes) starts(*c, all[std::size_t(c->pos.tab)]);
  for (auto& s : sk.statements) starts(*s, all[std::size_t(s->pos.tab)]);
  for (auto& i : sk.imports) all[std::size_t(i.pos.tab)].push_back(i.pos);
  owner_.resize(lexed_.size());
  emitted_.resize(lexed_.size());
  for (std::size_t t = 0; t < lexed_.size(); t++) {
    std::vector<Pos>& v = all[t];
    std::sort(v.begin(), v.end(), before);
    for (const Comment& c : lexed_[t].comments) {
      auto it = std::upper_bound(v.begin(), v.end(), c.pos, before);
      owner_[t].push_back(it == v.end() ? Pos{int(t), 1 << 30, 0} : *it);
      emitted_[t].push_back(false);
    }
  }
}

// The line of the first comment that belongs to the construct at `at` (its own line if none).
int Emitter::firstCommentLine(Pos at) const {
  if (at.tab < 0 || std::size_t(at.tab) >= lexed_.size()) return at.line;
  const auto& cs = lexed_[std::size_t(at.tab)].comments;
  for (std::size_t k = 0; k < cs.size(); k++)
    if (!emitted_[std::size_t(at.tab)][k] && same(owner_[std::size_t(at.tab)][k], at)) return cs[k].pos.line;
  return at.line;
}

// The comments that belong to the construct at `at`; returns the last one's end line (or -1).
int Emitter::commentsBefore(Pos at) {
  if (at.tab < 0 || std::size_t(at.tab) >= lexed_.size()) return -1;
  const auto& cs = lexed_[std::size_t(at.tab)].comments;
  int lastLine = -1;
  for (std::size_t k = 0; k < cs.size(); k++) {
    if (emitted_[std::size_t(at.tab)][k] || !same(owner_[std::size_t(at.tab)][k], at)) continue;
    emitted_[std::size_t(at.tab)][k] = true;
    const Comment& c = cs[k];
    if (lastLine >= 0 && c.pos.line > lastLine + 1) line("");  // keep a blank line between groups
    syncLine(c.pos);
    for (const std::string& l : commentLines(c.text)) raw(indent() + l + "\n");
    lastLine = c.end.line;
  }
  return lastLine;
}

// Comments after the code on `end`'s line, appended to the line just written.
void Emitter::trailingComments(Pos end) {
  if (end.tab < 0 || std::size_t(end.tab) >= lexed_.size()) return;
  const auto& cs = lexed_[std::size_t(end.tab)].comments;
  std::string tail;
  for (std::size_t k = 0; k < cs.size(); k++) {
    const Comment& c = cs[k];
    if (emitted_[std::size_t(end.tab)][k] || c.pos.line != end.line || c.ownLine || before(c.pos, end) ||
        c.text.find('\n') != std::string::npos)
      continue;
    emitted_[std::size_t(end.tab)][k] = true;
    tail += "  " + c.text;
  }
  if (tail.empty() || out_.empty() || out_.back() != '\n') return;
  out_.pop_back();
  out_ += tail + "\n";
}

// ---- the sketch's variables ---------------------------------------------------------------------------
// An initialiser C++ can run before main(): no call, no object of the sketch's, nothing read from
// a variable that is set later.
bool Emitter::staticSafe(const Expr& e) const {
  switch (e.kind) {
    case EK::Literal: return true;
    case EK::Name:
      if (!e.var) return false;
      if (e.var->kind == Var::Api) return e.var->isFinal;
      if (e.var->kind == Var::Global) {
        auto it = std::find(prologue_.begin(), prologue_.end(), nullptr);
        (void)it;
        for (const Field& f : m_.sketch.fields)
          for (const Declarator& d : f.decl.vars)
            if (d.var == e.var) return !d.init || std::find(prologue_.begin(), prologue_.end(), d.init.get()) == prologue_.end();
      }
      return e.var->constant.has_value();
    case EK::Call: return false;
    case EK::New: {
      if (!e.t || e.t->kind != Type::Lib) return false;
      for (auto& k : e.kids)
        if (!staticSafe(*k)) return false;
      return true;
    }
    case EK::Field:
      return e.var && e.var->kind == Var::Api && e.var->isFinal;
    default:
      for (auto& k : e.kids)
        if (k && !staticSafe(*k)) return false;
      if (e.init && !staticSafe(*e.init)) return false;
      return e.kind != EK::Index && e.kind != EK::Assign && e.kind != EK::PreIncDec && e.kind != EK::PostIncDec;
  }
}

void Emitter::globals() {
  Pos prevEnd;
  bool any = false;
  for (const Member& mem : m_.sketch.members) {
    if (mem.kind != Member::FieldM) continue;
    Field& f = m_.sketch.fields[std::size_t(mem.index)];
    if (!any) line("");
    any = true;
    commentsBefore(f.pos);
    // One declaration per type (int a[] and int b differ), C++ style.
    std::vector<std::string> parts;
    const Type* t = nullptr;
    auto flush = [&]() {
      if (parts.empty()) return;
      bool isConst = f.decl.isFinal && t->isPrimitive();
      for (const Declarator& d : f.decl.vars)
        if (!d.init || std::find(prologue_.begin(), prologue_.end(), d.init.get()) != prologue_.end() || !d.var->constant)
          isConst = false;
      std::string s = (isConst ? "const " : "") + typeFor(t) + " ";
      for (std::size_t i = 0; i < parts.size(); i++) s += (i ? ", " : "") + parts[i];
      line(s + ";", f.pos);
      parts.clear();
    };
    for (Declarator& d : f.decl.vars) {
      if (t && d.var->type != t) flush();
      t = d.var->type;
      std::string p = d.var->cpp;
      if (d.init) {
        if (staticSafe(*d.init)) {
          p += " = " + (d.init->kind == EK::ArrayLit ? arrayLit(*d.init, t) : expr(*d.init));
        } else {
          prologue_.push_back(d.init.get());
          p += "";  // set at the start of setup()
        }
      }
      parts.push_back(p);
    }
    flush();
    bool moved = false;
    for (const Declarator& d : f.decl.vars)
      if (d.init && std::find(prologue_.begin(), prologue_.end(), d.init.get()) != prologue_.end()) moved = true;
    trailingComments(f.end);
    if (moved && opt_.print) {
      out_.pop_back();
      out_ += "  // set at the start of setup(), as Java sets it before setup() runs\n";
    }
    prevEnd = f.end;
  }
}

void Emitter::prototypes() {
  std::vector<Func*> protos;
  for (Func* f : m_.userFuncs)
    if (!f->isCallback || f->name == "settings") protos.push_back(f);
  if (protos.empty()) return;
  line("");
  for (Func* f : protos) line(signature(f, *f->decl, false, false) + ";");
}

// ---- classes ------------------------------------------------------------------------------------------
namespace {
// Classes a piece of code needs complete (members used, objects made).
void classesUsed(const Expr& e, std::set<const ClassInfo*>& out) {
  if (e.t && e.t->kind == Type::Class && (e.kind == EK::New || e.kind == EK::Field || e.kind == EK::Call || e.kind == EK::Cast))
    out.insert(e.t->cls);
  if (e.kind == EK::Field || e.kind == EK::Call)
    if (!e.kids.empty() && e.kids[0] && e.kids[0]->t && e.kids[0]->t->kind == Type::Class) out.insert(e.kids[0]->t->cls);
  if (e.kind == EK::InstanceOf || e.kind == EK::Cast)
    if (e.t && e.t->kind == Type::Class) out.insert(e.t->cls);
  for (auto& k : e.kids)
    if (k) classesUsed(*k, out);
  if (e.init) classesUsed(*e.init, out);
}
void classesUsed(const Stmt& s, std::set<const ClassInfo*>& out) {
  if (s.expr) classesUsed(*s.expr, out);
  for (auto& d : s.decl.vars)
    if (d.init) classesUsed(*d.init, out);
  for (auto& b : s.body) classesUsed(*b, out);
  for (auto& b : s.init) classesUsed(*b, out);
  for (auto& u : s.update) classesUsed(*u, out);
  for (auto& c : s.cases)
    for (auto& b : c.body) classesUsed(*b, out);
}
}  // namespace

// Does a method body use a class written after `c` (so it must be written after every class)?
bool Emitter::needsLater(const Method& md, const ClassInfo* c) const {
  if (!md.body) return false;
  std::set<const ClassInfo*> used;
  classesUsed(*md.body, used);
  for (const ClassInfo* u : used)
    if (u != c && std::find(writtenClasses_.begin(), writtenClasses_.end(), u) == writtenClasses_.end()) return true;
  return false;
}

void Emitter::classes() {
  // bases before the classes that extend them, and a class before one whose fields create it
  std::vector<ClassInfo*> order;
  std::set<ClassInfo*> done, visiting;
  std::function<void(ClassInfo*)> visit = [&](ClassInfo* c) {
    if (done.count(c) || visiting.count(c)) return;
    visiting.insert(c);
    if (c->base) visit(c->base);
    for (ClassInfo* i : c->interfaces) visit(i);
    std::set<const ClassInfo*> used;
    for (Field& f : c->decl->fields)
      for (Declarator& d : f.decl.vars)
        if (d.init) classesUsed(*d.init, used);
    for (const ClassInfo* u : used)
      if (u != c) visit(const_cast<ClassInfo*>(u));
    visiting.erase(c);
    done.insert(c);
    order.push_back(c);
  };
  for (auto& c : m_.classes) visit(&c);
  for (ClassInfo* c : order) {
    classDef(c);
    writtenClasses_.push_back(c);
  }
}

void Emitter::classDef(ClassInfo* c) {
  ClassDecl& d = *c->decl;
  cls_ = c;
  line("");
  commentsBefore(d.pos);
  std::string head = "class " + c->cpp;
  std::vector<std::string> bases;
  if (c->base) bases.push_back("public " + c->base->cpp);
  else if (!c->isInterface) bases.push_back("public Object");
  for (ClassInfo* i : c->interfaces) bases.push_back("public " + i->cpp);
  for (std::size_t i = 0; i < bases.size(); i++) head += (i ? ", " : " : ") + bases[i];
  line(head + " {", d.pos);
  line(" public:");
  depth_++;
  if (c->isInterface) line("virtual ~" + c->cpp + "() = default;");
  Pos prev = d.pos;
  auto gap = [&](Pos at, Pos end) {  // the student's blank line between two members stays
    if (prev.line > 0 && at.line > prev.line + 1 && !lastLineBlank()) raw("\n");
    prev = end;
  };
  for (auto [kind, index] : d.order) {
    if (kind == 'f') {
      Field& f = d.fields[std::size_t(index)];
      gap(f.pos, f.end);
      commentsBefore(f.pos);
      const Type* t = nullptr;
      std::vector<std::string> parts;
      bool isStatic = f.decl.isStatic || c->isInterface;
      auto flush = [&]() {
        if (parts.empty()) return;
        bool constant = f.decl.isFinal && t->isPrimitive() && isStatic;
        for (const Declarator& v : f.decl.vars)
          if (!v.var->constant) constant = false;
        std::string s = isStatic ? (constant ? "static constexpr " : "static inline ") : "";
        s += typeFor(t) + " ";
        for (std::size_t i = 0; i < parts.size(); i++) s += (i ? ", " : "") + parts[i];
        line(s + ";", f.pos);
        parts.clear();
      };
      for (Declarator& v : f.decl.vars) {
        if (t && v.var->type != t) flush();
        t = v.var->type;
        std::string p = v.var->cpp;
        if (v.init) p += " = " + (v.init->kind == EK::ArrayLit ? arrayLit(*v.init, t) : expr(*v.init));
        else if (t->kind == Type::Boolean) p += " = false";  // Java's default value
        else if (t->isPrimitive()) p += " = 0";
        parts.push_back(p);
      }
      flush();
      trailingComments(f.end);
    } else if (kind == 'm') {
      Method& md = *d.methods[std::size_t(index)];
      gap(md.pos, md.end);
      if (needsLater(md, c)) later_.push_back({md.func, &md});  // declared here, written after the classes
      method(md.func, md, true, false);
    }
  }
  depth_--;
  line("};");
  cls_ = nullptr;
}

std::string Emitter::signature(Func* f, Method& md, bool inClass, bool qualified) {
  std::string s;
  bool overridesObject = f->owner && !f->overrides &&
                         ((f->name == "toString" && f->params.empty()) || (f->name == "hashCode" && f->params.empty()) ||
                          (f->name == "equals" && f->params.size() == 1 && f->params[0]->kind == Type::Lib));
  if (inClass) {
    if (f->isStatic) s += "static ";
    else if (f->isVirtual && !f->overrides && !overridesObject) s += "virtual ";
  }
  if (!md.isCtor) s += typeFor(f->ret) + " ";
  s += (qualified ? f->owner->cpp + "::" : "") + (md.isCtor ? f->owner->cpp : f->cpp) + "(";
  for (std::size_t i = 0; i < md.params.size(); i++) {
    std::string pt = typeFor(f->params[i]);
    if (overridesObject && f->name == "equals") pt = "const Ref<Object>&";
    s += (i ? ", " : "") + pt + " " + md.params[i].var->cpp;
  }
  s += ")";
  if (inClass && (f->overrides || overridesObject)) s += " override";
  if (inClass && f->isAbstract) s += " = 0";
  return s;
}

void Emitter::method(Func* f, Method& md, bool inClass, bool outOfLine) {
  bool later = inClass && std::find_if(later_.begin(), later_.end(), [&](auto& p) { return p.first == f; }) != later_.end();
  if (inClass) commentsBefore(md.pos);
  std::string sig = signature(f, md, inClass && !outOfLine, outOfLine);
  if (!md.body || (inClass && later)) {
    line(sig + ";", md.pos);
    if (!md.body) trailingComments(md.end);
    return;
  }
  // constructor: super(...) / this(...) goes to the initialiser list, as C++ writes it
  std::string init;
  if (md.isCtor && !md.body->body.empty()) {
    Stmt& first = *md.body->body[0];
    if (first.kind == SK::Expr && first.expr->kind == EK::Call && !first.expr->kids[0] &&
        (first.expr->text == "super" || first.expr->text == "this")) {
      const ClassInfo* target = first.expr->text == "this" ? f->owner : f->owner->base;
      init = " : " + target->cpp + "(" + callArgs(*first.expr, 1, first.expr->func, true) + ")";
    }
  }
  func_ = f;
  temps_.clear();
  line(sig + init + " {", md.pos);
  body(*md.body, f, &md);
  func_ = nullptr;
}

// ---- functions ----------------------------------------------------------------------------------------
void Emitter::setupPrologue() {
  if (prologue_.empty()) return;
  if (opt_.print) line("// the sketch's variables, set as Java sets them before setup() runs");
  for (Expr* init : prologue_)
    for (const Field& f : m_.sketch.fields)
      for (const Declarator& d : f.decl.vars) {
        if (d.init.get() != init) continue;
        // a variable of another tab: its file in the frame, so an exception names it
        bool otherTab = !opt_.print && d.pos.tab != 0;
        if (otherTab) {
          line("{");
          depth_++;
          line("pde::Frame frame_(\"the sketch's variables\", \"" + m_.sketch.tabs[std::size_t(d.pos.tab)].name + "\");");
        }
        for (const std::string& t : hoistFor(init, nullptr)) line(t, d.pos);
        std::string value = init->kind == EK::ArrayLit ? arrayLit(*init, d.var->type) : expr(*init);
        std::string mark = opt_.print || !init->eff.throws ? "" : "pde::line = " + std::to_string(d.pos.line) + "; ";
        line(mark + d.var->cpp + " = " + value + ";", d.pos);
        if (otherTab) {
          depth_--;
          line("}");
        }
      }
}

void Emitter::functions() {
  bool wroteSetup = false;
  for (const Member& mem : m_.sketch.members) {
    if (mem.kind != Member::MethodM) continue;
    Method& md = *m_.sketch.methods[std::size_t(mem.index)];
    line("");
    commentsBefore(md.pos);
    if (md.func->name == "setup" && md.params.empty()) wroteSetup = true;
    method(md.func, md, false, false);
  }
  if (m_.sketch.staticMode) {
    // static mode: the whole text is setup(), which ends with noLoop(), as Processing runs it
    line("");
    if (opt_.print) line("// Static mode: the sketch's statements are setup(); Processing then stops the loop.");
    func_ = nullptr;
    temps_.clear();
    line("void setup() {");
    depth_++;
    if (!opt_.print) line("pde::Frame frame_(\"setup\", \"" + m_.sketch.tabs[0].name + "\");");
    for (auto& s : m_.sketch.statements) stmt(*s);
    line("noLoop();");
    depth_--;
    line("}");
    wroteSetup = true;
  }
  if (!wroteSetup && (!prologue_.empty() || m_.has("settings"))) {
    line("");
    if (opt_.print) line("// setup(): the sketch has none; this one sets its variables first, as Java does.");
    line("void setup() {");
    depth_++;
    if (!opt_.print) line("pde::Frame frame_(\"setup\", \"" + m_.sketch.tabs[0].name + "\");");
    setupPrologue();
    if (m_.has("settings")) line("settings();");
    depth_--;
    line("}");
  }
  if (!m_.has("draw")) {
    line("");
    if (opt_.print) line("// The sketch has no draw(): nothing more happens after setup(), as in Processing.");
    line("void draw() {}");
  }
}

std::string Emitter::run() {
  const Sketch& sk = m_.sketch;
  std::string tabs;
  for (std::size_t i = 0; i < sk.tabs.size(); i++) tabs += (i ? ", " : "") + sk.tabs[i].name;
  if (opt_.print) {
    raw("// " + opt_.sketchName + ".cpp - the Processing sketch " + opt_.sketchName + " (" + tabs + "), in C++.\n");
    raw("// Written by pde2cpp --print: pde/java.h gives it Java's meaning (see the porting guide).\n");
  } else {
    raw("// Generated by pde2cpp from " + tabs + ": edit the .pde files, not this one.\n");
  }
  raw("#include \"processing.h\"\n#include \"pde/java.h\"\n");
  // The main tab's first comment (the sketch's description) stays at the top.
  if (!sk.members.empty()) {
    const Member& first = sk.members.front();
    Pos p;
    switch (first.kind) {
      case Member::FieldM: p = sk.fields[std::size_t(first.index)].pos; break;
      case Member::MethodM: p = sk.methods[std::size_t(first.index)]->pos; break;
      case Member::ClassM: p = sk.classes[std::size_t(first.index)]->pos; break;
      case Member::StatementM: p = sk.statements[std::size_t(first.index)]->pos; break;
      case Member::ImportM: p = sk.imports[std::size_t(first.index)].pos; break;
    }
    if (p.tab == 0) {
      line("");
      commentsBefore(p);
    }
  }
  for (const Import& imp : sk.imports) commentsBefore(imp.pos);  // a comment on an import goes with it
  if (!m_.classes.empty()) {
    line("");
    for (const ClassInfo& c : m_.classes) line("class " + c.cpp + ";");
  }
  globals();
  prototypes();
  classes();
  functions();
  for (auto& [f, md] : later_) {
    line("");
    cls_ = f->owner;
    commentsBefore(md->pos);
    method(f, *md, false, true);
    cls_ = nullptr;
  }
  return out_;
}

std::string emit(Model& m, const std::vector<Lexed>& lexed, const EmitOptions& opt) {
  Emitter e(m, lexed, opt);
  return e.run();
}

}  // namespace pde2cpp
