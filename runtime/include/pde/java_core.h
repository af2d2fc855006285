// pde/java_core.h - Java's meaning for the C++ that pde2cpp writes: where the sketch is when
// it stops (the .pde file and line), Java's exceptions, object references, and the integer
// operations whose C++ meaning differs from Java's (division, shifts, float-to-int casts).
//
// Part of pde/java.h; see that header for the whole picture.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

static_assert(sizeof(long) == 8, "Java's long is a C++ long here (an LP64 platform)");

namespace pde {

class String;
template <class T>
class Ref;

// ---------------------------------------------------------------------------------------------
// Where the sketch is. A translated function opens a Frame (its name and .pde tab) and each
// statement sets `line` first; a Java exception reads them, so its message names the .pde line
// and the calls that led there. A Frame gives the caller's line back when the call returns.
// (`pde2cpp --print` leaves this bookkeeping out: the port reads as a hand port; an exception
// then says that the line is not known.)
// ---------------------------------------------------------------------------------------------
inline int line = 0;
struct Frame;
inline Frame* topFrame = nullptr;

struct Frame {
  const char* function;
  const char* file;
  int callerLine;
  Frame* caller;
  Frame(const char* function, const char* file)
      : function(function), file(file), callerLine(line), caller(topFrame) {
    topFrame = this;
    line = 0;
  }
  ~Frame() {
    line = callerLine;
    topFrame = caller;
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;
};

// ---------------------------------------------------------------------------------------------
// Java's exceptions. what() is one line: "ArrayIndexOutOfBoundsException: Index 5 out of
// bounds for length 5 (Ball.pde:12 in Ball.move(), called from sketch.pde:30 in draw())".
// The runtime's frame loop prints it and stops the sketch with exit code 1, as Processing does.
// ---------------------------------------------------------------------------------------------
class JavaException : public std::runtime_error {
 public:
  JavaException(const std::string& javaClass, const std::string& detail);
  const std::string& javaClass() const { return javaClass_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string javaClass_, detail_;
};

// The location part of the message: "(file:line in f(), called from ...)", or "" when unknown.
std::string whereNow();

[[noreturn]] void throwJava(const char* javaClass, const std::string& detail);
[[noreturn]] void nullPointer();
[[noreturn]] void indexOutOfBounds(const char* javaClass, long index, long length);
[[noreturn]] void divideByZero();

// ---------------------------------------------------------------------------------------------
// Integer arithmetic as Java does it. + - * wrap (the sketch is built with -fwrapv); these are
// the operations that -fwrapv does not make Java's.
// ---------------------------------------------------------------------------------------------
// (int) x for a float or double: NaN gives 0, values past the range saturate (JLS 5.1.3).
template <class F>
constexpr int toInt(F x) {
  static_assert(std::is_floating_point_v<F>, "toInt converts a float or a double");
  if (x != x) return 0;
  if (x >= 2147483647.0) return std::numeric_limits<int>::max();
  if (x <= -2147483648.0) return std::numeric_limits<int>::min();
  return int(x);
}
// (long) x likewise.
template <class F>
constexpr long toLong(F x) {
  static_assert(std::is_floating_point_v<F>, "toLong converts a float or a double");
  if (x != x) return 0;
  if (x >= 9223372036854775807.0) return std::numeric_limits<long>::max();
  if (x <= -9223372036854775808.0) return std::numeric_limits<long>::min();
  return long(x);
}

// a / b and a % b: ArithmeticException for b == 0; MIN / -1 wraps to MIN (C++: a trap).
template <class I>
constexpr I div(I a, I b) {
  static_assert(std::is_same_v<I, int> || std::is_same_v<I, long>, "Java divides int or long");
  if (b == 0) divideByZero();
  if (b == -1) return I(0) - a;  // wraps for MIN under -fwrapv, as Java's does
  return a / b;
}
template <class I>
constexpr I mod(I a, I b) {
  static_assert(std::is_same_v<I, int> || std::is_same_v<I, long>, "Java divides int or long");
  if (b == 0) divideByZero();
  if (b == -1) return 0;
  return a % b;
}

// Shifts: Java uses the low 5 (int) or 6 (long) bits of the count; << of a negative value is
// defined; >>> shifts in zeros. The left operand alone gives the type (JLS 15.19): the count is
// an int here whatever its Java type (its low bits survive the conversion), so 1L << 70 and
// x << n with a long n each choose one overload.
constexpr int shl(int a, int n) { return int(std::uint32_t(a) << (n & 31)); }
constexpr long shl(long a, int n) { return long(std::uint64_t(a) << (n & 63)); }
constexpr int shr(int a, int n) { return a >> (n & 31); }
constexpr long shr(long a, int n) { return a >> (n & 63); }
constexpr int ushr(int a, int n) { return int(std::uint32_t(a) >> (n & 31)); }
constexpr long ushr(long a, int n) { return long(std::uint64_t(a) >> (n & 63)); }

// ---------------------------------------------------------------------------------------------
// Objects and references. A Java class becomes a C++ class derived from Object; a variable of
// that type is a Ref<T>: a counted reference that can be null, copied freely (both copies name
// the same object, as in Java), and checked on every use (null: NullPointerException).
// Objects are freed when the last reference goes (reference counting: a cycle of objects that
// refer to each other is never freed, a leak Java's collector would not have).
// ---------------------------------------------------------------------------------------------
class Object {
 public:
  Object() = default;
  Object(const Object&) : refs_(0) {}
  Object& operator=(const Object&) { return *this; }
  virtual ~Object() = default;
  // Java's Object methods a sketch may override (default: identity, as in Java).
  virtual String toString();
  virtual int hashCode();
  virtual bool equals(const Ref<Object>& other);

