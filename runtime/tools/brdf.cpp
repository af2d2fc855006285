// brdf - the student's calculator for the chapter's specular reflection models.
//
//   brdf [--float] COMMAND ARGS...     (brdf --help lists the commands)
//
// Evaluates one function and prints the value with 9 significant digits (printf "%.9g"), one
// per line: by default the double-precision reference runtime/shading/brdf.h; with --float
// the shared lighting source runtime/shading/lighting.h, the float code both renderers run.
// Bad input (unknown command, wrong argument count, a non-number, NaN/Inf, a value outside the
// function's domain) prints one line naming the command and the argument, and exits 2.
#include "shading/brdf.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "shading/lighting.h"
#include "shading/metals.h"

namespace {

struct Command {
  const char* name;
  const char* args;  // argument names, space separated; [X] is optional
  const char* help;
};

const Command kCommands[] = {
    {"fresnel-dielectric", "COS N",
     "Fresnel reflectance (Rs+Rp)/2 of a dielectric; COS = cos of the incidence angle in "
     "[-1,1] (< 0: from inside), N = relative index > 0"},
    {"fresnel-conductor", "COS N K",
     "Fresnel reflectance of a metal with complex index N + iK; COS in [0,1], N > 0, K >= 0"},
    {"beckmann", "COS M",
     "the chapter's Beckmann D = exp(-tan^2/m^2)/(4 m^2 cos^4) (integrates to pi/4); "
     "COS = N.H in [-1,1], M = roughness > 0"},
    {"beckmann-normalized", "COS M", "normalised Beckmann D = exp(-tan^2/m^2)/(pi m^2 cos^4)"},
    {"gaussian", "COS M", "Blinn's Gaussian distribution exp(-(xi/m)^2), xi = acos(COS)"},
    {"trowbridge-reitz", "COS M",
     "Blinn's ellipsoid (Trowbridge-Reitz) distribution (m^2/(cos^2 (m^2-1)+1))^2"},
    {"geometry", "NdotH NdotV NdotL VdotH",
     "geometric attenuation G = min(1, 2(N.H)(N.V)/(V.H), 2(N.H)(N.L)/(V.H)); cosines in [-1,1]"},
    {"phong", "RdotV EXP", "Phong's power term max(R.V,0)^EXP; RdotV in [-1,1], EXP >= 0"},
    {"blinn", "NdotH EXP", "Blinn-Phong power term max(N.H,0)^EXP; NdotH in [-1,1], EXP >= 0"},
    {"cook-torrance", "THETA_L THETA_V PHI M N [K]",
     "Cook-Torrance rho_s = (F/pi) D G/((N.L)(N.V)) with the chapter's D; angles in degrees "
     "from the normal, PHI = azimuth between L and V; M > 0, N > 0, K >= 0 (default 0: "
     "dielectric)"},
    {"half-vector", "Lx Ly Lz Vx Vy Vz",
     "H = (L+V)/|L+V| after normalising L and V; prints Hx, Hy, Hz"},
    {"metal", "SYMBOL",
     "n, k and F0 per channel (R, G, B = 650, 550, 450 nm) of Fe, Al, Au, Ag or Cu "
     "(symbol or name, any case)"},
};

void printHelp() {
  std::printf(
      "usage: brdf [--float] COMMAND ARGS...\n"
      "Evaluates the shading chapter's specular reflection functions and prints each value\n"
      "with 9 significant digits, one per line: by default the double-precision reference\n"
      "(runtime/shading/brdf.h).\n"
      "  --float   the float code the renderers run instead (runtime/shading/lighting.h)\n"
      "  --help    this list\n\ncommands:\n");
  for (const Command& c : kCommands) std::printf("  %s %s\n      %s\n", c.name, c.args, c.help);
  std::printf(
      "\nbad input (unknown command, wrong argument count, non-number, NaN, value out of\n"
      "the domain) prints one line and exits with status 2.\n");
}

[[noreturn]] void fail(const std::string& msg) {
  std::fprintf(stderr, "%s\n", msg.c_str());
  std::exit(2);
}

void printValue(double v) { std::printf("%.9g\n", v); }

// The functions, by precision: double is the reference brdf.h, float the renderers' lighting.h.
template <typename T> struct Fns;
template <> struct Fns<double> {
  using V = glm::dvec3;
  static double fresnelDielectric(double c, double n) { return p3d::brdf::fresnelDielectric(c, n); }
  static double fresnelConductor(double c, double n, double k) { return p3d::brdf::fresnelConductor(c, n, k); }
  static double beckmann(double c, double m) { return p3d::brdf::beckmann(c, m); }
  static double beckmannNormalized(double c, double m) { return p3d::brdf::beckmannNormalized(c, m); }
  static double gaussian(double c, double m) { return p3d::brdf::gaussian(c, m); }
  static double trowbridgeReitz(double c, double m) { return p3d::brdf::trowbridgeReitz(c, m); }
  static double geometry(double h, double v, double l, double vh) { return p3d::brdf::geometry(h, v, l, vh); }
  static double phong(double c, double e) { return p3d::brdf::phong(c, e); }
  static double blinnPhong(double c, double e) { return p3d::brdf::blinnPhong(c, e); }
  static double cookTorrance(const V& N, const V& L, const V& W, double m, double n, double k) {
    return p3d::brdf::cookTorrance(N, L, W, m, n, k);
  }
  static bool halfVector(const V& L, const V& W, V& H) { return p3d::brdf::halfVector(L, W, H); }
};
template <> struct Fns<float> {
  using V = glm::vec3;
  static float fresnelDielectric(float c, float n) { return p3d::shading::fresnelDielectric(c, n); }
  static float fresnelConductor(float c, float n, float k) { return p3d::shading::fresnelConductor(c, n, k); }
  static float beckmann(float c, float m) { return p3d::shading::beckmann(c, m); }
  static float beckmannNormalized(float c, float m) { return p3d::shading::beckmannNormalized(c, m); }
  static float gaussian(float c, float m) { return p3d::shading::gaussian(c, m); }
  static float trowbridgeReitz(float c, float m) { return p3d::shading::trowbridgeReitz(c, m); }
  static float geometry(float h, float v, float l, float vh) { return p3d::shading::geometry(h, v, l, vh); }
  static float phong(float c, float e) { return p3d::shading::phong(c, e); }
  static float blinnPhong(float c, float e) { return p3d::shading::blinnPhong(c, e); }
  static float cookTorrance(const V& N, const V& L, const V& W, float m, float n, float k) {
    return p3d::shading::cookTorrance(N, L, W, m, n, k);
  }
  static bool halfVector(const V& L, const V& W, V& H) { return p3d::shading::halfVector(L, W, H); }
};

// Arguments of one command, converted to T, with the domain checks of that command.
template <typename T>
class Args {
 public:
  Args(const Command& cmd, const std::vector<std::string>& args) : cmd_(cmd), args_(args) {
    names_ = split(cmd.args);
    size_t required = 0;
    for (const std::string& n : names_) required += n[0] != '[';
    if (args.size() < required || args.size() > names_.size()) {
      std::string want = required == names_.size()
                             ? std::to_string(required)
                             : std::to_string(required) + " or " + std::to_string(names_.size());
      fail(std::string("brdf ") + cmd.name + ": expected " + want + " arguments (" + cmd.args +
           "), got " + std::to_string(args.size()));
    }
  }
  size_t size() const { return args_.size(); }
  const std::string& text(size_t i) const { return args_[i]; }

