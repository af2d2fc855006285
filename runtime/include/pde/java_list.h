// pde/java_list.h - java.util.ArrayList and Processing's IntList, FloatList and StringList,
// in the forms sketches use. A list is an object: a variable holds a Ref to it, as in Java.
//
//   ArrayList<Ball> balls = new ArrayList<Ball>();   ->  Ref<ArrayList<Ball>> balls = new ArrayList<Ball>();
//   balls.add(new Ball());  balls.get(0).move();     ->  balls->add(new Ball());  balls->get(0)->move();
//   for (Ball b : balls) b.show();                   ->  for (Ref<Ball> b : balls) b->show();
//
// As in Java: get/set/remove past the end throw IndexOutOfBoundsException, and changing a list
// while a for-each loop walks it throws ConcurrentModificationException at the loop's next step.
// Part of pde/java.h.
#pragma once

#include <algorithm>
#include <cstring>
#include <vector>

#include "java_array.h"

namespace pde {

// Java's equals() for the values a list or map holds (contains, indexOf, remove, get).
inline bool javaEquals(const String& a, const String& b) { return a.isNull() ? b.isNull() : a.equals(b); }
inline bool javaEquals(float a, float b) {  // Float.equals: the same bits (NaN equals NaN)
  std::uint32_t x, y;
  std::memcpy(&x, &a, 4);
  std::memcpy(&y, &b, 4);
  return (a != a && b != b) || x == y;
}
inline bool javaEquals(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, 8);
  std::memcpy(&y, &b, 8);
  return (a != a && b != b) || x == y;
}
template <class T>
bool javaEquals(const T& a, const T& b) { return a == b; }  // int, char, boolean; arrays: identity

template <class T>
class Ref;
bool objectEquals(Object* a, Object* b);  // a.equals(b), a virtual a class may override
template <class T>
bool javaEquals(const Ref<T>& a, const Ref<T>& b) {
  if (a.get() == nullptr) return b.get() == nullptr;
  if constexpr (boxed<T>) return b.get() != nullptr && *a == *b;  // PVector.equals: the same x, y, z
  else return objectEquals(a.object(), b.object());
}

// Walks a list as Java's iterator does: hasNext() is "cursor != size()", next() checks that the
// list did not change since the loop began.
// It keeps the line of the for (x : list) that made it: Java names that line when the list
// changed under the loop.
template <class List>
class ListIterator {
 public:
  ListIterator(const List* list, int cursor) : list_(list), cursor_(cursor), expected_(list->modCount()), line_(line) {}
  bool operator!=(const ListIterator&) const { return cursor_ != list_->size(); }
  decltype(auto) operator*() const {
    if (list_->modCount() != expected_) line = line_, throwJava("ConcurrentModificationException", "");
    if (cursor_ >= list_->size()) line = line_, throwJava("NoSuchElementException", "");
    return list_->at(cursor_);
  }
  ListIterator& operator++() {
    ++cursor_;
    return *this;
  }

 private:
  const List* list_;
  int cursor_, expected_, line_;
};

template <class T>
class ArrayList : public Object {
 public:
  using value_type = Elem<T>;
  ArrayList() = default;
  explicit ArrayList(int initialCapacity) {
    if (initialCapacity < 0) throwJava("IllegalArgumentException", "Illegal Capacity: " + std::to_string(initialCapacity));
  }
  explicit ArrayList(const Ref<ArrayList>& other) : v_(other->v_) {}

