// library_classes.cpp - the Java classes a sketch can use (library.h), as Java declarations with
// their C++ spelling in pde/java.h. Effects as in library.cpp.
#include <map>

#include "library.h"

namespace pde2cpp {

std::vector<LibEntry> parseEntries(const std::vector<const char*>& lines, LibEntry::Kind function);

namespace {

LibClass make(const char* name, std::vector<std::string> typeParams, bool byRef, const char* cpp, const char* iterElem,
              const std::vector<const char*>& members, bool isStatic = false) {
  LibClass c;
  c.name = name;
  c.typeParams = std::move(typeParams);
  c.byRef = byRef;
  c.isStatic = isStatic;
  c.cpp = cpp;
  c.iterElem = iterElem;
  c.members = parseEntries(members, isStatic ? LibEntry::StaticMethod : LibEntry::Method);
  return c;
}

std::map<std::string, LibClass> build() {
  std::map<std::string, LibClass> m;
  auto add = [&](LibClass c) { m[c.name] = std::move(c); };

  add(make("String", {}, false, "String", "",
           {"VT char charAt(int index)", "V int length()", "V boolean isEmpty()", "VT String substring(int beginIndex)",
            "VT String substring(int beginIndex, int endIndex)", "V int indexOf(String str)", "V int indexOf(char ch)",
            "V int indexOf(String str, int fromIndex)", "V int indexOf(char ch, int fromIndex)",
            "V int lastIndexOf(String str)", "V int lastIndexOf(char ch)", "V boolean contains(String s)",
            "V boolean startsWith(String prefix)", "V boolean endsWith(String suffix)", "V boolean equals(Object other)",
            "V boolean equalsIgnoreCase(String other)", "V int compareTo(String other)",
            "V int compareToIgnoreCase(String other)", "V String toUpperCase()", "V String toLowerCase()",
            "V String trim()", "V String replace(char oldChar, char newChar)", "V String replace(String target, String replacement)",
            "V String concat(String str)", "VT String repeat(int count)", "V int hashCode()", "V char[] toCharArray()",
            "V String[] split(String regex)", "V String toString() = str($r)"}));

  add(make("Object", {}, true, "Object", "",
           {"V String toString()", "V int hashCode()", "V boolean equals(Object other)"}));

  add(make("ArrayList", {"E"}, true, "ArrayList", "E",
           {"new ()", "new (int initialCapacity)", "V int size()", "V boolean isEmpty()", "W boolean add(E e)",
            "WT void add(int index, E e)", "VT E get(int index)", "WT E set(int index, E e)", "WT E remove(int index)",
            "W boolean remove(Object o)", "W void clear()", "V boolean contains(Object o)", "V int indexOf(Object o)",
            "V int lastIndexOf(Object o)", "W boolean addAll(ArrayList<E> c)", "V String toString()"}));

  add(make("HashMap", {"K", "V"}, true, "HashMap", "",
           {"new ()", "new (int initialCapacity)", "V int size()", "V boolean isEmpty()", "W V put(K key, V value)",
            "VT V get(Object key)", "V V getOrDefault(Object key, V defaultValue)", "V boolean containsKey(Object key)",
            "V boolean containsValue(Object value)", "W V remove(Object key)", "W void clear()",
            "V Set<K> keySet()", "V Collection<V> values()", "V Set<Map.Entry<K,V>> entrySet()", "V String toString()"}));
  // The views keySet(), values(), entrySet() give: walked by for (x : ...).
  add(make("Set", {"E"}, false, "", "E", {"V int size()"}));
  add(make("Collection", {"E"}, false, "", "E", {"V int size()"}));
  add(make("Map.Entry", {"K", "V"}, false, "MapEntry", "",
           {"V K getKey()", "V V getValue()", "W V setValue(V value)"}));

  const std::vector<const char*> numberList = {
      "new ()", "new (int capacity)", "V int size()", "W void clear()", "VT N get(int index)", "WT void set(int index, N value)",
      "W void append(N value)", "W void append(N[] values)", "W void appendUnique(N value)", "W void push(N value)",
      "WT N pop()", "WT N remove(int index)", "W int removeValue(N value)", "WT void insert(int index, N value)",
      "V int index(N what)", "V boolean hasValue(N value)", "WT void add(int index, N amount)",
      "WT void sub(int index, N amount)", "WT void mult(int index, N amount)", "WT void div(int index, N amount)",
      "VT N min()", "VT N max()", "VT int minIndex()", "VT int maxIndex()", "VT N sum()", "W void sort()",
      "W void sortReverse()", "W void reverse()", "V N[] array()", "V N[] toArray()", "V String join(String separator)",
      "V String toString()", "WR void shuffle(PApplet sketch) = $r->shuffleWith(random)"};
  LibClass intList = make("IntList", {}, true, "IntList", "int", numberList);
  for (LibEntry& e : intList.members) {
    for (auto& p : e.params) p = p == "N" ? "int" : p == "N[]" ? "int[]" : p;
    e.ret = e.ret == "N" ? "int" : e.ret == "N[]" ? "int[]" : e.ret;
  }
  intList.members.push_back(parseEntries({"WT void increment(int index)"}, LibEntry::Method)[0]);
  LibClass floatList = make("FloatList", {}, true, "FloatList", "float", numberList);
  for (LibEntry& e : floatList.members) {
    for (auto& p : e.params) p = p == "N" ? "float" : p == "N[]" ? "float[]" : p;
    e.ret = e.ret == "N" ? "float" : e.ret == "N[]" ? "float[]" : e.ret;
  }
  add(intList);
  add(floatList);
  add(make("StringList", {}, true, "StringList", "String",
           {"new ()", "V int size()", "W void clear()", "VT String get(int index)", "WT void set(int index, String value)",
            "W void append(String value)", "W void push(String value)", "WT String remove(int index)",
            "V int index(String what)", "V boolean hasValue(String value)", "W void sort()", "W void reverse()",
            "V String[] array()", "V String[] toArray()", "V String join(String separator)", "V String toString()"}));

  // PVector (processing.h's is a value; the port holds it in a Ref, as Java's variables are
  // references). S: Java returns the vector itself.
  add(make("PVector", {}, true, "PVector", "",
           {"new ()", "new (float x, float y)", "new (float x, float y, float z)",
            "var float x", "var float y", "var float z",
            "WS PVector set(float x, float y)", "WS PVector set(float x, float y, float z)", "WS PVector set(PVector v)",
            "V PVector copy()", "V PVector get()", "V float mag()", "V float magSq()",
            "WS PVector add(PVector v)", "WS PVector add(float x, float y)", "WS PVector add(float x, float y, float z)",
            "WS PVector sub(PVector v)", "WS PVector sub(float x, float y)", "WS PVector sub(float x, float y, float z)",
            "WS PVector mult(float n)", "WS PVector div(float n)", "V float dist(PVector v)", "V float dot(PVector v)",
            "V float dot(float x, float y, float z)", "V PVector cross(PVector v)", "WS PVector normalize()",
            "WS PVector limit(float max)", "WS PVector setMag(float len)", "V float heading()", "V float heading2D()",
            "WS PVector setHeading(float angle)", "WS PVector rotate(float theta)", "WS PVector lerp(PVector v, float amt)",
            "WS PVector lerp(float x, float y, float z, float amt)", "V String toString() = pde::str($r)",
            "V boolean equals(Object o)"}));
  {
    LibClass& pv = m["PVector"];
    std::vector<LibEntry> statics = parseEntries(
        {"p PVector add(PVector v1, PVector v2)", "p PVector sub(PVector v1, PVector v2)", "p PVector mult(PVector v, float n)",
         "p PVector div(PVector v, float n)", "p float dist(PVector v1, PVector v2)", "p float dot(PVector v1, PVector v2)",
         "p PVector cross(PVector v1, PVector v2)", "p PVector lerp(PVector v1, PVector v2, float amt)",
         "p float angleBetween(PVector v1, PVector v2)", "p PVector fromAngle(float angle)", "R PVector random2D()",
         "R PVector random3D()"},
        LibEntry::StaticMethod);
    pv.members.insert(pv.members.end(), statics.begin(), statics.end());
  }
  // The argument of mouseWheel(MouseEvent event).
  add(make("MouseEvent", {}, false, "MouseEvent", "",
           {"V int getCount()", "V int getX()", "V int getY()", "V int getButton()"}));

  // Static classes. Java's Math computes in double: float arguments widen first.
  add(make("Math", {}, false, "", "",
           {"const double PI = M_PI", "const double E = M_E",
            "p double sqrt(double a) = std::sqrt($0)", "p double pow(double a, double b) = std::pow($0, $1)",
            "p double sin(double a) = std::sin($0)", "p double cos(double a) = std::cos($0)",
            "p double tan(double a) = std::tan($0)", "p double asin(double a) = std::asin($0)",
            "p double acos(double a) = std::acos($0)", "p double atan(double a) = std::atan($0)",
            "p double atan2(double y, double x) = std::atan2($0, $1)", "p double exp(double a) = std::exp($0)",
            "p double log(double a) = std::log($0)", "p double log10(double a) = std::log10($0)",
            "p double floor(double a) = std::floor($0)", "p double ceil(double a) = std::ceil($0)",
            "p double hypot(double x, double y) = std::hypot($0, $1)", "p double cbrt(double a) = std::cbrt($0)",
            "p int abs(int a) = pde::absInt($0)", "p long abs(long a) = pde::absInt($0)",
            "p float abs(float a) = std::fabs($0)", "p double abs(double a) = std::fabs($0)",
            "p int max(int a, int b) = pde::javaMax($0, $1)", "p long max(long a, long b) = pde::javaMax($0, $1)",
            "p float max(float a, float b) = pde::javaMax($0, $1)", "p double max(double a, double b) = pde::javaMax($0, $1)",
            "p int min(int a, int b) = pde::javaMin($0, $1)", "p long min(long a, long b) = pde::javaMin($0, $1)",
            "p float min(float a, float b) = pde::javaMin($0, $1)", "p double min(double a, double b) = pde::javaMin($0, $1)",
            "p int round(float a) = pde::mathRound($0)", "p long round(double a) = pde::mathRound($0)",
            "R double random() = pde::mathRandom()",
            "p double toRadians(double a) = ($0 * (M_PI / 180.0))", "p double toDegrees(double a) = ($0 * (180.0 / M_PI))",
            "p int floorDiv(int a, int b) = pde::floorDiv($0, $1)", "p int floorMod(int a, int b) = pde::floorMod($0, $1)",
            "p double signum(double a) = pde::signum($0)", "p float signum(float a) = pde::signum($0)"},
           true));
  add(make("Integer", {}, false, "", "",
           {"const int MAX_VALUE = 2147483647", "const int MIN_VALUE = (-2147483647 - 1)",
            "T int parseInt(String s) = pde::integerParseInt($0)", "p String toString(int i) = pde::str($0)",
            "p Integer valueOf(int i) = $0", "p String toBinaryString(int i) = pde::binary($0)",
            "p String toHexString(int i) = pde::hex($0).toLowerCase()"},
           true));
  add(make("Float", {}, false, "", "",
           {"const float MAX_VALUE = std::numeric_limits<float>::max()",
            "const float MIN_VALUE = std::numeric_limits<float>::denorm_min()",
            "const float POSITIVE_INFINITY = std::numeric_limits<float>::infinity()",
            "const float NEGATIVE_INFINITY = (-std::numeric_limits<float>::infinity())",
            "const float NaN = std::numeric_limits<float>::quiet_NaN()",
            "T float parseFloat(String s) = pde::floatParseFloat($0)", "p String toString(float f) = pde::str($0)",
            "p boolean isNaN(float v) = std::isnan($0)", "p boolean isInfinite(float v) = std::isinf($0)",
            "p Float valueOf(float f) = $0"},
           true));
  add(make("Double", {}, false, "", "",
           {"const double MAX_VALUE = std::numeric_limits<double>::max()",
            "const double MIN_VALUE = std::numeric_limits<double>::denorm_min()",
            "const double POSITIVE_INFINITY = std::numeric_limits<double>::infinity()",
            "const double NEGATIVE_INFINITY = (-std::numeric_limits<double>::infinity())",
            "const double NaN = std::numeric_limits<double>::quiet_NaN()",
            "T double parseDouble(String s) = pde::doubleParseDouble($0)", "p String toString(double d) = pde::str($0)",
            "p boolean isNaN(double v) = std::isnan($0)"},
           true));
  add(make("Long", {}, false, "", "",
           {"const long MAX_VALUE = std::numeric_limits<long>::max()", "const long MIN_VALUE = std::numeric_limits<long>::min()"},
           true));
  add(make("Character", {}, false, "", "",
           {"p boolean isDigit(char c) = pde::isDigit($0)", "p boolean isLetter(char c) = pde::isLetter($0)",
            "p boolean isLetterOrDigit(char c) = pde::isLetterOrDigit($0)",
            "p boolean isWhitespace(char c) = pde::isWhitespace($0)", "p boolean isUpperCase(char c) = pde::isUpperCase($0)",
            "p boolean isLowerCase(char c) = pde::isLowerCase($0)", "p char toUpperCase(char c) = pde::toUpperCase($0)",
            "p char toLowerCase(char c) = pde::toLowerCase($0)", "p String toString(char c) = pde::str($0)"},
           true));
  add(make("Boolean", {}, false, "", "", {"p boolean parseBoolean(String s) = pde::parseBoolean($0)"}, true));
  add(make("String.static", {}, false, "", "",
           {"p String valueOf(int i) = pde::str($0)", "p String valueOf(float f) = pde::str($0)", "p String valueOf(double d) = pde::str($0)",
            "p String valueOf(char c) = pde::str($0)", "p String valueOf(boolean b) = pde::str($0)", "p String valueOf(long l) = pde::str($0)",
            "p String valueOf(Object o) = pde::str($0)"},
           true));
  add(make("System", {}, false, "", "",
           {"const PrintStream out", "r long currentTimeMillis() = long(millis())", "r long nanoTime() = (long(millis()) * 1000000L)"},
           true));
  // System.out: Java's println(x) prints String.valueOf(x): the same text as Processing's.
  add(make("PrintStream", {}, false, "", "", {"O void println()", "O void println(String x)", "O void print(String x)"}));
  return m;
}

}  // namespace

const LibClass* libClass(const std::string& name) {
  static const std::map<std::string, LibClass> all = build();
  std::string n = name;
  for (const char* prefix : {"java.util.", "java.lang.", "processing.data."})
    if (n.rfind(prefix, 0) == 0) n = n.substr(std::string(prefix).size());
  if (n == "Entry") n = "Map.Entry";
  auto it = all.find(n);
  return it == all.end() ? nullptr : &it->second;
}

bool importSupported(const std::string& q, std::string& why) {
  static const char* ok[] = {"java.util.ArrayList", "java.util.HashMap", "java.util.Map", "java.util.Map.Entry",
                             "java.util.*", "java.util.Set", "java.util.Collection", "java.lang.*",
                             "processing.core.*", "processing.data.*", "processing.data.IntList",
                             "processing.data.FloatList", "processing.data.StringList", "processing.opengl.*"};
  for (const char* s : ok)
    if (q == s) return true;
  why = "import " + q + ": not available in the C++ port (it supports java.util's ArrayList and HashMap, and "
        "Processing's IntList, FloatList and StringList, which need no import)";
  return false;
}

}  // namespace pde2cpp