  // Argument i as a finite number (in T).
  T number(size_t i) const {
    const std::string& s = args_[i];
    const char* p = s.c_str();
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(p, &end);
    if (s.empty() || end == p || *end != '\0') bad(i, "is not a number");
    if (std::isnan(v)) bad(i, "is NaN");
    if (!std::isfinite(v) || std::abs(v) > double(std::numeric_limits<T>::max()))
      bad(i, std::is_same_v<T, float> ? "is not a finite float" : "is not a finite number");
    return static_cast<T>(v);
  }
  T inRange(size_t i, T lo, T hi) const {
    T v = number(i);
    if (v < lo || v > hi) bad(i, "is out of the domain [" + fmt(lo) + ", " + fmt(hi) + "]");
    return v;
  }
  T positive(size_t i) const {
    T v = number(i);
    if (!(v > T(0))) bad(i, "is out of the domain (must be > 0)");
    return v;
  }
  T nonNegative(size_t i) const {
    T v = number(i);
    if (v < T(0)) bad(i, "is out of the domain (must be >= 0)");
    return v;
  }
  // A roughness: > 0; values the functions clamp get a note on stderr.
  T roughness(size_t i) const {
    T m = positive(i);
    T lo = p3d::brdf::kMinRoughness<T>, hi = p3d::brdf::kMaxRoughness<T>;
    if (m < lo || m > hi)
      std::fprintf(stderr, "brdf %s: note: %s = %s is clamped to %s\n", cmd_.name,
                   names_[i].c_str(), args_[i].c_str(), fmt(m < lo ? lo : hi).c_str());
    return m;
  }
  [[noreturn]] void bad(size_t i, const std::string& why) const {
    std::string name = names_[i];
    if (name.front() == '[') name = name.substr(1, name.size() - 2);
    fail(std::string("brdf ") + cmd_.name + ": " + name + " = '" + args_[i] + "' " + why);
  }

