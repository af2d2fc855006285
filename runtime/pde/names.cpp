// names.cpp - names a Java sketch may use that the C++ port cannot: C++'s keywords and the
// global names of processing.h, pde/java.h and the C library headers they bring in. The port
// appends _ to such a name (y1 -> y1_: <cmath> declares y1(), a Bessel function).
#include <set>
#include <string>

#include "check.h"

namespace pde2cpp {

bool cppKeyword(const std::string& name) {
  static const std::set<std::string> names = {
      // C++ keywords and alternative tokens that are not Java keywords
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "char8_t", "char16_t",
      "char32_t", "compl", "concept", "consteval", "constexpr", "constinit", "const_cast", "co_await", "co_return",
      "co_yield", "decltype", "delete", "dynamic_cast", "explicit", "export", "extern", "friend", "inline", "mutable",
      "namespace", "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "register", "reinterpret_cast",
      "requires", "signed", "sizeof", "static_assert", "static_cast", "struct", "template", "thread_local", "typedef",
      "typeid", "typename", "union", "unsigned", "using", "virtual", "wchar_t", "xor", "xor_eq", "NULL", "pde", "std"};
  return names.count(name) > 0;
}

bool reservedInCpp(const std::string& name) {
  if (cppKeyword(name)) return true;
  static const std::set<std::string> names = {
      "main",
      // <cmath>/<math.h> (glibc declares them globally)
      "acos", "acosh", "asin", "asinh", "atan", "atan2", "atanh", "cbrt", "ceil", "copysign", "cos", "cosh", "erf",
      "erfc", "exp", "exp2", "expm1", "fabs", "fdim", "floor", "fma", "fmax", "fmin", "fmod", "frexp", "hypot",
      "ilogb", "ldexp", "lgamma", "llrint", "llround", "log", "log10", "log1p", "log2", "logb", "lrint", "lround",
      "modf", "nan", "nearbyint", "nextafter", "nexttoward", "pow", "remainder", "remquo", "rint", "round", "scalbln",
      "scalbn", "sin", "sinh", "sqrt", "tan", "tanh", "tgamma", "trunc", "j0", "j1", "jn", "y0", "y1", "yn", "gamma",
      "signgam", "drem", "finite", "significand", "scalb", "isnan", "isinf", "signbit", "isfinite", "isnormal",
      "fpclassify", "isgreater", "isless", "HUGE_VAL", "INFINITY", "NAN", "M_PI", "M_E", "M_PI_2",
      // <cstdlib>, <cstring>, <strings.h>, <cstdio>, <ctime>, <unistd.h>, <pthread.h>
      "abort", "abs", "atexit", "atof", "atoi", "atol", "bsearch", "calloc", "div", "exit", "free", "getenv", "labs",
      "ldiv", "malloc", "qsort", "rand", "random", "realloc", "srand", "srandom", "strtod", "strtol", "system",
      "index", "rindex", "bcmp", "bcopy", "bzero", "ffs", "memcpy", "memset", "strlen", "strcmp", "strcpy", "strcat",
      "strchr", "strstr", "strtok", "printf", "sprintf", "puts", "putchar", "getchar", "gets", "fopen", "fclose",
      "remove", "rename", "stdin", "stdout", "stderr", "EOF", "FILE", "time", "clock", "difftime", "mktime",
      "timezone", "daylight", "tzname", "tm", "sleep", "usleep", "read", "write", "close", "open", "link", "unlink",
      "pipe", "fork", "select", "stat", "errno", "signal", "raise", "wait", "kill", "getpid", "environ", "optarg",
      "optind", "sync", "nice", "pause", "alarm", "dup", "access", "truncate", "brk", "sbrk", "isalpha", "isdigit",
      "isspace", "isupper", "islower", "toupper", "tolower", "assert", "offsetof", "size_t", "ptrdiff_t", "int8_t",
      "int16_t", "int32_t", "int64_t", "uint8_t", "uint32_t", "uint64_t", "std", "pde", "p3d",
      // pde/java.h and processing.h's own names that are not Processing's
      "Array", "Ref", "MapEntry", "newArray", "mouseIsPressed", "keyIsPressed", "boolean", "Elem", "JavaValue"};
  return names.count(name) > 0;
}

}  // namespace pde2cpp
