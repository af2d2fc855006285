// pde/java_map.h - java.util.HashMap in the forms sketches use, walked in Java's order.
//
//   HashMap<String, Integer> counts = new HashMap<String, Integer>();
//     ->  Ref<HashMap<String, int>> counts = new HashMap<String, int>();
//   for (String k : counts.keySet())               ->  for (String k : counts->keySet())
//   for (Map.Entry<String, Integer> e : counts.entrySet())
//                                                  ->  for (MapEntry<String, int> e : counts->entrySet())
//
// Java's HashMap keeps its entries in buckets chosen by the keys' hashCode() (String's is
// specified), so a sketch that prints a map prints it in an order that looks random but is
// fixed. This one keeps the same buckets, grows at the same sizes and splits them the same way,
// so keySet(), values(), entrySet() and toString() come out in Java's order. (Java turns a
// bucket of 8 or more colliding keys into a tree at 64 buckets or more, which can change the
// order of that bucket; this one keeps the list: only such a bucket's order may differ.)
// Part of pde/java.h.
#pragma once

#include <vector>

#include "java_list.h"

namespace pde {

// hashCode() of the keys Java sketches use.
inline int javaHash(const String& s) { return s.isNull() ? 0 : s.hashCode(); }
inline int javaHash(int v) { return v; }
inline int javaHash(long v) { return int(v ^ long(std::uint64_t(v) >> 32)); }
inline int javaHash(char16_t c) { return c; }
inline int javaHash(bool b) { return b ? 1231 : 1237; }
int javaHash(float v);   // Float.hashCode: floatToIntBits
int javaHash(double v);  // Double.hashCode
int objectHash(Object* o);
template <class T>
int javaHash(const Ref<T>& r) {
  if constexpr (boxed<T>) return 0;  // (a map keyed by vectors: correct, one bucket)
  else return r.get() ? objectHash(r.object()) : 0;
}

template <class K, class V>
class HashMap;

// One entry (Map.Entry): a view of the map's own entry, as Java's is.
template <class K, class V>
class MapEntry {
 public:
  struct Node {
    int hash;
    Elem<K> key;
    Elem<V> value;
    Node* next;
  };
  explicit MapEntry(Node* n = nullptr) : n_(n) {}
  Elem<K> getKey() const { return node()->key; }
  Elem<V> getValue() const { return node()->value; }
  Elem<V> setValue(const Elem<V>& v) const {
    Elem<V> old = node()->value;
    node()->value = v;
    return old;
  }

 private:
  Node* node() const {
    if (!n_) nullPointer();
    return n_;
  }
  Node* n_;
};

template <class K, class V>
class HashMap : public Object {
 public:
  using Node = typename MapEntry<K, V>::Node;
  using Key = Elem<K>;
  using Value = Elem<V>;

  HashMap() = default;
  explicit HashMap(int initialCapacity) {
    if (initialCapacity < 0) throwJava("IllegalArgumentException", "Illegal initial capacity: " + std::to_string(initialCapacity));
    int n = 1;
    while (n < initialCapacity && n < (1 << 30)) n <<= 1;
    firstCapacity_ = n;
  }
  HashMap(const HashMap&) = delete;
  ~HashMap() override { clear(); }

  int size() const { return size_; }
  bool isEmpty() const { return size_ == 0; }
  bool containsKey(const Key& k) const { return find(k) != nullptr; }
  bool containsValue(const Value& v) const {
    for (Node* n : nodes())
      if (javaEquals(n->value, v)) return true;
    return false;
  }
  // get(k): for a missing key Java returns null; for a map to numbers (Integer, Float) the
  // C++ value cannot be null, so get() throws NullPointerException there, as Java does as soon
  // as that null is used as a number. (pde2cpp rejects get(k) == null for such maps.)
  Value get(const Key& k) const {
    Node* n = find(k);
    if (n) return n->value;
    if constexpr (std::is_arithmetic_v<Value>) nullPointer();
    else return Value();
  }
  Value getOrDefault(const Key& k, const Value& otherwise) const {
    Node* n = find(k);
    return n ? n->value : otherwise;
  }
  // put(k, v): replaces the value of a key already there (its place stays); a new key goes at
  // the end of its bucket, then the table doubles past 3/4 full.
  Value put(const Key& k, const Value& v);
  Value remove(const Key& k);
  void clear() {
    for (Node*& head : table_) {
      for (Node* n = head; n;) {
        Node* next = n->next;
        delete n;
        n = next;
      }
      head = nullptr;
    }
    if (size_) ++mod_;
    size_ = 0;
  }
  String toString() override {  // "{a=1, b=2}"
    String s("{");
    bool first = true;
    for (Node* n : nodes()) {
      s = (first ? s : s + ", ") + str(n->key) + "=" + str(n->value);
      first = false;
    }
    return s + "}";
  }