  int size() const { return int(v_.size()); }
  bool isEmpty() const { return v_.empty(); }
  bool add(const value_type& x) {
    ++mod_;
    v_.push_back(x);
    return true;
  }
  void add(int index, const value_type& x) {
    if (index < 0 || index > size()) indexOutOfBounds("IndexOutOfBoundsException", index, size());
    ++mod_;
    v_.insert(v_.begin() + index, x);
  }
  bool addAll(const Ref<ArrayList>& other) {
    std::vector<value_type> copy = other->v_;
    ++mod_;
    v_.insert(v_.end(), copy.begin(), copy.end());
    return !copy.empty();
  }
  value_type get(int index) const { return v_[checked(index)]; }
  value_type set(int index, const value_type& x) {
    value_type old = v_[checked(index)];
    v_[std::size_t(index)] = x;
    return old;
  }
  value_type remove(int index) {
    value_type old = v_[checked(index)];
    ++mod_;
    v_.erase(v_.begin() + index);
    return old;
  }
  // remove(Object): the first element equal to x; pde2cpp writes removeElement for a list of
  // Integer, where remove(int) would take an index (Java tells them apart by the boxed type).
  bool removeElement(const value_type& x) {
    int i = indexOf(x);
    if (i < 0) return false;
    remove(i);
    return true;
  }
  template <class U = T, class = std::enable_if_t<!std::is_integral_v<U>>>
  bool remove(const value_type& x) { return removeElement(x); }
  void clear() {
    ++mod_;
    v_.clear();
  }
  int indexOf(const value_type& x) const {
    for (std::size_t i = 0; i < v_.size(); i++)
      if (javaEquals(v_[i], x)) return int(i);
    return -1;
  }
  int lastIndexOf(const value_type& x) const {
    for (std::size_t i = v_.size(); i-- > 0;)
      if (javaEquals(v_[i], x)) return int(i);
    return -1;
  }
  bool contains(const value_type& x) const { return indexOf(x) >= 0; }
  String toString() override {  // "[a, b, c]"
    String s("[");
    for (std::size_t i = 0; i < v_.size(); i++) s = (i ? s + ", " : s) + str(v_[i]);
    return s + "]";
  }

  ListIterator<ArrayList> begin() const { return {this, 0}; }
  ListIterator<ArrayList> end() const { return {this, size()}; }
  const value_type& at(int i) const { return v_[std::size_t(i)]; }
  int modCount() const { return mod_; }

 private:
  std::size_t checked(int index) const {
    if (index < 0 || index >= size()) indexOutOfBounds("IndexOutOfBoundsException", index, size());
    return std::size_t(index);
  }
  std::vector<value_type> v_;
  int mod_ = 0;
};

// The array() and join() of IntList, FloatList and StringList (processing.data): one text.
template <class T>
Array<T> listArray(const std::vector<T>& v) {
  Array<T> a = newArray<T>(int(v.size()));
  std::copy(v.begin(), v.end(), a.begin());
  return a;
}
template <class T>
String listJoin(const std::vector<T>& v, const String& separator) {
  String s("");
  for (std::size_t i = 0; i < v.size(); i++) s = (i ? s + separator : s) + str(v[i]);
  return s;
}

// Processing's IntList and FloatList (processing.data): one template, the class names Java has.
template <class N>
class NumberList : public Object {
 public:
  NumberList() = default;
  explicit NumberList(int capacity) { (void)capacity; }
  explicit NumberList(const Array<N>& values) : v_(values.begin(), values.end()) {}

