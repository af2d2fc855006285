// java_runtime.cpp - Java's exceptions with the .pde line, Object's defaults, hashes, and
// Processing's string and array functions on Java values.
#include <cxxabi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <typeinfo>

#include "pde/java.h"
#include "processing.h"

namespace pde {

// ---- exceptions ---------------------------------------------------------------------------------
std::string whereNow() {
  const Frame* f = topFrame;
  if (!f || line <= 0) return "";
  std::string s = std::string(f->file) + ":" + std::to_string(line) + " in " + f->function + "()";
  for (int calls = 0; f->caller && calls < 8; f = f->caller, calls++) {
    const Frame* c = f->caller;
    s += std::string(calls ? ", " : ", called from ") + c->file + ":" + std::to_string(f->callerLine) + " in " +
         c->function + "()";
  }
  return "(" + s + ")";
}

namespace {
std::string messageOf(const std::string& javaClass, const std::string& detail) {
  std::string where = whereNow();
  std::string m = javaClass + (detail.empty() ? "" : ": " + detail);
  return where.empty() ? m + " (line not known: built without pde2cpp's line markers)" : m + " " + where;
}
}  // namespace

JavaException::JavaException(const std::string& javaClass, const std::string& detail)
    : std::runtime_error(messageOf(javaClass, detail)), javaClass_(javaClass), detail_(detail) {}

void throwJava(const char* javaClass, const std::string& detail) { throw JavaException(javaClass, detail); }
void nullPointer() { throwJava("NullPointerException", ""); }
void indexOutOfBounds(const char* javaClass, long index, long length) {
  throwJava(javaClass, "Index " + std::to_string(index) + " out of bounds for length " + std::to_string(length));
}
void divideByZero() { throwJava("ArithmeticException", "/ by zero"); }

std::string className(const std::type_info& type) {
  int status = 0;
  char* name = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string s = status == 0 && name ? name : type.name();
  std::free(name);
  if (s.rfind("pde::", 0) == 0) s = s.substr(5);
  return s;
}

// ---- Object ---------------------------------------------------------------------------------------
int Object::hashCode() { return int(reinterpret_cast<std::uintptr_t>(this) >> 4) & 0x7fffffff; }
String Object::toString() { return String(className(typeid(*this)) + "@" + hex(hashCode()).toLowerCase().utf8()); }
bool Object::equals(const Ref<Object>& other) { return other.get() == this; }
bool objectEquals(Object* a, Object* b) { return a->equals(Ref<Object>(b)); }
int objectHash(Object* o) { return o->hashCode(); }

int javaHash(float v) {
  if (v != v) return 0x7fc00000;
  std::int32_t bits;
  std::memcpy(&bits, &v, 4);
  return bits;
}
int javaHash(double v) {
  std::uint64_t bits;
  if (v != v) bits = 0x7ff8000000000000ULL;
  else std::memcpy(&bits, &v, 8);
  return int(bits ^ (bits >> 32));
}

std::string arrayText(const char* code, const void* identity) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "@%x", unsigned(reinterpret_cast<std::uintptr_t>(identity) >> 4));
  return std::string(code) + std::string(buf);
}

void printLine(const String& s) { ::println(s.utf8()); }
void println(const String& s) { ::println(s.utf8()); }
void print(const String& s) { ::print(s.utf8()); }

// ---- IntList / FloatList / StringList ---------------------------------------------------------------
template <class N>
bool NumberList<N>::hasValue(N value) const {
  for (N x : v_)
    if (x == value || (value != value && x != x)) return true;  // FloatList: NaN finds NaN
  return false;
}
template <class N>
void NumberList<N>::div(int index, N amount) {
  std::size_t i = checked(index);
  if constexpr (std::is_integral_v<N>) v_[i] = pde::div(v_[i], amount);
  else v_[i] /= amount;
}
template <class N>
void NumberList<N>::checkMinMax(const char* function) const {
  if (v_.empty())
    throwJava("RuntimeException", std::string("Cannot use ") + function + "() on an empty " +
                                      (std::is_integral_v<N> ? "IntList." : "FloatList."));
}
// FloatList skips NaN; IntList compares plainly. Ties: the first.
template <class N>
int NumberList<N>::minIndex() const {
  checkMinMax("minIndex");
  int at = -1;
  for (std::size_t i = 0; i < v_.size(); i++)
    if (v_[i] == v_[i] && (at < 0 || v_[i] < v_[std::size_t(at)])) at = int(i);
  return at;
}
template <class N>
int NumberList<N>::maxIndex() const {
  checkMinMax("maxIndex");
  int at = -1;
  for (std::size_t i = 0; i < v_.size(); i++)
    if (v_[i] == v_[i] && (at < 0 || v_[i] > v_[std::size_t(at)])) at = int(i);
  return at;
}
template <class N>
N NumberList<N>::min() const {
  checkMinMax("min");
  int i = minIndex();  // -1: a FloatList of NaNs only
  if constexpr (std::is_floating_point_v<N>)
    if (i < 0) return N(NAN);
  return v_[std::size_t(i)];
}
template <class N>
N NumberList<N>::max() const {
  checkMinMax("max");
  int i = maxIndex();  // -1: a FloatList of NaNs only
  if constexpr (std::is_floating_point_v<N>)
    if (i < 0) return N(NAN);
  return v_[std::size_t(i)];
}
template <class N>
N NumberList<N>::sum() const {
  if constexpr (std::is_integral_v<N>) {
    long total = 0;
    for (N x : v_) total += x;
    if (total > 2147483647L || total < -2147483648L)
      throwJava("RuntimeException", "sum() exceeds 2147483647, use sumLong()");
    return N(total);
  } else {
    double total = 0;  // FloatList.sum() adds in double
    for (N x : v_) total += x;
    return N(total);
  }
}
namespace {
// Java's Arrays.sort order for floats: Float.compare (-0.0 < 0.0, NaN after everything).
bool floatLess(float a, float b) {
  if (a < b) return true;
  if (a > b || a != a) return false;
  if (b != b) return true;
  return std::signbit(a) && !std::signbit(b);
}
}  // namespace
template <class N>
void NumberList<N>::sort() {
  if constexpr (std::is_integral_v<N>) std::sort(v_.begin(), v_.end());
  else std::sort(v_.begin(), v_.end(), floatLess);
}
template <class N>
void NumberList<N>::shuffleWith(float (*random)(float)) {  // IntList.shuffle(PApplet)
  for (int num = size(); num > 1;) {
    int value = toInt(random(float(num)));
    num--;
    std::swap(v_[std::size_t(num)], v_[std::size_t(value)]);
  }
}
template <class N>
String NumberList<N>::toString() {
  return String(std::is_integral_v<N> ? "IntList" : "FloatList") + " size=" + size() + " [ " + join(String(", ")) + " ]";
}
template class NumberList<int>;
template class NumberList<float>;