  // keySet(), values(), entrySet(): views walked in bucket order.
  template <int What>
  class View {
   public:
    class iterator {
     public:
      iterator(const HashMap* m, std::size_t bucket) : m_(m), bucket_(bucket), expected_(m->mod_), line_(line) { settle(); }
      bool operator!=(const iterator& o) const { return n_ != o.n_; }
      auto operator*() const {
        if (m_->mod_ != expected_) line = line_, throwJava("ConcurrentModificationException", "");
        if constexpr (What == 0) return n_->key;
        else if constexpr (What == 1) return n_->value;
        else return MapEntry<K, V>(n_);
      }
      iterator& operator++() {
        n_ = n_->next;
        if (!n_) {
          ++bucket_;
          settle();
        }
        return *this;
      }

     private:
      void settle() {  // the first entry at or after bucket_
        for (; !n_ && bucket_ < m_->table_.size(); ++bucket_)
          if ((n_ = m_->table_[bucket_])) return;
      }
      const HashMap* m_;
      std::size_t bucket_;
      Node* n_ = nullptr;
      int expected_, line_;
    };
    explicit View(const HashMap* m) : m_(m) {}
    iterator begin() const { return iterator(m_, 0); }
    iterator end() const { return iterator(m_, m_->table_.size()); }
    int size() const { return m_->size_; }

   private:
    const HashMap* m_;
  };
  View<0> keySet() const { return View<0>(this); }
  View<1> values() const { return View<1>(this); }
  View<2> entrySet() const { return View<2>(this); }

 private:
  static int spread(int h) { return h ^ int(std::uint32_t(h) >> 16); }  // HashMap.hash()
  Node* find(const Key& k) const {
    if (table_.empty()) return nullptr;
    int h = spread(javaHash(k));
    for (Node* n = table_[std::size_t(h) & (table_.size() - 1)]; n; n = n->next)
      if (n->hash == h && javaEquals(n->key, k)) return n;
    return nullptr;
  }
  std::vector<Node*> nodes() const {
    std::vector<Node*> out;
    for (Node* head : table_)
      for (Node* n = head; n; n = n->next) out.push_back(n);
    return out;
  }
  void resize();

  std::vector<Node*> table_;
  int size_ = 0, mod_ = 0, firstCapacity_ = 16;
};

template <class K, class V>
typename HashMap<K, V>::Value HashMap<K, V>::put(const Key& k, const Value& v) {
  if (table_.empty()) table_.assign(std::size_t(firstCapacity_), nullptr);
  int h = spread(javaHash(k));
  Node** slot = &table_[std::size_t(h) & (table_.size() - 1)];
  int chain = 0;
  for (; *slot; slot = &(*slot)->next, ++chain) {
    if ((*slot)->hash == h && javaEquals((*slot)->key, k)) {
      Value old = (*slot)->value;
      (*slot)->value = v;
      return old;
    }
  }
  *slot = new Node{h, k, v, nullptr};
  ++mod_;
  // Java: a bucket that reaches 8 entries in a table under 64 buckets doubles the table.
  // (The new entry is the 9th of its bucket: Java treeifies, which under 64 buckets resizes.)
  if (chain >= 8 && table_.size() < 64) resize();
  if (++size_ > int(table_.size() * 3 / 4)) resize();
  return Value();
}

template <class K, class V>
typename HashMap<K, V>::Value HashMap<K, V>::remove(const Key& k) {
  if (table_.empty()) return Value();
  int h = spread(javaHash(k));
  for (Node** slot = &table_[std::size_t(h) & (table_.size() - 1)]; *slot; slot = &(*slot)->next) {
    Node* n = *slot;
    if (n->hash == h && javaEquals(n->key, k)) {
      Value old = n->value;
      *slot = n->next;
      delete n;
      --size_;
      ++mod_;
      return old;
    }
  }
  return Value();
}

// Doubling: each bucket j splits into j (the hash bit of the old size is 0) and j + old size
// (it is 1), each keeping its entries' order, as HashMap.resize() does.
template <class K, class V>
void HashMap<K, V>::resize() {
  std::size_t old = table_.size();
  std::vector<Node*> next(old * 2, nullptr);
  for (std::size_t j = 0; j < old; j++) {
    Node **lo = &next[j], **hi = &next[j + old];
    for (Node* n = table_[j]; n;) {
      Node* after = n->next;
      n->next = nullptr;
      Node**& tail = (std::size_t(n->hash) & old) ? hi : lo;
      *tail = n;
      tail = &n->next;
      n = after;
    }
  }
  table_.swap(next);
}

}  // namespace pde
