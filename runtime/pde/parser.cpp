// parser.cpp - a tab's members (imports, fields, functions, classes) and Java's statements.
#include "parser.h"

#include "parser_impl.h"

namespace pde2cpp {

// One message per construct: after an error the parser is unsure where it is, so what it
// finds wrong before the next member of the sketch starts cleanly is not reported.
void Parser::error(Pos at, const std::string& message) {
  if (recovering_ || at.line == lastErrorLine_) return;
  lastErrorLine_ = at.line;
  recovering_ = true;
  diag_.error(at, message);
}

void Parser::expect(const char* text, const char* what) {
  if (accept(text)) return;
  const Token& t = cur();
  std::string found = t.kind == Tok::End ? "the end of the tab" : "'" + t.text + "'";
  // A missing ; is reported where the statement ended, as Processing does.
  Pos at = std::string(text) == ";" && i_ > 0 ? toks_[i_ - 1].end : t.pos;
  error(at, std::string("expected '") + text + "' " + what + ", found " + found);
  throw Abort();
}

std::string Parser::ident(const char* what) {
  if (cur().kind != Tok::Ident) {
    error(cur().pos, std::string("expected ") + what + ", found '" + cur().text + "'");
    throw Abort();
  }
  return toks_[i_++].text;
}

// After an error in the construct that began at token `start`: skip to where the braces it
// opened close again (then to the end of its statement).
void Parser::skipConstruct(std::size_t start) {
  int depth = 0;
  for (std::size_t k = start; k < i_ && k < toks_.size(); k++) {
    if (toks_[k].kind == Tok::Op && toks_[k].text == "{") depth++;
    if (toks_[k].kind == Tok::Op && toks_[k].text == "}") depth--;
  }
  if (depth <= 0) return recover();
  while (depth > 0 && !atEnd()) {
    if (isOp("{")) depth++;
    if (isOp("}")) depth--;
    i_++;
  }
}

void Parser::recover() {
  int depth = 0;
  while (!atEnd()) {
    if (isOp("{")) depth++;
    if (isOp("}")) {
      if (depth == 0) return;
      if (--depth == 0) {
        i_++;
        if (!isOp(";") && !isOp(")")) return;
      }
    }
    if (isOp(";") && depth == 0) {
      i_++;
      return;
    }
    i_++;
  }
}

Modifiers Parser::modifiers() {
  Modifiers m;
  for (;;) {
    if (isOp("@")) {
      i_++;
      std::string name = ident("an annotation name");
      if (name == "Override") m.override = true;
      if (isOp("(")) {  // @SuppressWarnings("unused"): skipped
        int depth = 0;
        do {
          if (isOp("(")) depth++;
          if (isOp(")")) depth--;
          i_++;
        } while (depth > 0 && !atEnd());
      }
      continue;
    }
    if (cur().kind != Tok::Ident) return m;
    const std::string& s = cur().text;
    if (s == "public") m.isPublic = true;
    else if (s == "private") m.isPrivate = true;
    else if (s == "protected") m.isProtected = true;
    else if (s == "static") m.isStatic = true;
    else if (s == "final") m.isFinal = true;
    else if (s == "abstract") m.isAbstract = true;
    else if (s == "synchronized" || s == "native" || s == "transient" || s == "volatile" || s == "strictfp") {
      error(cur().pos, "'" + s + "': not supported (a sketch runs on one thread); remove it");
    } else if (s == "default" && at(1).kind == Tok::Ident) {
      error(cur().pos, "a default method in an interface: put the body in each class that implements it");
    } else {
      return m;
    }
    i_++;
  }
}

// One item (a member or a statement) that may fail: its error has been reported, and the parse
// goes on after it (skipConstruct), so one mistake gives one message rather than a cascade.
// Past 50 errors the Abort goes on up. The position always moves (never a loop in place).
template <class F>
void Parser::oneItem(F parse) {
  std::size_t before = i_;
  try {
    parse();
  } catch (const Abort&) {
    if (diag_.errors() > 50) throw;
    skipConstruct(before);
  }
  if (i_ == before) i_++;
}

void Parser::tab() {
  try {
    while (!atEnd()) {
      recovering_ = false;
      oneItem([&] { member(nullptr); });
    }
  } catch (const Abort&) {
    // too many errors: the rest of the tab is not read
  }
}

// A method of a class (owner), or a function of the sketch (owner null), in source order.
void Parser::addMethod(ClassDecl* owner, std::unique_ptr<Method> m) {
  if (owner) {
    owner->order.push_back({'m', int(owner->methods.size())});
    owner->methods.push_back(std::move(m));
  } else {
    sketch_.members.push_back({Member::MethodM, int(sketch_.methods.size())});
    sketch_.methods.push_back(std::move(m));
  }
}

// One member of the sketch (owner null) or of a class.
void Parser::member(ClassDecl* owner) {
  Pos p = cur().pos;
  if (accept(";")) return;
  if (is("import")) {
    if (owner) error(p, "an import inside a class: put it at the top of the tab");
    i_++;
    if (is("static")) error(cur().pos, "import static: call the function with its class name (Math.abs(x))");
    Import imp;
    imp.pos = p;
    imp.name = ident("a name after import");
    while (accept(".")) imp.name += "." + (isOp("*") ? (i_++, std::string("*")) : ident("a name"));
    expect(";", "after the import");
    sketch_.members.push_back({Member::ImportM, int(sketch_.imports.size())});
    sketch_.imports.push_back(imp);
    return;
  }
  if (is("package")) {
    error(p, "a package declaration: a sketch has none; remove it");
    recover();
    return;
  }
  Modifiers mods = modifiers();
  if (is("class") || is("interface")) {
    auto c = classDecl(mods, p, owner);
    if (owner) {
      owner->order.push_back({'c', int(owner->inner.size())});
      owner->inner.push_back(std::move(c));
    } else {
      sketch_.members.push_back({Member::ClassM, int(sketch_.classes.size())});
      sketch_.classes.push_back(std::move(c));
    }
    return;
  }
  if (is("enum")) {
    error(p, "an enum: use int constants instead (final int RED = 0, GREEN = 1;)");
    recover();
    return;
  }
  if (isOp("{")) {
    if (owner) {
      error(p, "an initialiser block in a class: put its statements in the constructor");
      recover();
      return;
    }
  }
  if (isOp("<")) {
    error(p, "a generic function (<T>): write it for the type you use");
    recover();
    return;
  }
  // Constructor: the class's name and (.
  if (owner && cur().kind == Tok::Ident && cur().text == owner->name && at(1).text == "(") {
    i_++;
    auto m = method(mods, TypeName(), owner->name, p, owner);
    m->isCtor = true;
    addMethod(owner, std::move(m));
    return;
  }
  TypeName t;
  bool isVoid = is("void");
  if (isVoid) {
    t.name = "void";
    t.pos = cur().pos;
    i_++;
  }
  if (isVoid || tryType(t)) {
    Pos namePos = cur().pos;
    std::string name = ident("a name");
    if (isOp("(")) {
      addMethod(owner, method(mods, t, name, p, owner));
      return;
    }
    if (isVoid) {
      error(namePos, "'void' is only a function's return type");
      throw Abort();
    }
    Field f;
    f.mods = mods;
    f.pos = p;
    f.decl.type = t;
    f.decl.isFinal = mods.isFinal;
    f.decl.isStatic = mods.isStatic;
    i_--;  // back to the name
    declarators(f.decl, false);
    expect(";", "after the declaration");
    f.end = prevEnd();
    if (owner) {
      owner->order.push_back({'f', int(owner->fields.size())});
      owner->fields.push_back(std::move(f));
      return;
    }
    sketch_.members.push_back({Member::FieldM, int(sketch_.fields.size())});
    sketch_.fields.push_back(std::move(f));
    return;
  }
  if (owner) {
    error(p, "expected a field, a method or a constructor of " + owner->name + ", found '" + cur().text + "'");
    throw Abort();
  }
  if (mods.isStatic || mods.isFinal || mods.isPublic || mods.isPrivate) {
    error(p, "expected a declaration after the modifiers, found '" + cur().text + "'");
    throw Abort();
  }
  StmtP s = statement();  // static mode
  sketch_.members.push_back({Member::StatementM, int(sketch_.statements.size())});
  sketch_.statements.push_back(std::move(s));
}

std::unique_ptr<ClassDecl> Parser::classDecl(Modifiers mods, Pos p, ClassDecl* outer) {
  auto c = std::make_unique<ClassDecl>();
  c->mods = mods;
  c->pos = p;
  c->outer = outer;
  c->isInterface = is("interface");
  i_++;
  c->name = ident("the class's name");
  if (isOp("<")) {
    error(cur().pos, "a generic class (" + c->name + "<T>): write it for the type you use");
    TypeName ignored;
    typeArgs(ignored);
  }
  if (accept("extends")) {
    c->extends = type("the base class");
    if (c->isInterface) {  // interface A extends B, C
      c->implements.push_back(c->extends);
      c->extends = TypeName();
      while (accept(",")) c->implements.push_back(type("an interface"));
    }
  }
  if (accept("implements")) {
    do c->implements.push_back(type("an interface"));
    while (accept(","));
  }
  expect("{", "to open the class body");
  while (!isOp("}") && !atEnd()) oneItem([&] { member(c.get()); });
  c->end = cur().end;
  expect("}", "to close the class body");
  return c;
}

void Parser::params(Method& m) {
  expect("(", "before the parameters");
  if (!isOp(")")) {
    do {
      Param prm;
      Modifiers pm = modifiers();
      prm.isFinal = pm.isFinal;
      prm.type = type("a parameter type");
      prm.pos = cur().pos;
      prm.name = ident("a parameter name");
      prm.type.dims += dims();  // int a[]
      m.params.push_back(std::move(prm));
    } while (accept(","));
  }
  expect(")", "after the parameters");
}

std::unique_ptr<Method> Parser::method(Modifiers mods, TypeName ret, std::string name, Pos p, ClassDecl* owner) {
  auto m = std::make_unique<Method>();
  m->mods = mods;
  m->ret = ret;
  m->name = name;
  m->pos = p;
  m->owner = owner;
  params(*m);
  m->ret.dims += dims();  // int f()[] (old style)
  if (is("throws")) {
    i_++;
    do type("an exception type");
    while (accept(","));
  }
  if (isOp("{")) m->body = block();
  else expect(";", "after the function's declaration (or give it a body { ... })");
  m->end = prevEnd();
  return m;
}

StmtP Parser::simple(SK kind, Pos pos) {
  auto s = std::make_unique<Stmt>();
  s->kind = kind;
  s->pos = pos;
  return s;
}

StmtP Parser::block() {
  StmtP b = simple(SK::Block, cur().pos);
  expect("{", "to open the block");
  while (!isOp("}") && !atEnd()) oneItem([&] { b->body.push_back(statement()); });
  b->end = cur().end;
  expect("}", "to close the block");
  return b;
}

void Parser::declarators(VarDecl& d, bool needInit) {
  do {
    Declarator v;
    v.pos = cur().pos;
    v.name = ident("a variable name");
    v.extraDims = dims();
    if (accept("=")) v.init = isOp("{") ? arrayLit() : expr();
    else if (needInit) error(cur().pos, "expected '=' and a value");
    d.vars.push_back(std::move(v));
  } while (accept(","));
}

StmtP Parser::localDecl(TypeName type, bool isFinal, Pos pos) {
  StmtP s = simple(SK::Local, pos);
  s->decl.type = std::move(type);
  s->decl.isFinal = isFinal;
  declarators(s->decl, false);
  expect(";", "after the declaration");
  s->end = prevEnd();
  return s;
}

StmtP Parser::statement() {
  if (++depth_ > 300) {
    error(cur().pos, "statements nest too deeply for pde2cpp (over 300 levels)");
    throw Abort();
  }
  struct Leave {
    int& d;
    ~Leave() { d--; }
  } leave{depth_};
  Pos p = cur().pos;
  if (isOp("{")) return block();
  if (accept(";")) return simple(SK::Empty, p);
  if (cur().kind == Tok::Ident) {
    const std::string k = cur().text;
    if (k == "if") {
      i_++;
      StmtP s = simple(SK::If, p);
      expect("(", "after if");
      s->expr = expr();
      expect(")", "after the condition");
      s->body.push_back(statement());
      if (accept("else")) s->body.push_back(statement());
      s->end = prevEnd();
      return s;
    }
    if (k == "while") {
      i_++;
      StmtP s = simple(SK::While, p);
      expect("(", "after while");
      s->expr = expr();
      expect(")", "after the condition");
      s->body.push_back(statement());
      s->end = prevEnd();
      return s;
    }
    if (k == "do") {
      i_++;
      StmtP s = simple(SK::Do, p);
      s->body.push_back(statement());
      if (!accept("while")) error(cur().pos, "expected 'while' after do { ... }");
      expect("(", "after while");
      s->expr = expr();
      expect(")", "after the condition");
      expect(";", "after do { ... } while (...)");
      s->end = prevEnd();
      return s;
    }
    if (k == "for") {
      i_++;
      return forStatement(p);
    }
    if (k == "switch") {
      i_++;
      return switchStatement(p);
    }
    if (k == "return") {
      i_++;
      StmtP s = simple(SK::Return, p);
      if (!isOp(";")) s->expr = expr();
      expect(";", "after return");
      s->end = prevEnd();
      return s;
    }
    if (k == "break" || k == "continue") {
      i_++;
      StmtP s = simple(k == "break" ? SK::Break : SK::Continue, p);
      if (cur().kind == Tok::Ident) s->label = toks_[i_++].text;
      expect(";", k == "break" ? "after break" : "after continue");
      s->end = prevEnd();
      return s;
    }
    if (k == "throw") {
      i_++;
      StmtP s = simple(SK::Throw, p);
      s->expr = expr();
      expect(";", "after throw");
      s->end = prevEnd();
      return s;
    }
    if (k == "try") {
      error(p, "try/catch: not supported; check the value before the call instead (an exception stops the sketch with its line)");
      i_++;
      if (isOp("(")) recover();
      block();
      while (is("catch") || is("finally")) {
        if (accept("catch")) {
          int depth = 0;
          do {
            if (isOp("(")) depth++;
            if (isOp(")")) depth--;
            i_++;
          } while (depth > 0 && !atEnd());
        } else {
          i_++;
        }
        block();
      }
      return simple(SK::Empty, p);
    }
    if (k == "synchronized" || k == "assert") {
      error(p, k == "assert" ? "assert: not supported; use if (...) { println(...); exit(); }" : "synchronized: not supported (a sketch runs on one thread)");
      throw Abort();
    }
    if (k == "class" || k == "interface" || k == "enum" || k == "abstract") {
      error(p, "a class declared inside a function: declare it at the top level of a tab");
      throw Abort();
    }
    if (k == "else") {
      error(p, "'else' without an if before it");
      throw Abort();
    }
    if (k == "case" || k == "default") {
      error(p, "'" + k + "' outside a switch");
      throw Abort();
    }
    if (k == "yield") {
      error(p, "yield (a switch expression): use a switch statement that assigns a variable");
      throw Abort();
    }
    if (k == "final") {
      i_++;
      TypeName t;
      if (!tryType(t)) {
        error(cur().pos, "expected a variable declaration after final");
        throw Abort();
      }
      return localDecl(std::move(t), true, p);
    }
    if (at(1).kind == Tok::Op && at(1).text == ":" ) {  // label:
      StmtP s = simple(SK::Labeled, p);
      s->label = toks_[i_].text;
      i_ += 2;
      s->body.push_back(statement());
      s->end = prevEnd();
      return s;
    }
    TypeName t;
    if (tryType(t)) return localDecl(std::move(t), false, p);
  }
  StmtP s = simple(SK::Expr, p);
  s->expr = expr();
  EK kind = s->expr->kind;
  if (kind != EK::Assign && kind != EK::Call && kind != EK::New && kind != EK::PreIncDec && kind != EK::PostIncDec)
    error(s->expr->pos, "not a statement: this value is computed and then not used (Java rejects it)");
  expect(";", "after the statement");
  s->end = prevEnd();
  return s;
}

StmtP Parser::forStatement(Pos p) {
  expect("(", "after for");
  // for (Type x : list)
  std::size_t save = i_;
  bool isFinal = accept("final");
  TypeName t;
  if (tryType(t) && cur().kind == Tok::Ident && at(1).text == ":") {
    StmtP s = simple(SK::ForEach, p);
    s->decl.type = t;
    s->decl.isFinal = isFinal;
    Declarator v;
    v.pos = cur().pos;
    v.name = toks_[i_].text;
    i_ += 2;
    s->decl.vars.push_back(std::move(v));
    s->expr = expr();
    expect(")", "after the for-each's list");
    s->body.push_back(statement());
    s->end = prevEnd();
    return s;
  }
  i_ = save;
  StmtP s = simple(SK::For, p);
  if (!isOp(";")) {
    isFinal = accept("final");
    TypeName it;
    if (tryType(it)) {
      StmtP d = simple(SK::Local, cur().pos);
      d->decl.type = it;
      d->decl.isFinal = isFinal;
      declarators(d->decl, false);
      s->init.push_back(std::move(d));
    } else {
      do {
        StmtP e = simple(SK::Expr, cur().pos);
        e->expr = expr();
        s->init.push_back(std::move(e));
      } while (accept(","));
    }
  }
  expect(";", "after the for's start");
  if (!isOp(";")) s->expr = expr();
  expect(";", "after the for's condition");
  if (!isOp(")")) {
    do s->update.push_back(expr());
    while (accept(","));
  }
  expect(")", "after the for's update");
  s->body.push_back(statement());
  s->end = prevEnd();
  return s;
}

StmtP Parser::switchStatement(Pos p) {
  StmtP s = simple(SK::Switch, p);
  expect("(", "after switch");
  s->expr = expr();
  expect(")", "after the switch's value");
  expect("{", "to open the switch");
  while (!isOp("}") && !atEnd()) {
    SwitchCase c;
    c.pos = cur().pos;
    if (accept("default")) {
    } else if (accept("case")) {
      do c.labels.push_back(conditional());
      while (accept(","));
    } else {
      error(cur().pos, "expected 'case' or 'default' in the switch, found '" + cur().text + "'");
      throw Abort();
    }
    if (isOp("->")) {
      error(cur().pos, "a switch with -> cases: write case ...: and end each case with break;");
      throw Abort();
    }
    expect(":", "after the case");
    while (!is("case") && !is("default") && !isOp("}") && !atEnd()) oneItem([&] { c.body.push_back(statement()); });
    s->cases.push_back(std::move(c));
  }
  s->end = cur().end;
  expect("}", "to close the switch");
  return s;
}

void parseTab(const Lexed& lexed, Sketch& sketch, Diagnostics& diag) {
  Parser p(lexed, sketch, diag);
  try {
    p.tab();
  } catch (const Abort&) {
  }
}

void decideMode(Sketch& sketch, Diagnostics& diag) {
  sketch.staticMode = sketch.methods.empty();
  if (sketch.staticMode) {
    // The whole text is setup(): its variables are setup()'s locals, in their places.
    std::vector<StmtP> ordered;
    for (Member& m : sketch.members) {
      if (m.kind == Member::FieldM) {
        Field& f = sketch.fields[std::size_t(m.index)];
        auto s = std::make_unique<Stmt>();
        s->kind = SK::Local;
        s->pos = f.pos;
        s->end = f.end;
        s->decl = std::move(f.decl);
        ordered.push_back(std::move(s));
      } else if (m.kind == Member::StatementM) {
        ordered.push_back(std::move(sketch.statements[std::size_t(m.index)]));
      } else {
        continue;
      }
      m = {Member::StatementM, int(ordered.size()) - 1};
    }
    sketch.statements = std::move(ordered);
    sketch.fields.clear();
    return;
  }
  for (const Member& m : sketch.members)
    if (m.kind == Member::StatementM) {
      const Stmt& s = *sketch.statements[std::size_t(m.index)];
      diag.error(s.pos,
                 "a statement outside any function, in a sketch that has functions: move it into setup() or "
                 "draw() (Processing: \"mixing active and static modes\")");
      return;
    }
}

}  // namespace pde2cpp
