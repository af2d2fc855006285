// The `brdf` calculator (runtime/tools/brdf.cpp): output text, 9 significant digits, exit
// codes, and a one-line message naming the command and the bad argument for bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shading/brdf.h"
#include "shading/lighting.h"
#include "shading/metals.h"

#ifndef P3D_BIN_DIR
#error "P3D_BIN_DIR must name the directory of the brdf executable"
#endif

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

// Runs `brdf ARGS` (ARGS are passed through the shell as written), capturing both streams.
Result runBrdf(const std::string& args) {
  // One file per process and call: ctest -j runs the CLI tests in parallel processes.
  static int calls = 0;
  const std::string errFile = ::testing::TempDir() + "brdf_cli_stderr_" + std::to_string(getpid()) +
                              "_" + std::to_string(calls++) + ".txt";
  std::string cmd = std::string("'") + P3D_BIN_DIR + "/brdf' " + args + " 2>'" + errFile + "'";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, got);
  int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream e(errFile);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  std::remove(errFile.c_str());
  return r;
}

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

// Significant digits of a number printed by %g ("0.0103148311" -> 9, "1e-05" -> 1).
int significantDigits(const std::string& s) {
  std::string mant = s.substr(0, s.find_first_of("eE"));
  int n = 0;
  bool leading = true;
  for (char ch : mant) {
    if (!std::isdigit(static_cast<unsigned char>(ch))) continue;
    if (leading && ch == '0') continue;
    leading = false;
    ++n;
  }
  return n;
}

std::string fmt9(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

TEST(BrdfCli, ValuesAndNineDigits) {
  struct Case {
    const char* args;
    const char* out;
  };
  const Case cases[] = {
      {"fresnel-dielectric 1 1.5", "0.04\n"},
      {"fresnel-dielectric 0.7071067811865476 1.5", "0.050239911\n"},
      {"fresnel-dielectric 0 1.5", "1\n"},
      {"fresnel-dielectric -0.8 1.5", "0.1141411\n"},
      {"fresnel-conductor 1 1 6", "0.9\n"},
      {"beckmann-normalized 0.9 0.5", "0.759370812\n"},
      {"beckmann-normalized 1 0.2", "7.95774715\n"},
      {"geometry 1 1 1 1", "1\n"},
      {"phong -0.5 10", "0\n"},
      {"blinn 1 0", "1\n"},
      {"cook-torrance 45 0 0 0.3 1.5", "0.0103148311\n"},
      {"cook-torrance 45 0 0 0.3 1.5 0", "0.0103148311\n"},
      {"cook-torrance 90 0 0 0.3 1.5", "0\n"},
      {"half-vector 1 0 0 0 1 0", "0.707106781\n0.707106781\n0\n"},
      {"half-vector 2 0 0 0 0 5", "0.707106781\n0\n0.707106781\n"},  // L, V normalised first
      {"half-vector 0.6 0 0.8 -0.6 0 0.8", "0\n0\n1\n"},
  };
  for (const Case& c : cases) {
    Result r = runBrdf(c.args);
    EXPECT_EQ(r.status, 0) << c.args << "\n" << r.err;
    EXPECT_EQ(r.out, c.out) << c.args;
    EXPECT_EQ(r.err, "") << c.args;
  }
  // The chapter's D is pi/4 times the normalised one; 9 significant digits, as printf %.9g.
  Result r = runBrdf("beckmann 0.9 0.5");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.out, fmt9(p3d::brdf::beckmann(0.9, 0.5)) + "\n");
  EXPECT_EQ(significantDigits(lines(r.out)[0]), 9) << r.out;
  for (const char* a :
       {"cook-torrance 45 0 0 0.3 1.5", "beckmann-normalized 0.9 0.5", "gaussian 0.5 1",
        "trowbridge-reitz 0.3 0.4", "geometry 0.9 0.1 0.7 0.7", "phong 0.99 50"}) {
    r = runBrdf(a);
    ASSERT_EQ(r.status, 0) << a;
    EXPECT_EQ(significantDigits(lines(r.out)[0]), 9) << a << " -> " << r.out;
  }
  EXPECT_EQ(runBrdf("gaussian 0.5 1").out, fmt9(p3d::brdf::gaussian(0.5, 1.0)) + "\n");
  EXPECT_EQ(runBrdf("trowbridge-reitz 0.5 0.5").out, fmt9(16.0 / 169) + "\n");
}

