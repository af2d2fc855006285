// check.cpp - declarations: Processing's API, the sketch's classes, fields and functions, their
// types, overrides, and the C++ names they get.
#include "check.h"

#include <functional>

#include "check_impl.h"

namespace pde2cpp {

namespace {
const char* const kCallbacks[] = {"setup", "draw", "settings", "keyPressed", "keyReleased", "keyTyped",
                                  "mousePressed", "mouseReleased", "mouseMoved", "mouseDragged", "mouseClicked"};
}

bool Model::has(const char* callback) const {
  for (auto [it, end] = sketchFuncs.equal_range(callback); it != end; ++it)
    if (it->second->params.empty()) return true;
  return false;
}

const Type* Checker::fail(Pos at, const std::string& message) {
  d_.error(at, message);
  return T.error();
}

// A type in a library declaration ("int", "E", "ArrayList<E>", "Map.Entry<K,V>", "float[]").
const Type* Checker::specType(const std::string& spec, const Subst& s) {
  std::string t = spec;
  int dims = 0;
  while (t.size() > 2 && t.compare(t.size() - 2, 2, "[]") == 0) t.resize(t.size() - 2), dims++;
  const Type* base = nullptr;
  std::size_t lt = t.find('<');
  std::string head = lt == std::string::npos ? t : t.substr(0, lt);
  static const std::map<std::string, Type::Kind> prims = {
      {"void", Type::Void},   {"boolean", Type::Boolean}, {"byte", Type::Byte},   {"short", Type::Short},
      {"char", Type::Char},   {"int", Type::Int},         {"long", Type::Long},   {"float", Type::Float},
      {"double", Type::Double}};
  static const std::map<std::string, Type::Kind> boxes = {{"Integer", Type::Int},     {"Float", Type::Float},
                                                          {"Boolean", Type::Boolean}, {"Character", Type::Char},
                                                          {"Double", Type::Double},   {"Long", Type::Long}};
  if (auto it = s.find(head); it != s.end()) base = it->second;
  else if (auto p = prims.find(head); p != prims.end()) base = T.prim(p->second);
  else if (auto b = boxes.find(head); b != boxes.end()) base = T.boxed(T.prim(b->second));
  else if (head == "color") base = T.color();
  else if (const LibClass* l = libClass(head)) {
    std::vector<const Type*> args;
    if (lt != std::string::npos) {
      std::string inner = t.substr(lt + 1, t.size() - lt - 2);
      int depth = 0;
      std::string cur;
      for (char ch : inner + ",") {
        if (ch == '<') depth++;
        if (ch == '>') depth--;
        if (ch == ',' && depth == 0) {
          args.push_back(specType(cur, s));
          cur.clear();
        } else if (ch != ' ') {
          cur += ch;
        }
      }
    }
    base = T.lib(l, args);
  } else {
    base = T.error();  // e.g. PApplet: only `this` matches it (see call())
  }
  for (int i = 0; i < dims; i++) base = T.array(base);
  return base;
}

Subst Checker::substOf(const Type* receiver) const {
  Subst s;
  if (receiver && receiver->kind == Type::Lib)
    for (std::size_t i = 0; i < receiver->lib->typeParams.size() && i < receiver->args.size(); i++)
      s[receiver->lib->typeParams[i]] = receiver->args[i];
  return s;
}

Func* Checker::libFunc(const LibEntry& e, const Type* receiver, const LibClass* owner) {
  auto key = std::make_pair(&e, receiver);
  if (auto it = m_.libFuncs.find(key); it != m_.libFuncs.end()) return it->second;
  Subst s = substOf(receiver);
  m_.funcs.emplace_back();
  Func* f = &m_.funcs.back();
  f->kind = Func::Api;
  f->name = e.name;
  f->cpp = e.cpp.empty() ? e.name : e.cpp;
  f->api = &e;
  f->libOwner = owner;
  f->isStatic = e.kind == LibEntry::StaticMethod;
  f->ret = e.kind == LibEntry::Ctor ? receiver : specType(e.ret, s);
  for (std::size_t i = 0; i < e.params.size(); i++) {
    f->params.push_back(specType(e.params[i], s));
    f->paramNames.push_back(e.paramNames[i]);
  }
  f->effects.reads = e.reads;
  f->effects.writes = e.writes;
  f->effects.throws = e.throws;
  m_.libFuncs[key] = f;
  return f;
}

void Checker::declareApi() {
  for (const LibEntry& e : sketchApi()) {
    if (e.kind == LibEntry::Function) {
      Func* f = libFunc(e, nullptr, nullptr);
      m_.apiFuncs.insert({e.name, f});
      m_.globalNames.insert(e.name);
    } else {
      m_.vars.emplace_back();
      Var* v = &m_.vars.back();
      v->kind = Var::Api;
      v->name = e.name;
      v->cpp = e.cpp.empty() ? e.name : e.cpp;
      v->type = specType(e.ret, {});
      v->api = &e;
      v->isFinal = e.kind == LibEntry::Constant;
      m_.apiVars[e.name] = v;
      m_.globalNames.insert(e.name);
    }
  }
  for (const char* n : {"mouseIsPressed", "keyIsPressed", "boolean", "Array", "ArrayList", "HashMap", "IntList",
                        "FloatList", "StringList", "MapEntry", "Object", "Ref", "String", "newArray", "pde", "std",
                        "color"})
    m_.globalNames.insert(n);
}

std::string Checker::uniqueGlobal(const std::string& name) {
  std::string n = name;
  while (reservedInCpp(n) || m_.globalNames.count(n)) n += "_";
  m_.globalNames.insert(n);
  return n;
}

void Checker::declareClasses() {
  // every class, inner ones too, by its simple name (a sketch's classes share one namespace)
  std::vector<ClassDecl*> all;
  std::function<void(ClassDecl*)> walk = [&](ClassDecl* c) {
    all.push_back(c);
    for (auto& in : c->inner) walk(in.get());
  };
  for (auto& c : m_.sketch.classes) walk(c.get());
  for (ClassDecl* c : all) {
    if (m_.classByName.count(c->name) || libClass(c->name)) {
      d_.error(c->pos, "a class named " + c->name + " already exists: give this one another name");
      continue;
    }
    m_.classes.emplace_back();
    ClassInfo* ci = &m_.classes.back();
    ci->name = c->name;
    ci->cpp = uniqueGlobal(c->name);
    ci->decl = c;
    ci->isInterface = c->isInterface;
    ci->isAbstract = c->mods.isAbstract || c->isInterface;
    ci->tab = c->pos.tab;
    c->info = ci;
    m_.classByName[c->name] = ci;
    if (c->outer && !c->mods.isStatic && !c->isInterface) {
      // A non-static inner class of a class can use the outer object's members; C++ cannot.
      // Allowed when it does not (checked as its body is: an outer field is not found).
    }
  }
  for (ClassDecl* c : all) {
    ClassInfo* ci = c->info;
    if (!ci) continue;
    if (!c->extends.empty()) {
      const Type* b = resolveType(c->extends);
      if (b->kind == Type::Class && !b->cls->isInterface) ci->base = b->cls;
      else if (b->kind == Type::Class) d_.error(c->extends.pos, c->name + " extends the interface " + b->cls->name + ": write implements");
      else if (!b->isError()) d_.error(c->extends.pos, c->name + " extends " + b->java() + ": a class can extend only a class of the sketch");
    }
    for (const TypeName& i : c->implements) {
      const Type* t = resolveType(i);
      if (t->kind == Type::Class && t->cls->isInterface) ci->interfaces.push_back(t->cls);
      else if (!t->isError()) d_.error(i.pos, c->name + " implements " + t->java() + ": only an interface of the sketch can be implemented here");
    }
  }
  // a class that extends itself, through others
  for (ClassInfo& ci : m_.classes) {
    int n = 0;
    for (ClassInfo* b = ci.base; b && n < 1000; b = b->base) n++;
    if (n >= 1000) {
      d_.error(ci.decl->pos, "class " + ci.name + " extends itself (through its base classes)");
      ci.base = nullptr;
    }
  }
}

const Type* Checker::resolveType(const TypeName& tn, bool allowVoid) {
  if (tn.name == "void") {
    if (!allowVoid || tn.dims) return fail(tn.pos, "'void' is only a function's return type");
    return T.prim(Type::Void);
  }
  const Type* base = nullptr;
  static const std::map<std::string, Type::Kind> prims = {
      {"boolean", Type::Boolean}, {"byte", Type::Byte}, {"short", Type::Short}, {"char", Type::Char},
      {"int", Type::Int},         {"long", Type::Long}, {"float", Type::Float}, {"double", Type::Double}};
  static const std::map<std::string, Type::Kind> boxes = {{"Integer", Type::Int},     {"Float", Type::Float},
                                                          {"Boolean", Type::Boolean}, {"Character", Type::Char},
                                                          {"Double", Type::Double},   {"Long", Type::Long}};
  if (auto p = prims.find(tn.name); p != prims.end()) base = T.prim(p->second);
  else if (tn.name == "color") base = T.color();
  else if (auto b = boxes.find(tn.name); b != boxes.end()) base = T.boxed(T.prim(b->second));
  else if (auto c = m_.classByName.find(tn.name); c != m_.classByName.end()) base = T.cls(c->second);
  else if (const LibClass* l = libClass(tn.name); l && !l->isStatic) {
    if (l->name == "Set" || l->name == "Collection")
      return fail(tn.pos, "a variable of type " + tn.name + ": loop over the map's keySet() or values() directly, for (K k : map.keySet())");
    std::vector<const Type*> args;
    for (const TypeName& a : tn.args) {
      const Type* at = resolveType(a);
      if (at->isPrimitive())
        return fail(a.pos, tn.name + "<" + at->java() + ">: a type argument is a class: write " + tn.name + "<" +
                               T.boxed(at)->java() + ">");
      args.push_back(at);
    }
    if (args.size() != l->typeParams.size()) {
      if (args.empty() && !tn.diamond)
        return fail(tn.pos, "a raw " + tn.name + ": name what it holds, as " + tn.name +
                                (l->typeParams.size() == 1 ? "<Ball>" : "<String, Integer>"));
      if (!tn.diamond) return fail(tn.pos, tn.name + " takes " + std::to_string(l->typeParams.size()) + " type arguments");
    }
    base = T.lib(l, args);
  } else if (tn.name == "PVector" || tn.name == "PImage" || tn.name == "PShape" || tn.name == "PFont" ||
             tn.name == "PGraphics" || tn.name == "Table" || tn.name == "JSONObject" || tn.name == "IntDict") {
    return fail(tn.pos, "the type " + tn.name + " is not in this runtime yet");
  } else {
    return fail(tn.pos, "unknown type " + tn.name + " (not a class of the sketch, nor one the port supports)");
  }
  for (int i = 0; i < tn.dims; i++) base = T.array(base);
  return base;
}

Func* Checker::declareMethod(Method& md, ClassInfo* owner) {
  m_.funcs.emplace_back();
  Func* f = &m_.funcs.back();
  f->kind = md.isCtor ? Func::Ctor : owner ? Func::Method : Func::Sketch;
  f->name = md.name;
  f->owner = owner;
  f->decl = &md;
  f->isStatic = md.mods.isStatic;
  f->isAbstract = md.mods.isAbstract || (owner && owner->isInterface && !md.body);
  f->ret = md.isCtor ? T.prim(Type::Void) : resolveType(md.ret, true);
  md.func = f;
  for (Param& p : md.params) {
    f->params.push_back(resolveType(p.type));
    f->paramNames.push_back(p.name);
  }
  if (!md.body && !f->isAbstract)
    d_.error(md.pos, md.name + "() has no body: give it one { ... } (only an abstract method or an interface's has none)");
  if (md.body && owner && owner->isInterface)
    d_.error(md.pos, "a method with a body in an interface: put the body in the classes that implement it");
  if (f->isAbstract && owner && !owner->isAbstract)
    d_.error(md.pos, md.name + "() is abstract, so its class " + owner->name + " must be declared abstract");
  // two with the same parameter types
  std::vector<Func*>& same = owner ? (md.isCtor ? owner->ctors : owner->methods) : m_.userFuncs;
  for (Func* g : same) {
    if (g->name == f->name && g->params == f->params && g->kind == f->kind)
      d_.error(md.pos, md.name + "(" + (f->params.empty() ? "" : "...") + ") is declared twice with the same parameter types");
  }
  if (owner) (md.isCtor ? owner->ctors : owner->methods).push_back(f);
  if (md.body) m_.bodies.push_back({f, &md});
  return f;
}

void Checker::declareClassMembers(ClassInfo* ci) {
  ClassDecl* c = ci->decl;
  for (Field& fd : c->fields) {
    const Type* t = resolveType(fd.decl.type);
    for (Declarator& v : fd.decl.vars) {
      m_.vars.emplace_back();
      Var* var = &m_.vars.back();
      var->kind = Var::Field;
      var->name = v.name;
      var->cpp = cppKeyword(v.name) ? v.name + "_" : v.name;
      for (auto& md : c->methods)  // a field and a method of one name: C++ cannot have both
        if (md->name == v.name) var->cpp = v.name + "_";
      var->type = t;
      for (int i = 0; i < v.extraDims; i++) var->type = T.array(var->type);
      var->isFinal = fd.decl.isFinal;
      var->isStatic = fd.decl.isStatic || ci->isInterface;  // an interface's fields are constants
      var->owner = ci;
      var->pos = v.pos;
      v.var = var;
      for (Var* other : ci->fields)
        if (other->name == v.name) d_.error(v.pos, "the field " + v.name + " is declared twice in " + ci->name);
      ci->fields.push_back(var);
    }
  }
  for (auto& md : c->methods) {
    Func* f = declareMethod(*md, ci);
    f->cpp = cppKeyword(f->name) ? f->name + "_" : f->name;
  }
}

void Checker::declareMembers() {
  // the sketch's fields: globals of the port
  for (Field& fd : m_.sketch.fields) {
    const Type* t = resolveType(fd.decl.type);
    for (Declarator& v : fd.decl.vars) {
      m_.vars.emplace_back();
      Var* var = &m_.vars.back();
      var->kind = Var::Global;
      var->name = v.name;
      var->type = t;
      for (int i = 0; i < v.extraDims; i++) var->type = T.array(var->type);
      var->isFinal = fd.decl.isFinal;
      var->isStatic = fd.decl.isStatic;
      var->pos = v.pos;
      v.var = var;
      for (Var* other : m_.globals)
        if (other->name == v.name) d_.error(v.pos, "the variable " + v.name + " is declared twice in the sketch");
      m_.globals.push_back(var);
    }
  }
  for (auto& md : m_.sketch.methods) {
    Func* f = declareMethod(*md, nullptr);
    m_.userFuncs.push_back(f);
    m_.sketchFuncs.insert({f->name, f});
    for (const char* cb : kCallbacks)
      if (f->name == cb && f->params.empty()) f->isCallback = true;
    if (f->name == "mouseWheel" && f->params.size() == 1 && f->params[0]->kind == Type::Lib &&
        f->params[0]->lib->name == "MouseEvent")
      f->isCallback = true;
    if (f->isCallback && f->ret->kind != Type::Void) d_.error(md->pos, f->name + "() must return void (Processing calls it)");
    if (!f->isCallback && f->params.size() == 1 && f->params[0]->kind == Type::Lib && f->params[0]->lib->name == "MouseEvent")
      d_.error(md->pos, f->name + "(MouseEvent): write void " + f->name + "() { ... } and read mouseX, mouseY and mouseButton "
                        "(only mouseWheel takes the event here)");
    if (f->name == "mouseExited" || f->name == "mouseEntered")
      d_.warning(md->pos, f->name + "() is not called by this runtime: the sketch runs without it");
  }
  for (ClassInfo& ci : m_.classes) declareClassMembers(&ci);
}

// Java's overriding (JLS 8.4.8): same name and parameter types in a base class or interface.
void Checker::resolveOverrides() {
  for (ClassInfo& ci : m_.classes) {
    for (Func* f : ci.methods) {
      std::vector<ClassInfo*> up;
      if (ci.base) up.push_back(ci.base);
      for (ClassInfo* i : ci.interfaces) up.push_back(i);
      while (!up.empty()) {
        ClassInfo* b = up.back();
        up.pop_back();
        for (Func* g : b->methods) {
          if (g->name != f->name || g->params != f->params || g->isStatic) continue;
          if (!f->overrides) f->overrides = g;
          g->isVirtual = true;
          f->isVirtual = true;
          if (g->ret != f->ret && !isSubtype(f->ret, g->ret))
            d_.error(f->decl->pos, f->name + "() overrides " + b->name + "." + g->name + "() with another return type");
        }
        if (b->base) up.push_back(b->base);
        for (ClassInfo* i : b->interfaces) up.push_back(i);
      }
      if (f->isAbstract) f->isVirtual = true;
      // Java: an override may not be less visible; an interface's methods (and Object's
      // toString, equals, hashCode) are public, so their implementations must say public.
      bool objectMethod = (f->name == "toString" && f->params.empty()) || (f->name == "hashCode" && f->params.empty()) ||
                          (f->name == "equals" && f->params.size() == 1);
      bool basePublic = objectMethod || (f->overrides && (f->overrides->owner->isInterface || f->overrides->decl->mods.isPublic));
      if (basePublic && !f->decl->mods.isPublic)
        d_.error(f->decl->pos, "write public " + f->decl->ret.name + " " + f->name + "(...): it overrides " +
                                   (objectMethod ? std::string("Object") : f->overrides->owner->name) + "'s " + f->name +
                                   "(), which is public (Java does not let an override be less visible)");
      if (f->decl->mods.override && !f->overrides && f->name != "toString" && f->name != "equals" && f->name != "hashCode")
        d_.error(f->decl->pos, "@Override on " + f->name + "(), which overrides nothing in " + ci.name + "'s base classes");
    }
    // a concrete class must implement every abstract method it inherits
    if (ci.isAbstract) continue;
    std::vector<ClassInfo*> up = ci.interfaces;
    for (ClassInfo* b = ci.base; b; b = b->base) {
      up.push_back(b);
      for (ClassInfo* i : b->interfaces) up.push_back(i);
    }
    for (std::size_t k = 0; k < up.size(); k++)
      for (ClassInfo* i : up[k]->interfaces) up.push_back(i);
    for (ClassInfo* b : up)
      for (Func* g : b->methods) {
        if (!g->isAbstract) continue;
        bool found = false;
        for (ClassInfo* c = &ci; c && !found; c = c->base)
          for (Func* f : c->methods)
            if (f->name == g->name && f->params == g->params && !f->isAbstract) found = true;
        if (!found)
          d_.error(ci.decl->pos, ci.name + " must implement " + b->name + "'s " + g->name + "() (or be declared abstract)");
      }
  }
}

// C++ names: the sketch's globals and functions keep theirs unless C++ or the runtime uses it.
void Checker::assignNames() {
  for (Var* v : m_.globals) {
    bool clash = m_.apiFuncs.count(v->name) || m_.apiVars.count(v->name) || m_.classByName.count(v->name);
    v->cpp = clash || reservedInCpp(v->name) ? uniqueGlobal(v->name + "_") : uniqueGlobal(v->name);
  }
  for (Func* f : m_.userFuncs) {
    if (f->isCallback) {
      f->cpp = f->name;
      continue;
    }
    bool clash = m_.apiVars.count(f->name) || m_.classByName.count(f->name);
    for (auto [it, end] = m_.apiFuncs.equal_range(f->name); it != end; ++it)
      if (it->second->params == f->params) clash = true;  // the same signature: Java overrides it
    for (Var* v : m_.globals)
      if (v->name == f->name) clash = true;
    std::string cpp = clash || reservedInCpp(f->name) ? f->name + "_" : f->name;
    // overloads share one C++ name
    for (Func* g : m_.userFuncs)
      if (g != f && g->name == f->name && !g->cpp.empty()) cpp = g->cpp;
    f->cpp = cpp;
    m_.globalNames.insert(cpp);
  }
}

bool Checker::run() {
  declareApi();
  declareClasses();
  declareMembers();
  resolveOverrides();
  assignNames();
  for (const Import& imp : m_.sketch.imports) {
    std::string why;
    if (!importSupported(imp.name, why)) d_.error(imp.pos, why);
  }
  // fields' initialisers: the sketch's in order, then each class's
  {
    Ctx c;
    std::set<std::string> names;
    c.names = &names;
    c.scopes.emplace_back();
    for (Field& fd : m_.sketch.fields)
      for (Declarator& v : fd.decl.vars)
        if (v.init) fieldInit(v, v.var, c);
  }
  for (ClassInfo& ci : m_.classes) {
    for (Field& fd : ci.decl->fields)
      for (Declarator& v : fd.decl.vars) {
        if (!v.init) continue;
        Ctx c;
        std::set<std::string> names;
        c.names = &names;
        c.cls = &ci;
        c.isStatic = v.var->isStatic;
        c.scopes.emplace_back();
        fieldInit(v, v.var, c);
      }
  }
  for (auto& [f, md] : m_.bodies) body(f, *md);
  if (m_.sketch.staticMode) {
    Ctx c;
    std::set<std::string> names;
    c.names = &names;
    c.ret = T.prim(Type::Void);
    c.scopes.emplace_back();
    for (auto& s : m_.sketch.statements) stmt(*s, c);
    m_.namesIn[nullptr] = names;
  }
  return !d_.failed();
}

bool check(Model& m, Diagnostics& diag) {
  Checker c(m, diag);
  return c.run();
}

}  // namespace pde2cpp
