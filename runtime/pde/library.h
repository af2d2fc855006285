// library.h - what a sketch can call without declaring it: Processing's API (PApplet's
// functions, variables and constants) and the Java classes sketches use (String, ArrayList,
// HashMap, IntList, Math, Integer, ...). Each entry has its Java signature (the checker resolves
// overloads on it, as javac does), its C++ spelling in processing.h or pde/java.h, and its
// effects (which order-sensitive state a call reads or writes).
#pragma once

#include <string>
#include <vector>

#include "ast.h"

namespace pde2cpp {

struct LibEntry {
  enum Kind { Function, Variable, Constant, Method, StaticMethod, StaticField, Field, Ctor } kind = Function;
  std::string name;                     // the Java name
  std::string ret;                      // Java type, may name the class's type parameters (E, K, V)
  std::vector<std::string> params;      // Java parameter types
  std::vector<std::string> paramNames;  // for the temporaries that keep Java's argument order
  // C++: a name, or a pattern with $0, $1 ... for the arguments and $r for the receiver
  // ("std::sqrt($0)"); empty: the Java name.
  std::string cpp;
  std::string cppType;  // a Variable whose C++ type is not Java's (key is an int in C++)
  unsigned reads = 0, writes = 0;
  bool throws = false;
  bool missing = false;  // in Processing, not (yet) in processing.h: a clear message instead
  bool returnsThis = false;  // Java returns the object itself (PVector's add, mult, ...)
  bool floatArgs = false;    // C++ overloads it for int too (std::sqrt): int arguments are made float
};

struct LibClass {
  std::string name;                     // Java: "ArrayList", "Map.Entry", "Math"
  std::vector<std::string> typeParams;  // "E"; "K", "V"
  bool byRef = true;                    // an object: a Ref<> in C++, -> for members
  bool isStatic = false;                // only static members (Math, Integer)
  std::string cpp;                      // C++ class template name ("ArrayList"), "" for statics
  std::string iterElem;                 // what for (x : it) gives, or "" (not iterable)
  std::vector<LibEntry> members;
};

// PApplet's functions, variables and constants.
const std::vector<LibEntry>& sketchApi();
// A library class by its Java name (also "java.util.ArrayList"); null if unknown.
const LibClass* libClass(const std::string& name);
// The Java classes of `import java.util.X` that the port supports.
bool importSupported(const std::string& qualified, std::string& why);

}  // namespace pde2cpp