TEST(BrdfCli, FloatMode) {
  // Spec 4: float(0.999999)^1e6 = 0.363026489 (input quantisation), double 0.367879257.
  Result d = runBrdf("phong 0.999999 1e6"), f = runBrdf("--float phong 0.999999 1e6");
  EXPECT_EQ(d.out, "0.367879257\n");
  EXPECT_EQ(f.status, 0);
  EXPECT_EQ(f.out, fmt9(double(p3d::brdf::phong(0.999999f, 1e6f))) + "\n");
  EXPECT_EQ(f.out.substr(0, 7), "0.36302");
  // --float evaluates the renderers' float source (shading/lighting.h), not brdf.h in float.
  const float s45 = float(std::sqrt(0.5));
  EXPECT_EQ(runBrdf("--float cook-torrance 45 0 0 0.3 1.5").out,
            fmt9(double(p3d::shading::cookTorrance({0, 0, 1}, {s45, 0, s45}, {0, 0, 1}, 0.3f, 1.5f, 0.f))) + "\n");
  EXPECT_EQ(runBrdf("--float fresnel-conductor 0.5 0.350409 2.71406").out,
            fmt9(double(p3d::shading::fresnelConductor(0.5f, 0.350409f, 2.71406f))) + "\n");
  // A value that does not fit a float is bad input in float mode only.
  EXPECT_EQ(runBrdf("cook-torrance 45 0 0 0.3 1e300").status, 0);
  Result big = runBrdf("--float cook-torrance 45 0 0 0.3 1e300");
  EXPECT_EQ(big.status, 2);
  EXPECT_NE(big.err.find("N = '1e300'"), std::string::npos) << big.err;
}

TEST(BrdfCli, Metal) {
  for (const char* key : {"Au", "au", "GOLD", "gold"}) {
    Result r = runBrdf(std::string("metal ") + key);
    EXPECT_EQ(r.status, 0) << key;
    std::vector<std::string> l = lines(r.out);
    ASSERT_EQ(l.size(), 10u) << r.out;
    EXPECT_NE(l[0].find("Au"), std::string::npos);
    EXPECT_NE(l[0].find("pbrt-v4"), std::string::npos);
    EXPECT_EQ(l[1], "n_R = 0.16779");
    EXPECT_EQ(l[5], "k_G = 2.71406");
    EXPECT_EQ(l[8], "F0_G = " + fmt9(p3d::brdf::fresnelConductor(1.0, 0.350409, 2.71406)));
    EXPECT_EQ(l[8].substr(0, 14), "F0_G = 0.84747");
  }
  Result fe = runBrdf("metal iron");
  EXPECT_EQ(fe.status, 0);
  EXPECT_NE(fe.out.find("Johnson & Christy 1974"), std::string::npos);
  EXPECT_NE(fe.out.find("F0_R = 0.53122"), std::string::npos) << fe.out;
  for (const char* s : {"Fe", "Al", "Au", "Ag", "Cu", "copper", "SILVER", "aluminum"})
    EXPECT_EQ(runBrdf(std::string("metal ") + s).status, 0) << s;
}