 private:
  template <class>
  friend class Ref;
  friend struct Hold;
  int refs_ = 0;
};

// Keeps `this` alive while a constructor hands `this` to other code (pde2cpp opens one in such
// constructors): without it, a reference made from `this` and dropped would free the object
// before `new` returns it.
struct Hold {
  Object* object;
  explicit Hold(Object* o) : object(o) { ++object->refs_; }
  ~Hold() { --object->refs_; }
};

// A class that is not a Java object of the sketch (Processing's PVector is a C++ value) is
// held in a box, so that a Ref<PVector> names one vector as Java's PVector variables do.
template <class T>
struct Box : Object {
  explicit Box(T v) : value(std::move(v)) {}
  T value;
};
template <class T>
constexpr bool boxed = std::conjunction_v<std::is_class<T>, std::negation<std::is_base_of<Object, T>>,
                                          std::negation<std::is_polymorphic<T>>>;

template <class T>
Object* asObject(T* p) {
  if constexpr (std::is_base_of_v<Object, T>) return p;
  else return dynamic_cast<Object*>(p);  // an interface: find the object that implements it
}

template <class T>
class Ref {
 public:
  using element_type = T;
  Ref() = default;
  Ref(std::nullptr_t) {}
  // Ref<Ball> b = new Ball(...): the reference owns the new object from here on.
  Ref(T* p) {
    if constexpr (boxed<T>) {
      if (p) {
        auto* box = new Box<T>(std::move(*p));
        delete p;
        p_ = &box->value, o_ = box;
      }
    } else if (p) {
      p_ = p, o_ = asObject(p);
    }
    retain();
  }
  // A value type's value (PVector.sub(a, b) returns a new vector): boxed, a new object.
  template <class U, class = std::enable_if_t<std::is_same_v<U, T> && boxed<U>>>
  Ref(const U& value) {
    auto* box = new Box<T>(value);
    p_ = &box->value, o_ = box;
    retain();
  }
  Ref(const Ref& o) : p_(o.p_), o_(o.o_) { retain(); }
  Ref(Ref&& o) noexcept : p_(o.p_), o_(o.o_) { o.p_ = nullptr, o.o_ = nullptr; }
  template <class U, class = std::enable_if_t<!std::is_same_v<U, T> && std::is_convertible_v<U*, T*>>>
  Ref(const Ref<U>& o) : p_(o.get()), o_(o.object()) { retain(); }
  ~Ref() { release(); }
  Ref& operator=(Ref o) noexcept {
    std::swap(p_, o.p_);
    std::swap(o_, o.o_);
    return *this;
  }

  T* operator->() const {
    if (!p_) nullPointer();
    return p_;
  }
  T& operator*() const {
    if (!p_) nullPointer();
    return *p_;
  }
  T* get() const { return p_; }
  // A boxed value where the C++ API takes the value: PVector::sub(a, b), line(a.x, ...).
  operator T&() const { return **this; }
  Object* object() const { return o_; }  // what is counted: the object, or its box

  // for (T x : list) over a Ref to a list
  auto begin() const { return (**this).begin(); }
  auto end() const { return (**this).end(); }

 private:
  void retain() {
    if (o_) ++o_->refs_;
  }
  void release() {
    if (o_ && --o_->refs_ == 0) delete o_;
  }
  // Two pointers, so that the class needs T complete only where it is used (a global Ref<Ball>
  // comes before class Ball in the port): the value, and the counted object holding it.
  T* p_ = nullptr;
  Object* o_ = nullptr;
};

template <class T, class U>
bool operator==(const Ref<T>& a, const Ref<U>& b) { return a.object() == b.object(); }
template <class T, class U>
bool operator!=(const Ref<T>& a, const Ref<U>& b) { return !(a == b); }
template <class T>
bool operator==(const Ref<T>& a, std::nullptr_t) { return a.get() == nullptr; }
template <class T>
bool operator!=(const Ref<T>& a, std::nullptr_t) { return a.get() != nullptr; }
template <class T>
bool operator==(std::nullptr_t, const Ref<T>& a) { return a.get() == nullptr; }
template <class T>
bool operator!=(std::nullptr_t, const Ref<T>& a) { return a.get() != nullptr; }

// The class name a message shows ("Ball"), from the C++ type.
std::string className(const std::type_info& type);

// x instanceof T
template <class T, class U>
bool instanceOf(const Ref<U>& x) {
  return x.get() != nullptr && dynamic_cast<T*>(x.get()) != nullptr;
}

// (T) x: ClassCastException when x is not a T (null stays null, as in Java).
template <class T, class U>
Ref<T> cast(const Ref<U>& x) {
  if (x.get() == nullptr) return nullptr;
  T* p = dynamic_cast<T*>(x.get());
  if (!p) throwJava("ClassCastException", "class " + className(typeid(*x.get())) +
                                              " cannot be cast to class " + className(typeid(T)));
  return Ref<T>(p);
}

// What a container of Java values holds for T: a Ref for a class type (a Java object), the value
// itself for a primitive, a String or an array (types that say so with JavaValue).
template <class T>
struct JavaValue : std::bool_constant<!std::is_class_v<T>> {};
template <class T>
using Elem = std::conditional_t<JavaValue<T>::value, T, Ref<T>>;

}  // namespace pde
