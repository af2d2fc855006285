// api_sketch - writes a .pde sketch that calls every entry of pde2cpp's library tables (PApplet's
// functions, variables and constants, and the members of the Java classes it supports), each in
// a function of its own whose parameters have the entry's Java types. test_pde_api.sh translates
// it with pde2cpp and compiles the port against processing.h and pde/java.h: a table entry whose
// C++ spelling is wrong, or missing from the headers, is a compile error at the generated line,
// which names the entry. (The tables are the translator's; the headers are the API's: this checks
// one against the other, not either against itself.)
//
// Usage: api_sketch OUT_FOLDER   (writes OUT_FOLDER/ApiCalls.pde; the folder's name must be ApiCalls)
#include <cctype>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "library.h"

using namespace pde2cpp;

namespace {

// The class's type parameters, given one concrete type each (E, K, V -> String; a value type
// that is a Java class name is what HashMap<String, String> needs).
std::string concrete(std::string t, const LibClass& c) {
  for (const std::string& p : c.typeParams) {
    for (std::size_t at = 0; (at = t.find(p, at)) != std::string::npos;) {
      bool left = at == 0 || !(std::isalnum(static_cast<unsigned char>(t[at - 1])) || t[at - 1] == '.');
      std::size_t end = at + p.size();
      bool right = end == t.size() || !std::isalnum(static_cast<unsigned char>(t[end]));
      if (left && right) {
        t.replace(at, p.size(), "String");
        at += 6;
      } else {
        at = end;
      }
    }
  }
  return t;
}

std::string typeOf(const LibClass& c) {
  std::string t = c.name;
  if (!c.typeParams.empty()) {
    t += "<";
    for (std::size_t i = 0; i < c.typeParams.size(); i++) t += (i ? ", " : "") + std::string("String");
    t += ">";
  }
  return t;
}

// "(T0 p0, T1 p1" ... and "p0, p1" for one entry.
void params(const LibEntry& e, const LibClass* c, std::string& decl, std::string& args) {
  for (std::size_t i = 0; i < e.params.size(); i++) {
    std::string t = c ? concrete(e.params[i], *c) : e.params[i];
    if (!c && e.name == "printArray") t = "int[]";  // printArray(Object) takes an array (the checker says so)
    // contains(Object), get(Object key), equals(Object): called with an element, a key, a String
    // (an argument whose type is Object itself is the one form not checked here)
    if (c && t == "Object" && c->name != "Object") t = c->name == "PVector" ? "PVector" : "String";
    if (t == "PApplet") {  // IntList.shuffle(this): the sketch itself
      args += (i ? ", " : "") + std::string("this");
      continue;
    }
    decl += (decl.empty() ? "" : ", ") + t + " p" + std::to_string(i);
    args += (i ? ", " : "") + std::string("p") + std::to_string(i);
  }
}

// One call as a statement: its value kept in a variable of its Java type (so the C++ type of
// the spelling must convert to it), or the call alone for void.
std::string use(const std::string& ret, const std::string& call) {
  if (ret.empty() || ret == "void") return call + ";";
  for (const char* view : {"Set<", "Collection<"})  // keySet(), values(), entrySet(): walked, never kept
    if (ret.rfind(view, 0) == 0) return "for (" + ret.substr(ret.find('<') + 1, ret.size() - ret.find('<') - 2) + " x : " + call + ") {\n  }";
  return ret + " r = " + call + ";";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: api_sketch OUT_FOLDER\n", stderr);
    return 2;
  }
  std::string out = "// Written by api_sketch: one function per entry of pde2cpp's library tables.\n";
  out += "void setup() {\n}\n";
  int n = 0, skipped = 0;
  auto fn = [&](const std::string& what, const std::string& decl, const std::string& body) {
    out += "\n// " + what + "\nvoid f" + std::to_string(n++) + "(" + decl + ") {\n  " + body + "\n}\n";
  };
  for (const LibEntry& e : sketchApi()) {
    if (e.missing) {
      skipped++;
      continue;
    }
    std::string decl, args;
    params(e, nullptr, decl, args);
    switch (e.kind) {
      case LibEntry::Variable:
      case LibEntry::Constant:
        if (e.ret == "String") fn(e.name, "", "size(100, 100, " + e.name + ");");  // a renderer: only in size()
        else if (e.name == "pixels") fn(e.name, "int p0", "int r = pixels[p0] + pixels.length;");  // its two forms
        else fn(e.name, "", e.ret + " r = " + e.name + ";");
        break;
      default:
        if (e.name == "size" && e.params.size() == 3) fn(e.name, "int p0, int p1", "size(p0, p1, P3D);");
        else fn(e.name, decl, use(e.ret, e.name + "(" + args + ")"));
        break;
    }
  }
  const char* classes[] = {"String", "Object", "ArrayList", "HashMap", "IntList", "FloatList", "StringList",
                           "PVector", "Math", "Integer", "Float", "Double", "Long", "Character", "Boolean", "String.static"};
  for (const char* name : classes) {
    const LibClass* c = libClass(name);
    if (!c) {
      std::fprintf(stderr, "api_sketch: no class %s in the tables\n", name);
      return 1;
    }
    std::string self = typeOf(*c), java = name;
    if (java.size() > 7 && java.compare(java.size() - 7, 7, ".static") == 0) java.resize(java.size() - 7);  // String.valueOf
    for (const LibEntry& e : c->members) {
      if (e.missing) {
        skipped++;
        continue;
      }
      std::string decl, args;
      params(e, c, decl, args);
      std::string ret = concrete(e.ret, *c), what = std::string(name) + "." + e.name;
      std::string withSelf = self + " self" + (decl.empty() ? "" : ", " + decl);
      switch (e.kind) {
        case LibEntry::Ctor: fn(std::string(name) + " constructor", decl, self + " r = new " + self + "(" + args + ");"); break;
        case LibEntry::Field: fn(what, self + " self", ret + " r = self." + e.name + ";"); break;
        case LibEntry::StaticField: fn(what, "", ret + " r = " + java + "." + e.name + ";"); break;
        case LibEntry::StaticMethod: fn(what, decl, use(ret, java + "." + e.name + "(" + args + ")")); break;
        default: fn(what, withSelf, use(ret, "self." + e.name + "(" + args + ")")); break;
      }
    }
  }
  std::ofstream f(std::string(argv[1]) + "/ApiCalls.pde", std::ios::binary);
  f << out;
  f.close();
  if (!f) {
    std::fprintf(stderr, "api_sketch: cannot write %s/ApiCalls.pde\n", argv[1]);
    return 1;
  }
  std::printf("api_sketch: %d entries called, %d not in this runtime (marked !)\n", n, skipped);
  return 0;
}