void StringList::sort() {
  std::sort(v_.begin(), v_.end(), [](const String& a, const String& b) { return a.compareTo(b) < 0; });
}
String StringList::toString() {
  String s("StringList size=");
  s = s + size() + " [ ";
  for (std::size_t i = 0; i < v_.size(); i++) s = (i ? s + ", " : s) + "\"" + v_[i] + "\"";
  return s + " ]";
}

// ---- PApplet's string functions -------------------------------------------------------------------
String join(const Array<String>& list, const String& separator) {
  String s("");
  for (int i = 0; i < list.length(); i++) s = (i ? s + separator : s) + list[i];
  return s;
}
Array<String> split(const String& value, char16_t delim) { return split(value, str(delim)); }
// PApplet.split: every piece, empty ones included (not Java's String.split).
Array<String> split(const String& value, const String& delim) {
  const std::u16string &u = value.units(), &d = delim.units();
  std::vector<String> parts;
  std::size_t at = 0;
  if (!d.empty())
    for (std::size_t hit; (hit = u.find(d, at)) != std::u16string::npos; at = hit + d.size())
      parts.push_back(String(u.substr(at, hit - at)));
  parts.push_back(String(u.substr(at)));
  Array<String> a = newArray<String>(int(parts.size()));
  std::copy(parts.begin(), parts.end(), a.begin());
  return a;
}
Array<String> splitTokens(const String& value) { return splitTokens(value, String(" \t\n\r\f\u00A0")); }
Array<String> splitTokens(const String& value, const String& delims) {
  const std::u16string &u = value.units(), &d = delims.units();
  std::vector<String> parts;
  std::u16string token;
  for (char16_t c : u) {
    if (d.find(c) != std::u16string::npos) {
      if (!token.empty()) parts.push_back(String(token));
      token.clear();
    } else {
      token += c;
    }
  }
  if (!token.empty()) parts.push_back(String(token));
  Array<String> a = newArray<String>(int(parts.size()));
  std::copy(parts.begin(), parts.end(), a.begin());
  return a;
}
String trim(const String& s) {  // PApplet.trim: also the non-breaking space
  if (s.isNull()) return s;
  return s.replace(u'\u00A0', u' ').trim();
}
String hex(int value) { return hex(value, 8); }
String hex(int value, int digits) {
  static const char* k = "0123456789ABCDEF";
  std::string s;
  for (int i = 0; i < 8; i++) s = k[(std::uint32_t(value) >> (4 * i)) & 15] + s;
  if (digits < 8) s = s.substr(std::size_t(8 - std::max(digits, 0)));
  return String(s);
}
String binary(int value) {  // Integer.toBinaryString: no leading zeros
  std::string s;
  std::uint32_t v = std::uint32_t(value);
  do {
    s = char('0' + (v & 1)) + s;
    v >>= 1;
  } while (v);
  return String(s);
}
String binary(int value, int digits) {
  std::string s;
  for (int i = 0; i < std::min(digits, 32); i++) s = char('0' + ((std::uint32_t(value) >> i) & 1)) + s;
  return String(s);
}
int unhex(const String& s) { return int(std::strtoul(s.utf8().c_str(), nullptr, 16)); }
int unbinary(const String& s) { return int(std::strtoul(s.utf8().c_str(), nullptr, 2)); }

Array<int> sort(const Array<int>& a) {
  Array<int> r = a.clone();
  std::sort(r.begin(), r.end());
  return r;
}
Array<float> sort(const Array<float>& a) {
  Array<float> r = a.clone();
  std::sort(r.begin(), r.end(), floatLess);
  return r;
}
Array<String> sort(const Array<String>& a) {
  Array<String> r = a.clone();
  std::sort(r.begin(), r.end(), [](const String& x, const String& y) { return x.compareTo(y) < 0; });
  return r;
}

}  // namespace pde

namespace pde {
// Math.random(): java.util.Random's generator (48-bit LCG) from a fixed seed, nextDouble().
double mathRandom() {
  static std::uint64_t seed = (0x5DEECE66DULL ^ 0) & ((1ULL << 48) - 1);
  auto next = [](int bits) {
    seed = (seed * 0x5DEECE66DULL + 0xBULL) & ((1ULL << 48) - 1);
    return std::int64_t(seed >> (48 - bits));
  };
  std::int64_t hi = next(26), lo = next(27);
  return double((hi << 27) + lo) * 0x1.0p-53;
}
}  // namespace pde
