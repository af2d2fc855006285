// pde/java_array.h - Java's arrays: Array<T> is a reference to a fixed-length array (null,
// shared by copies as in Java), with a.length(), bounds-checked a[i] and for (x : a).
//
//   float[] a = new float[n];       ->  Array<float> a = newArray<float>(n);
//   int[][] g = new int[3][4];      ->  Array<Array<int>> g = newArray<int>(3, 4);
//   Ball[] balls = new Ball[10];    ->  Array<Ball> balls = newArray<Ball>(10);   (ten nulls)
//   int[] d = {1, 2, 3};            ->  Array<int> d = {1, 2, 3};
//
// An array of a class type holds references (Array<Ball> holds Ref<Ball>), as Java's does.
// Part of pde/java.h.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <memory>

#include "java_string.h"

namespace pde {

template <class T>
class Array {
 public:
  using value_type = Elem<T>;

  Array() = default;  // null, as a Java array field starts
  Array(std::nullptr_t) {}
  Array(std::initializer_list<value_type> values) : d_(std::make_shared<Data>(values.size())) {
    std::copy(values.begin(), values.end(), d_->v.get());
  }
  // An array of n default values (0, false, null), as `new T[n]`.
  static Array ofLength(int n) {
    if (n < 0) throwJava("NegativeArraySizeException", std::to_string(n));
    Array a;
    a.d_ = std::make_shared<Data>(std::size_t(n));
    return a;
  }

  int length() const { return int(data().n); }
  value_type& operator[](int i) const {
    Data& d = data();
    if (i < 0 || std::size_t(i) >= d.n) indexOutOfBounds("ArrayIndexOutOfBoundsException", i, long(d.n));
    return d.v[std::size_t(i)];
  }
  value_type* begin() const { return data().v.get(); }
  value_type* end() const { return data().v.get() + data().n; }

  bool isNull() const { return !d_; }
  const void* identity() const { return d_.get(); }
  Array clone() const {
    Array a = ofLength(length());
    std::copy(begin(), end(), a.begin());
    return a;
  }

 private:
  // Not a std::vector: vector<bool> has no bool& to hand out for a[i].
  struct Data {
    explicit Data(std::size_t n) : n(n), v(new value_type[n]()) {}  // (): zeros, false, nulls
    std::size_t n;
    std::unique_ptr<value_type[]> v;
  };
  Data& data() const {
    if (!d_) nullPointer();
    return *d_;
  }
  std::shared_ptr<Data> d_;
};

template <class T>
struct JavaValue<Array<T>> : std::true_type {};

template <class T, class U>
bool operator==(const Array<T>& a, const Array<U>& b) { return a.identity() == b.identity(); }
template <class T, class U>
bool operator!=(const Array<T>& a, const Array<U>& b) { return a.identity() != b.identity(); }
template <class T>
bool operator==(const Array<T>& a, std::nullptr_t) { return a.isNull(); }
template <class T>
bool operator!=(const Array<T>& a, std::nullptr_t) { return !a.isNull(); }

// new T[n], new T[n][m]... (each level allocated, as Java does), and new T[n][] (inner null).
template <class T>
Array<T> newArray(int n) { return Array<T>::ofLength(n); }
template <class T, class... Rest>
auto newArray(int n, int m, Rest... rest) {
  using Inner = decltype(newArray<T>(m, rest...));
  // Java checks every dimension before it allocates: a negative one throws first.
  for (int d : {n, m, int(rest)...})
    if (d < 0) throwJava("NegativeArraySizeException", std::to_string(d));
  Array<Inner> a = Array<Inner>::ofLength(n);
  for (int i = 0; i < n; i++) a[i] = newArray<T>(m, rest...);
  return a;
}

// The text Java gives an array in a concatenation: its type and identity ("[I@1b6d3586"); the
// number is not Java's (it never is the same twice there either).
std::string arrayText(const char* javaTypeCode, const void* identity);
template <class T>
const char* javaTypeCode() {
  if constexpr (std::is_same_v<T, int>) return "[I";
  else if constexpr (std::is_same_v<T, float>) return "[F";
  else if constexpr (std::is_same_v<T, double>) return "[D";
  else if constexpr (std::is_same_v<T, long>) return "[J";
  else if constexpr (std::is_same_v<T, bool>) return "[Z";
  else if constexpr (std::is_same_v<T, char16_t>) return "[C";
  else if constexpr (std::is_same_v<T, signed char>) return "[B";
  else if constexpr (std::is_same_v<T, short>) return "[S";
  else return "[L";
}
template <class T>
String str(const Array<T>& a) {
  if (a.isNull()) return String("null");
  return String(arrayText(javaTypeCode<T>(), a.identity()));
}

}  // namespace pde