TEST(BrdfCli, Help) {
  Result r = runBrdf("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* c : {"fresnel-dielectric COS N", "fresnel-conductor COS N K", "beckmann COS M",
                        "beckmann-normalized COS M", "gaussian COS M", "trowbridge-reitz COS M",
                        "geometry NdotH NdotV NdotL VdotH", "phong RdotV EXP", "blinn NdotH EXP",
                        "cook-torrance THETA_L THETA_V PHI M N [K]",
                        "half-vector Lx Ly Lz Vx Vy Vz", "metal SYMBOL", "--float"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

TEST(BrdfCli, BadInputExitsTwoWithOneLine) {
  // args, the text the message must contain (the command and the offending argument).
  struct Case {
    const char* args;
    std::vector<const char*> says;
  };
  const Case cases[] = {
      {"", {"no command"}},
      {"frensel 1 1.5", {"unknown command", "frensel"}},
      {"--double phong 1 1", {"unknown option", "--double"}},
      {"fresnel-dielectric 1", {"fresnel-dielectric", "expected 2"}},
      {"fresnel-dielectric 1 1.5 3", {"fresnel-dielectric", "got 3"}},
      {"fresnel-dielectric abc 1.5", {"fresnel-dielectric", "COS", "abc", "not a number"}},
      {"fresnel-dielectric 0.5 1.5x", {"fresnel-dielectric", "N", "1.5x"}},
      {"fresnel-dielectric nan 1.5", {"fresnel-dielectric", "COS", "nan", "NaN"}},
      {"fresnel-dielectric 0.5 inf", {"fresnel-dielectric", "N", "inf"}},
      {"fresnel-dielectric 1.5 1.5", {"fresnel-dielectric", "COS", "1.5", "domain"}},
      {"fresnel-dielectric -1.0001 1.5", {"fresnel-dielectric", "COS", "-1.0001"}},
      {"fresnel-dielectric 0.5 0", {"fresnel-dielectric", "N", "'0'", "> 0"}},
      {"fresnel-dielectric 0.5 -1.5", {"fresnel-dielectric", "N", "-1.5"}},
      {"fresnel-conductor -0.5 0.2 3", {"fresnel-conductor", "COS", "-0.5"}},
      {"fresnel-conductor 0.5 0.2 -3", {"fresnel-conductor", "K", "-3"}},
      {"beckmann 0.5 0", {"beckmann", "M", "'0'"}},
      {"beckmann 0.5 -0.3", {"beckmann", "M", "-0.3"}},
      {"beckmann 2 0.3", {"beckmann", "COS", "'2'"}},
      {"beckmann-normalized 0.5 NaN", {"beckmann-normalized", "M", "NaN"}},
      {"gaussian 0.5 0", {"gaussian", "M"}},
      {"trowbridge-reitz 0.5 -1", {"trowbridge-reitz", "M"}},
      {"geometry 1 1 1", {"geometry", "expected 4"}},
      {"geometry 1 1 1 1.5", {"geometry", "VdotH", "1.5"}},
      {"phong 0.5 -1", {"phong", "EXP", "-1"}},
      {"blinn x 10", {"blinn", "NdotH", "'x'"}},
      {"cook-torrance 45 0 0 0.3", {"cook-torrance", "expected 5 or 6"}},
      {"cook-torrance 45 0 0 0 1.5", {"cook-torrance", "M", "'0'"}},
      {"cook-torrance 45 0 0 0.3 0", {"cook-torrance", "N", "'0'"}},
      {"cook-torrance 45 0 0 0.3 1.5 -1", {"cook-torrance", "K", "-1"}},
      {"cook-torrance nan 0 0 0.3 1.5", {"cook-torrance", "THETA_L", "nan"}},
      {"half-vector 1 0 0 -1 0 0", {"half-vector", "L = -V"}},
      {"half-vector 3 0 0 -2 0 0", {"half-vector", "L = -V"}},  // opposite after normalising
      {"half-vector 0 0 0 0 0 1", {"half-vector", "L", "zero"}},
      {"half-vector 1 0 0 0 0 0", {"half-vector", "V", "zero"}},
      {"half-vector 1 0 0 0 0", {"half-vector", "expected 6"}},
      {"metal Xx", {"metal", "SYMBOL", "Xx"}},
      {"metal", {"metal", "expected 1"}},
  };
  for (const Case& c : cases) {
    Result r = runBrdf(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    std::vector<std::string> l = lines(r.err);
    ASSERT_EQ(l.size(), 1u) << c.args << " ->\n" << r.err;
    EXPECT_EQ(l[0].rfind("brdf", 0), 0u) << l[0];
    for (const char* s : c.says)
      EXPECT_NE(l[0].find(s), std::string::npos) << c.args << " -> " << l[0];
  }
  // A clamped roughness is not an error: the value, and a note on stderr.
  Result r = runBrdf("beckmann 1 1e-5");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "250000\n");
  EXPECT_NE(r.err.find("clamped"), std::string::npos);
}

}  // namespace
