// library.cpp - the tables of library.h, written as Java declarations.
//
// Each line: "<effects> <Java declaration> [= <C++>]". Effects: p pure, r reads drawing or
// input state (the default of a value), w writes drawing state (the default of a void), R uses
// the random generator, O prints, V/W read/write the sketch's variables (lists), T may throw,
// ! in Processing but not in this runtime yet. Variables are "var <type> <name>", constants
// "const <type> <name>".
#include "library.h"

#include <map>

namespace pde2cpp {

std::vector<LibEntry> parseEntries(const std::vector<const char*>& lines, LibEntry::Kind function);
const std::vector<const char*>& apiLines();  // library_api.cpp

namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(' '), e = s.find_last_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// "Map.Entry<K,V> x" -> type "Map.Entry<K,V>", name "x" (the last word).
void typeAndName(const std::string& s, std::string& type, std::string& name) {
  std::string t = trim(s);
  std::size_t sp = t.find_last_of(' ');
  type = trim(t.substr(0, sp));
  name = t.substr(sp + 1);
}

}  // namespace

std::vector<LibEntry> parseEntries(const std::vector<const char*>& lines, LibEntry::Kind function) {
  std::vector<LibEntry> out;
  for (const char* line : lines) {
    std::string s = line;
    LibEntry e;
    std::size_t eq = s.find(" = ");
    if (eq != std::string::npos) {
      e.cpp = trim(s.substr(eq + 3));
      s = s.substr(0, eq);
    }
    std::size_t sp = s.find(' ');
    std::string flags = s.substr(0, sp);
    s = trim(s.substr(sp + 1));
    bool isVar = flags == "var", isConst = flags == "const", isCtor = flags == "new";
    if (isVar || isConst) {
      e.kind = isVar ? LibEntry::Variable : LibEntry::Constant;
      if (function == LibEntry::StaticMethod) e.kind = LibEntry::StaticField;
      if (function == LibEntry::Method) e.kind = isVar ? LibEntry::Field : LibEntry::StaticField;
      std::size_t colon = s.find(" : ");  // "var char key : int" (its C++ type)
      if (colon != std::string::npos) e.cppType = trim(s.substr(colon + 3)), s = s.substr(0, colon);
      typeAndName(s, e.ret, e.name);
      e.reads = isVar ? 8u : 0u;
      out.push_back(e);
      continue;
    }
    e.kind = isCtor ? LibEntry::Ctor : function;
    std::size_t open = s.find('('), close = s.rfind(')');
    std::string head = s.substr(0, open), args = s.substr(open + 1, close - open - 1);
    if (isCtor) e.name = "<init>";
    else typeAndName(head, e.ret, e.name);
    int depth = 0;
    std::string cur;
    for (char c : args + ",") {
      if (c == '<') depth++;
      if (c == '>') depth--;
      if (c == ',' && depth == 0) {
        if (!trim(cur).empty()) {
          std::string t, n;
          typeAndName(cur, t, n);
          e.params.push_back(t);
          e.paramNames.push_back(n);
        }
        cur.clear();
      } else {
        cur += c;
      }
    }
    bool isVoid = e.ret == "void" || isCtor;
    bool set = false;
    for (char f : flags) {
      switch (f) {
        case 'p': set = true; break;
        case 'r': e.reads |= 8; set = true; break;
        case 'w': e.writes |= 8; set = true; break;
        case 'R': e.reads |= 2, e.writes |= 2; set = true; break;
        case 'O': e.writes |= 4; set = true; break;
        case 'V': e.reads |= 1; set = true; break;
        case 'W': e.writes |= 1, e.reads |= 1; set = true; break;
        case 'T': e.throws = true; break;
        case '!': e.missing = true; break;
        case 'S': e.returnsThis = true; break;
        case '#': e.floatArgs = true; break;
        case '-': break;
      }
    }
    if (!set) (isVoid ? e.writes : e.reads) |= 8;
    out.push_back(e);
  }
  return out;
}

const std::vector<LibEntry>& sketchApi() {
  static const std::vector<LibEntry> api = parseEntries(apiLines(), LibEntry::Function);
  return api;
}

}  // namespace pde2cpp