  int size() const { return int(v_.size()); }
  void clear() { v_.clear(); }
  N get(int index) const { return v_[checked(index)]; }
  void set(int index, N value) {  // past the end: the list grows, zeros between
    if (index < 0) indexOutOfBounds("ArrayIndexOutOfBoundsException", index, size());
    if (index >= size()) v_.resize(std::size_t(index) + 1, N(0));
    v_[std::size_t(index)] = value;
  }
  void append(N value) { v_.push_back(value); }
  void append(const Array<N>& values) { v_.insert(v_.end(), values.begin(), values.end()); }
  void append(const Ref<NumberList>& list) {
    std::vector<N> copy = list->v_;
    v_.insert(v_.end(), copy.begin(), copy.end());
  }
  void appendUnique(N value) {
    if (!hasValue(value)) append(value);
  }
  void push(N value) { append(value); }
  N pop() {
    if (v_.empty()) throwJava("RuntimeException", "Can't call pop() on an empty list");
    N x = v_.back();
    v_.pop_back();
    return x;
  }
  N remove(int index) {
    N x = v_[checked(index)];
    v_.erase(v_.begin() + index);
    return x;
  }
  int removeValue(N value) {
    int i = index(value);
    if (i >= 0) remove(i);
    return i;
  }
  void insert(int index, N value) {
    if (index < 0 || index > size()) indexOutOfBounds("ArrayIndexOutOfBoundsException", index, size());
    v_.insert(v_.begin() + index, value);
  }
  int index(N what) const {
    for (std::size_t i = 0; i < v_.size(); i++)
      if (v_[i] == what) return int(i);
    return -1;
  }
  bool hasValue(N value) const;
  void increment(int index) {  // IntList: grows like set()
    if (index >= size()) set(index, N(0));
    v_[checked(index)] += N(1);
  }
  void add(int index, N amount) { v_[checked(index)] += amount; }
  void sub(int index, N amount) { v_[checked(index)] -= amount; }
  void mult(int index, N amount) { v_[checked(index)] *= amount; }
  void div(int index, N amount);
  N min() const;
  N max() const;
  int minIndex() const;
  int maxIndex() const;
  N sum() const;
  void sort();
  void sortReverse() {
    sort();
    reverse();
  }
  void reverse() { std::reverse(v_.begin(), v_.end()); }
  Ref<NumberList> copy() const { return new NumberList(*this); }
  Array<N> array() const { return toArray(); }
  Array<N> toArray() const { return listArray(v_); }
  String join(const String& separator) const { return listJoin(v_, separator); }
  String toString() override;  // "IntList size=3 [ 1, 2, 3 ]"

  const N* begin() const { return v_.data(); }
  const N* end() const { return v_.data() + v_.size(); }
  // for shuffle(this): the sketch's random(), so randomSeed() repeats it, as in Processing.
  void shuffleWith(float (*random)(float));

 private:
  std::size_t checked(int index) const {  // Processing's message: new ArrayIndexOutOfBoundsException(index)
    if (index < 0 || index >= size()) throwJava("ArrayIndexOutOfBoundsException", "Array index out of range: " + std::to_string(index));
    return std::size_t(index);
  }
  void checkMinMax(const char* function) const;
  std::vector<N> v_;
};
using IntList = NumberList<int>;
using FloatList = NumberList<float>;

// Processing's StringList: the methods sketches use.
class StringList : public Object {
 public:
  StringList() = default;
  explicit StringList(const Array<String>& values) : v_(values.begin(), values.end()) {}
  int size() const { return int(v_.size()); }
  void clear() { v_.clear(); }
  String get(int index) const { return v_[checked(index)]; }
  void set(int index, const String& value) {
    if (index < 0) indexOutOfBounds("ArrayIndexOutOfBoundsException", index, size());
    if (index >= size()) v_.resize(std::size_t(index) + 1);
    v_[std::size_t(index)] = value;
  }
  void append(const String& value) { v_.push_back(value); }
  void push(const String& value) { append(value); }
  String remove(int index) {
    String x = v_[checked(index)];
    v_.erase(v_.begin() + index);
    return x;
  }
  int index(const String& what) const {
    for (std::size_t i = 0; i < v_.size(); i++)
      if (javaEquals(v_[i], what)) return int(i);
    return -1;
  }
  bool hasValue(const String& value) const { return index(value) >= 0; }
  void sort();  // by String.compareTo
  void reverse() { std::reverse(v_.begin(), v_.end()); }
  Array<String> array() const { return toArray(); }
  Array<String> toArray() const { return listArray(v_); }
  String join(const String& separator) const { return listJoin(v_, separator); }
  String toString() override;  // StringList size=2 [ "a", "b" ]
  const String* begin() const { return v_.data(); }
  const String* end() const { return v_.data() + v_.size(); }

 private:
  std::size_t checked(int index) const {  // Processing's message: new ArrayIndexOutOfBoundsException(index)
    if (index < 0 || index >= size()) throwJava("ArrayIndexOutOfBoundsException", "Array index out of range: " + std::to_string(index));
    return std::size_t(index);
  }
  std::vector<String> v_;
};

}  // namespace pde