 private:
  static std::vector<std::string> split(const char* s) {
    std::vector<std::string> out;
    std::string cur;
    for (const char* p = s;; ++p) {
      if (*p == ' ' || *p == '\0') {
        if (!cur.empty()) out.push_back(cur);
        cur.clear();
        if (*p == '\0') break;
      } else {
        cur += *p;
      }
    }
    return out;
  }
  static std::string fmt(T v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
  }
  const Command& cmd_;
  const std::vector<std::string>& args_;
  std::vector<std::string> names_;
};

// Unit vector of v (scaled first, so huge or tiny components work); false for the zero vector.
template <typename T>
bool normalizeSafe(glm::vec<3, T>& v) {
  T big = std::max(std::max(std::abs(v.x), std::abs(v.y)), std::abs(v.z));
  if (!(big > T(0))) return false;
  v /= big;
  v /= std::sqrt(glm::dot(v, v));
  return true;
}

template <typename T>
int run(const Command& cmd, const std::vector<std::string>& argv) {
  using b = Fns<T>;
  Args<T> a(cmd, argv);
  const std::string name = cmd.name;
  if (name == "fresnel-dielectric") {
    T c = a.inRange(0, T(-1), T(1));
    printValue(b::fresnelDielectric(c, a.positive(1)));
  } else if (name == "fresnel-conductor") {
    T c = a.inRange(0, T(0), T(1));
    T n = a.positive(1);
    printValue(b::fresnelConductor(c, n, a.nonNegative(2)));
  } else if (name == "beckmann" || name == "beckmann-normalized" || name == "gaussian" ||
             name == "trowbridge-reitz") {
    T c = a.inRange(0, T(-1), T(1));
    T m = a.roughness(1);
    T v = name == "beckmann"              ? b::beckmann(c, m)
          : name == "beckmann-normalized" ? b::beckmannNormalized(c, m)
          : name == "gaussian"            ? b::gaussian(c, m)
                                          : b::trowbridgeReitz(c, m);
    printValue(v);
  } else if (name == "geometry") {
    T x[4];
    for (size_t i = 0; i < 4; ++i) x[i] = a.inRange(i, T(-1), T(1));
    printValue(b::geometry(x[0], x[1], x[2], x[3]));
  } else if (name == "phong" || name == "blinn") {
    T c = a.inRange(0, T(-1), T(1));
    T e = a.nonNegative(1);
    printValue(name == "phong" ? b::phong(c, e) : b::blinnPhong(c, e));
  } else if (name == "cook-torrance") {
    T tL = a.number(0), tV = a.number(1), phi = a.number(2);
    T m = a.roughness(3);
    T n = a.positive(4);
    T k = a.size() > 5 ? a.nonNegative(5) : T(0);
    // N = z, L = (sin tL, 0, cos tL), V = (sin tV cos phi, sin tV sin phi, cos tV), the
    // directions rounded to T from their exact values (cos 90 degrees is exactly 0).
    double sL, cL, sV, cV, sP, cP;
    p3d::brdf::detail::sinCosDeg(double(tL), sL, cL);
    p3d::brdf::detail::sinCosDeg(double(tV), sV, cV);
    p3d::brdf::detail::sinCosDeg(double(phi), sP, cP);
    using V = typename Fns<T>::V;
    const V N(T(0), T(0), T(1)), L(T(sL), T(0), T(cL)), W(T(sV * cP), T(sV * sP), T(cV));
    printValue(b::cookTorrance(N, L, W, m, n, k));
  } else if (name == "half-vector") {
    glm::vec<3, T> L(a.number(0), a.number(1), a.number(2));
    glm::vec<3, T> V(a.number(3), a.number(4), a.number(5));
    if (!normalizeSafe(L))
      fail("brdf " + name + ": L = (" + a.text(0) + ", " + a.text(1) + ", " + a.text(2) +
           ") is the zero vector");
    if (!normalizeSafe(V))
      fail("brdf " + name + ": V = (" + a.text(3) + ", " + a.text(4) + ", " + a.text(5) +
           ") is the zero vector");
    typename Fns<T>::V H;
    if (!b::halfVector(L, V, H))
      fail("brdf " + name + ": L = -V (opposite directions): the half vector is undefined");
    printValue(H.x);
    printValue(H.y);
    printValue(H.z);
  } else if (name == "metal") {
    const p3d::brdf::MetalPreset* m = p3d::brdf::findMetal(a.text(0));
    if (!m) a.bad(0, "is not a known metal (Fe, Al, Au, Ag, Cu)");
    std::printf("%s %s (%s); R, G, B = 650, 550, 450 nm\n", m->symbol, m->name, m->source);
    const char* ch = "RGB";
    for (int i = 0; i < 3; ++i) std::printf("n_%c = %.9g\n", ch[i], double(T(m->n[i])));
    for (int i = 0; i < 3; ++i) std::printf("k_%c = %.9g\n", ch[i], double(T(m->k[i])));
    for (int i = 0; i < 3; ++i)
      std::printf("F0_%c = %.9g\n", ch[i],
                  double(b::fresnelConductor(T(1), T(m->n[i]), T(m->k[i]))));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool useFloat = false;
  size_t i = 0;
  for (; i < args.size() && args[i].size() > 1 && args[i][0] == '-' && args[i][1] == '-'; ++i) {
    if (args[i] == "--help") {
      printHelp();
      return 0;
    }
    if (args[i] == "--float") {
      useFloat = true;
      continue;
    }
    fail("brdf: unknown option '" + args[i] + "' (try brdf --help)");
  }
  if (i < args.size() && args[i] == "-h") {
    printHelp();
    return 0;
  }
  if (i >= args.size()) fail("brdf: no command given (try brdf --help)");
  const Command* cmd = nullptr;
  for (const Command& c : kCommands)
    if (args[i] == c.name) cmd = &c;
  if (!cmd) fail("brdf: unknown command '" + args[i] + "' (try brdf --help)");
  std::vector<std::string> rest(args.begin() + i + 1, args.end());
  return useFloat ? run<float>(*cmd, rest) : run<double>(*cmd, rest);
}
