// parser_expr.cpp - Java expressions (JLS 15, precedence climbing) and types.
#include <cstring>

#include "parser_impl.h"

namespace pde2cpp {
namespace {

// Binary operators and their precedence (higher binds tighter), JLS 15.17-15.24.
int precedence(const Token& t) {
  if (t.kind == Tok::Ident) return t.text == "instanceof" ? 7 : 0;
  if (t.kind != Tok::Op) return 0;
  static const struct {
    const char* op;
    int prec;
  } table[] = {{"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4}, {"&", 5}, {"==", 6}, {"!=", 6}, {"<", 7},
               {">", 7},  {"<=", 7}, {">=", 7}, {"<<", 8}, {">>", 8}, {">>>", 8}, {"+", 9}, {"-", 9},
               {"*", 10}, {"/", 10}, {"%", 10}};
  for (const auto& e : table)
    if (t.text == e.op) return e.prec;
  return 0;
}

bool isAssignOp(const Token& t) {
  static const char* ops[] = {"=", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "<<=", ">>=", ">>>="};
  if (t.kind != Tok::Op) return false;
  for (const char* op : ops)
    if (t.text == op) return true;
  return false;
}

}  // namespace

bool Parser::isPrimitive(const std::string& s) const {
  return s == "int" || s == "float" || s == "double" || s == "long" || s == "boolean" || s == "char" ||
         s == "byte" || s == "short" || s == "color";
}

bool Parser::startsType() const { return cur().kind == Tok::Ident; }

int Parser::dims() {
  int n = 0;
  while (isOp("[") && at(1).kind == Tok::Op && at(1).text == "]") i_ += 2, n++;
  return n;
}

// < T, U<V> >, splitting >> and >>> where type arguments close (List<List<Integer>>).
void Parser::typeArgs(TypeName& t) {
  if (!isOp("<")) return;
  i_++;
  if (isOp(">")) {
    i_++;
    t.diamond = true;
    return;
  }
  for (;;) {
    if (isOp("?")) {
      error(cur().pos, "a wildcard type (?): name the element type, as in ArrayList<Ball>");
      i_++;
    }
    t.args.push_back(type("a type argument"));
    if (!accept(",")) break;
  }
  // Close one level; a >> or >>> token closes several: leave the rest for the outer levels.
  Token& close = toks_[i_];
  if (close.kind == Tok::Op && close.text.size() > 1 && close.text[0] == '>') {
    close.text = close.text.substr(1);
    close.pos.col++;
    return;
  }
  expect(">", "to close the type arguments");
}

TypeName Parser::type(const char* what) {
  TypeName t;
  t.pos = cur().pos;
  if (cur().kind != Tok::Ident) {
    error(cur().pos, std::string("expected ") + what + ", found '" + cur().text + "'");
    return t;
  }
  t.name = cur().text;
  i_++;
  if (!isPrimitive(t.name)) {
    if (t.name == "var") error(t.pos, "'var': write the variable's type (Processing's Java needs it)");
    while (isOp(".") && at(1).kind == Tok::Ident) t.name += "." + at(1).text, i_ += 2;
    typeArgs(t);
    if (isOp(".") && at(1).kind == Tok::Ident) {  // Map.Entry<K, V> written as Outer<..>.Inner
      while (isOp(".") && at(1).kind == Tok::Ident) t.name += "." + at(1).text, i_ += 2;
      typeArgs(t);
    }
  }
  t.dims = dims();
  if (isOp("...")) error(cur().pos, "a variable number of parameters (...): pass an array instead");
  return t;
}

// At a statement's start: a type followed by a name means a declaration (Java's rule too).
bool Parser::tryType(TypeName& out) {
  std::size_t save = i_;
  int errorsBefore = diag_.errors();
  if (cur().kind != Tok::Ident) return false;
  static const char* notTypes[] = {"return", "new", "this", "super", "true", "false", "null", "if", "else",
                                   "while", "for", "do", "switch", "case", "default", "break", "continue",
                                   "throw", "try", "catch", "finally", "instanceof", "import", "class",
                                   "interface", "enum", "synchronized", "assert"};
  for (const char* k : notTypes)
    if (cur().text == k) return false;
  // Look ahead without reporting: a type's tokens, then an identifier.
  std::size_t k = i_ + 1;
  int angle = 0;
  while (k < toks_.size()) {
    const Token& t = toks_[k];
    if (t.kind == Tok::Op && (t.text == "." || t.text == "," || t.text == "?") && (angle > 0 || t.text == ".")) { k++; continue; }
    if (t.kind == Tok::Ident && (angle > 0 || toks_[k - 1].text == ".")) { k++; continue; }
    if (t.kind == Tok::Op && t.text == "<") { angle++; k++; continue; }
    if (t.kind == Tok::Op && angle > 0 && (t.text == ">" || t.text == ">>" || t.text == ">>>")) {
      angle -= int(t.text.size());
      k++;
      if (angle < 0) return false;
      continue;
    }
    if (t.kind == Tok::Op && t.text == "[" && k + 1 < toks_.size() && toks_[k + 1].text == "]") { k += 2; continue; }
    break;
  }
  if (angle != 0 || k >= toks_.size() || toks_[k].kind != Tok::Ident) return false;
  const std::string& after = k + 1 < toks_.size() ? toks_[k + 1].text : "";
  if (after != "=" && after != ";" && after != "," && after != "[" && after != ":" && after != "(" && after != ")") return false;
  out = type("a type");
  if (diag_.errors() != errorsBefore) return true;  // a declaration, with its message
  (void)save;
  return true;
}

ExprP Parser::make(EK kind, Pos pos) {
  auto e = std::make_unique<Expr>();
  e->kind = kind;
  e->pos = pos;
  return e;
}

ExprP Parser::expr() {
  if (++depth_ > 400) {
    error(cur().pos, "this expression nests too deeply for pde2cpp (over 400 levels)");
    throw Abort();
  }
  ExprP e = assignment();
  depth_--;
  return e;
}

ExprP Parser::assignment() {
  // A lambda: x -> ..., (a, b) -> ...
  if (cur().kind == Tok::Ident && at(1).kind == Tok::Op && at(1).text == "->") {
    error(cur().pos, "a lambda expression (->): write a named function or a class instead");
    i_ += 2;
    expr();
    return make(EK::Literal, cur().pos);
  }
  ExprP lhs = conditional();
  if (isAssignOp(cur())) {
    Pos at = cur().pos;
    std::string op = cur().text;
    i_++;
    ExprP e = make(EK::Assign, lhs->pos);
    e->text = op;
    (void)at;
    e->kids.push_back(std::move(lhs));
    e->kids.push_back(assignment());  // right-associative
    e->end = prevEnd();
    return e;
  }
  return lhs;
}

ExprP Parser::conditional() {
  ExprP c = binary(1);
  if (!isOp("?")) return c;
  i_++;
  ExprP e = make(EK::Cond, c->pos);
  e->kids.push_back(std::move(c));
  e->kids.push_back(expr());
  expect(":", "in a ? : expression");
  e->kids.push_back(conditional());
  e->end = prevEnd();
  return e;
}

ExprP Parser::binary(int minPrec) {
  ExprP lhs = unary();
  for (;;) {
    int prec = precedence(cur());
    if (prec == 0 || prec < minPrec) return lhs;
    std::string op = cur().text;
    Pos opPos = cur().pos;
    i_++;
    if (op == "instanceof") {
      ExprP e = make(EK::InstanceOf, lhs->pos);
      e->kids.push_back(std::move(lhs));
      e->type = type("a type after instanceof");
      if (cur().kind == Tok::Ident && precedence(cur()) == 0 && !is("instanceof"))
        error(cur().pos, "a pattern (instanceof Type name): test with instanceof, then cast: Type name = (Type) x;");
      e->end = prevEnd();
      lhs = std::move(e);
      continue;
    }
    ExprP rhs = binary(prec + 1);  // left-associative
    ExprP e = make(EK::Binary, lhs->pos);
    e->text = op;
    (void)opPos;
    e->kids.push_back(std::move(lhs));
    e->kids.push_back(std::move(rhs));
    e->end = prevEnd();
    lhs = std::move(e);
  }
}

// (Type) x: a primitive type in parentheses is a cast; a class type is one when what follows
// cannot continue a parenthesised expression (JLS 15.16: not + or -).
bool Parser::castAhead() const {
  if (!isOp("(")) return false;
  std::size_t k = i_ + 1;
  if (k >= toks_.size() || toks_[k].kind != Tok::Ident) return false;
  bool primitive = isPrimitive(toks_[k].text);
  k++;
  int angle = 0;
  while (k < toks_.size()) {
    const Token& t = toks_[k];
    if (t.kind == Tok::Op && t.text == "." && !primitive && angle == 0 && k + 1 < toks_.size() && toks_[k + 1].kind == Tok::Ident) { k += 2; continue; }
    if (t.kind == Tok::Op && t.text == "<" && !primitive) { angle++; k++; continue; }
    if (angle > 0 && (t.kind == Tok::Ident || t.text == ",")) { k++; continue; }
    if (angle > 0 && (t.text == ">" || t.text == ">>")) { angle -= int(t.text.size()); k++; continue; }
    if (t.kind == Tok::Op && t.text == "[" && k + 1 < toks_.size() && toks_[k + 1].text == "]") { k += 2; continue; }
    break;
  }
  if (angle != 0 || k >= toks_.size() || toks_[k].text != ")") return false;
  if (primitive) return true;
  const Token& n = toks_[k + 1 < toks_.size() ? k + 1 : k];
  if (n.kind == Tok::Ident) return precedence(n) == 0;
  if (n.kind == Tok::Op) return n.text == "(" || n.text == "!" || n.text == "~";
  return n.kind != Tok::End;  // a literal
}

ExprP Parser::unary() {
  Pos p = cur().pos;
  if (isOp("+") || isOp("-") || isOp("!") || isOp("~")) {
    std::string op = cur().text;
    i_++;
    ExprP e = make(EK::Unary, p);
    e->text = op;
    e->kids.push_back(unary());
    e->end = prevEnd();
    return e;
  }
  if (isOp("++") || isOp("--")) {
    std::string op = cur().text;
    i_++;
    ExprP e = make(EK::PreIncDec, p);
    e->text = op;
    e->kids.push_back(unary());
    e->end = prevEnd();
    return e;
  }
  if (castAhead()) {
    i_++;
    ExprP e = make(EK::Cast, p);
    e->type = type("a type");
    expect(")", "to close the cast");
    e->kids.push_back(unary());
    e->end = prevEnd();
    return e;
  }
  return postfix(primary());
}

std::vector<ExprP> Parser::arguments() {
  std::vector<ExprP> args;
  expect("(", "before the arguments");
  if (!isOp(")")) {
    do args.push_back(expr());
    while (accept(","));
  }
  expect(")", "after the arguments");
  return args;
}

ExprP Parser::postfix(ExprP e) {
  for (;;) {
    if (isOp(".")) {
      i_++;
      if (isOp("<")) error(cur().pos, "explicit type arguments on a call (.<T>m()): leave them out");
      if (is("new")) error(cur().pos, "an inner-class creation (outer.new Inner()): create the class at the top level");
      if (is("class")) {
        error(cur().pos, "a class literal (Type.class): not supported (no reflection in the C++ port)");
        i_++;
        continue;
      }
      Pos namePos = cur().pos;
      std::string name = ident("a member name after '.'");
      if (isOp("(")) {
        ExprP c = make(EK::Call, e->pos);
        c->text = name;
        c->kids.push_back(std::move(e));
        for (auto& a : arguments()) c->kids.push_back(std::move(a));
        c->end = prevEnd();
        e = std::move(c);
      } else {
        ExprP f = make(EK::Field, e->pos);
        f->text = name;
        f->kids.push_back(std::move(e));
        f->end = prevEnd();
        (void)namePos;
        e = std::move(f);
      }
    } else if (isOp("[")) {
      i_++;
      ExprP x = make(EK::Index, e->pos);
      x->kids.push_back(std::move(e));
      x->kids.push_back(expr());
      expect("]", "to close the index");
      x->end = prevEnd();
      e = std::move(x);
    } else if (isOp("++") || isOp("--")) {
      ExprP x = make(EK::PostIncDec, e->pos);
      x->text = cur().text;
      i_++;
      x->kids.push_back(std::move(e));
      x->end = prevEnd();
      e = std::move(x);
    } else if (isOp("::")) {
      error(cur().pos, "a method reference (::): write a named function or a class instead");
      i_++;
      if (cur().kind == Tok::Ident) i_++;
    } else {
      return e;
    }
  }
}

ExprP Parser::primary() {
  const Token& t = cur();
  Pos p = t.pos;
  auto literal = [&](Lit kind) {
    ExprP e = make(EK::Literal, p);
    e->lit = kind;
    e->text = t.text;
    e->value = t.value;
    i_++;
    e->end = prevEnd();
    return e;
  };
  switch (t.kind) {
    case Tok::Int: return literal(Lit::Int);
    case Tok::Long: return literal(Lit::Long);
    case Tok::Float: return literal(Lit::Float);
    case Tok::Double: return literal(Lit::Double);
    case Tok::Char: return literal(Lit::Char);
    case Tok::String: return literal(Lit::String);
    case Tok::Color: return literal(Lit::Color);
    case Tok::End:
      error(p, "the text ends in the middle of an expression");
      throw Abort();
    default: break;
  }
  if (isOp("(")) {
    // (a, b) -> ... is a lambda
    std::size_t k = i_ + 1;
    int depth = 1;
    while (k < toks_.size() && depth > 0) {
      if (toks_[k].text == "(") depth++;
      if (toks_[k].text == ")") depth--;
      k++;
    }
    if (k < toks_.size() && toks_[k].text == "->") {
      error(p, "a lambda expression (->): write a named function or a class instead");
      i_ = k + 1;
      if (isOp("{")) block();
      else expr();
      return make(EK::Literal, p);
    }
    i_++;
    ExprP e = expr();
    expect(")", "to close the parenthesis");
    e->parens = true;
    return e;
  }
  if (t.kind == Tok::Ident) {
    if (t.text == "true" || t.text == "false") return literal(Lit::Bool);
    if (t.text == "null") return literal(Lit::Null);
    if (t.text == "new") {
      i_++;
      return creator(p);
    }
    if (t.text == "this" || t.text == "super") {
      bool isThis = t.text == "this";
      i_++;
      if (isOp("(")) {  // this(...) / super(...): a constructor's first statement
        ExprP c = make(EK::Call, p);
        c->text = isThis ? "this" : "super";
        c->kids.push_back(nullptr);
        for (auto& a : arguments()) c->kids.push_back(std::move(a));
        c->end = prevEnd();
        return c;
      }
      ExprP e = make(isThis ? EK::This : EK::Super, p);
      e->end = prevEnd();
      return e;
    }
    if (isPrimitive(t.text) && at(1).text == "(") {  // Processing's int(x), float(x), color(r, g, b)
      ExprP c = make(EK::Call, p);
      c->text = t.text;
      i_++;
      c->kids.push_back(nullptr);
      for (auto& a : arguments()) c->kids.push_back(std::move(a));
      c->end = prevEnd();
      return c;
    }
    if (isPrimitive(t.text) && t.text != "color") {
      error(p, "'" + t.text + "' here: a type where a value was expected");
      i_++;
      return make(EK::Literal, p);
    }
    static const char* reserved[] = {"goto", "const", "enum", "class", "interface", "switch", "case", "default",
                                     "if", "else", "for", "while", "do", "return", "break", "continue", "try",
                                     "catch", "finally", "throw", "import", "void", "static", "final", "public",
                                     "private", "protected", "abstract", "synchronized", "assert"};
    for (const char* r : reserved)
      if (t.text == r) {
        error(p, "'" + t.text + "' where a value was expected");
        i_++;
        throw Abort();
      }
    i_++;
    if (isOp("(")) {
      ExprP c = make(EK::Call, p);
      c->text = t.text;
      c->kids.push_back(nullptr);
      for (auto& a : arguments()) c->kids.push_back(std::move(a));
      c->end = prevEnd();
      return c;
    }
    ExprP e = make(EK::Name, p);
    e->text = t.text;
    e->end = prevEnd();
    return e;
  }
  if (isOp("{")) {
    error(p, "an array initialiser { ... } outside a declaration: write new int[] { ... }");
    return arrayLit();
  }
  error(p, "expected a value, found '" + t.text + "'");
  i_++;
  throw Abort();
}

// new Ball(...), new ArrayList<Ball>(), new float[n][m], new int[] {1, 2, 3}
ExprP Parser::creator(Pos p) {
  TypeName t;
  t.pos = cur().pos;
  if (cur().kind != Tok::Ident) {
    error(cur().pos, "expected a type after new");
    throw Abort();
  }
  t.name = cur().text;
  i_++;
  if (!isPrimitive(t.name)) {
    while (isOp(".") && at(1).kind == Tok::Ident) t.name += "." + at(1).text, i_ += 2;
    typeArgs(t);
  }
  if (isOp("[")) {
    ExprP e = make(EK::NewArray, p);
    while (isOp("[")) {
      i_++;
      if (isOp("]")) {
        i_++;
        t.dims++;
        continue;
      }
      if (t.dims > int(e->kids.size())) error(cur().pos, "a size after an empty []: sizes come first, as new int[3][]");
      e->kids.push_back(expr());
      expect("]", "to close the array size");
      t.dims++;
    }
    if (isOp("{")) {
      if (!e->kids.empty()) error(cur().pos, "an array with both a size and an initialiser: give one of them");
      e->init = arrayLit();
    } else if (e->kids.empty()) {
      error(cur().pos, "an array needs a size, new int[n], or values, new int[] {1, 2}");
    }
    e->type = t;
    e->end = prevEnd();
    return e;
  }
  ExprP e = make(EK::New, p);
  e->type = t;
  if (!isOp("(")) {
    error(cur().pos, "expected ( after new " + t.name);
    throw Abort();
  }
  for (auto& a : arguments()) e->kids.push_back(std::move(a));
  if (isOp("{")) {
    error(cur().pos, "an anonymous class (new " + t.name + "() { ... }): declare a named class that extends or implements " + t.name);
    int depth = 0;
    do {
      if (isOp("{")) depth++;
      if (isOp("}")) depth--;
      i_++;
    } while (depth > 0 && !atEnd());
  }
  e->end = prevEnd();
  return e;
}

ExprP Parser::arrayLit() {
  ExprP e = make(EK::ArrayLit, cur().pos);
  expect("{", "to open the array values");
  while (!isOp("}") && !atEnd()) {
    e->kids.push_back(isOp("{") ? arrayLit() : expr());
    if (!accept(",")) break;
  }
  expect("}", "to close the array values");
  e->end = prevEnd();
  return e;
}

}  // namespace pde2cpp
