// test_sweep.cpp - build/bin/speed-vs-error --quick, run once: the CSV contract, agreement
// with GL where both are exact (Phong shading at detail 256, inside the silhouette), the
// convergence orders, sphereDetailAuto()'s measured error, and the command-line contract.
// The orders are fitted here, independently of the tool's own summary code.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kTool = P3D_SPEED_VS_ERROR;
const char* const kHeader =
    "scene,model,method,detail,triangles,median_ms,p90_ms,rmse_interior,max_interior,rmse_rim,max_rim,"
    "coverage_mismatch,frac_gt1,frac_gt2,mode";

using Row = std::map<std::string, std::string>;

int run(const std::string& args, std::string* output = nullptr) {
  const fs::path log = fs::temp_directory_path() / ("sve-test-" + std::to_string(::getpid()) + ".log");
  const int rc = std::system(("'" + kTool + "' " + args + " > '" + log.string() + "' 2>&1").c_str());
  if (output) {
    std::ifstream in(log);
    *output = std::string(std::istreambuf_iterator<char>(in), {});
  }
  fs::remove(log);
  return rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

struct Sweep : ::testing::Test {
  static inline fs::path dir;
  static inline std::string header, log;
  static inline std::vector<Row> rows;
  static inline int status = -1;

  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "sve-sweep-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) return;
    dir = tmpl;
    status = run("--quick --out '" + dir.string() + "'", &log);
    std::ifstream in(dir / "results.csv");
    std::getline(in, header);
    std::vector<std::string> names;
    std::stringstream hs(header);
    for (std::string f; std::getline(hs, f, ',');) names.push_back(f);
    for (std::string line; std::getline(in, line);) {
      std::stringstream ls(line);
      Row r;
      size_t i = 0;
      for (std::string f; std::getline(ls, f, ',') && i < names.size(); i++) r[names[i]] = f;
      rows.push_back(r);
    }
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
  static double num(const Row& r, const std::string& k) { return std::stod(r.at(k)); }
  static const Row* find(const std::string& scene, const std::string& model, const std::string& method, int detail) {
    for (const Row& r : rows)
      if (r.at("scene") == scene && r.at("model") == model && r.at("method") == method && r.at("mode") == "fixed" &&
          std::stoi(r.at("detail")) == detail)
        return &r;
    return nullptr;
  }
  // -slope of log(sqrt(rmse^2 - 1/12)) against log(detail), details 8..96, rmse >= 0.75.
  static double order(const std::string& scene, const std::string& model, const std::string& method) {
    std::vector<double> xs, ys;
    for (const Row& r : rows) {
      if (r.at("scene") != scene || r.at("model") != model || r.at("method") != method || r.at("mode") != "fixed") continue;
      const double d = num(r, "detail"), e = num(r, "rmse_interior");
      if (d < 8 || d > 96 || e < 0.75) continue;
      xs.push_back(std::log(d));
      ys.push_back(std::log(std::sqrt(e * e - 1.0 / 12)));
    }
    if (xs.size() < 3) return NAN;
    double mx = 0, my = 0;
    for (size_t i = 0; i < xs.size(); i++) mx += xs[i] / xs.size(), my += ys[i] / xs.size();
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < xs.size(); i++) sxy += (xs[i] - mx) * (ys[i] - my), sxx += (xs[i] - mx) * (xs[i] - mx);
    return -sxy / sxx;
  }
};

const std::vector<std::string> kScenes = {"ambient", "specular", "shininess", "emissive"};
const std::vector<std::string> kModels = {"processing", "phong", "blinn", "cook-torrance"};
const std::vector<std::string> kMethods = {"flat", "gouraud", "phong"};

TEST_F(Sweep, RunsAndWritesEveryFile) {
  ASSERT_EQ(status, 0) << log;
  EXPECT_NE(log.find("[16/16] emissive / cook-torrance"), std::string::npos) << "progress per scene and model: " << log;
  EXPECT_NE(log.find("ETA"), std::string::npos);
  for (const auto& s : kScenes)
    for (const auto& m : kModels) {
      std::ifstream svg(dir / (s + "-" + m + ".svg"));
      std::string text((std::istreambuf_iterator<char>(svg)), {});
      EXPECT_NE(text.find("<svg"), std::string::npos) << s << "-" << m << ".svg";
      EXPECT_NE(text.find("Pareto front"), std::string::npos);
    }
  std::ifstream md(dir / "summary.md");
  std::string text((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(text.find("## Cheapest configuration under 1 level RMSE"), std::string::npos);
  EXPECT_NE(text.find("## Convergence order"), std::string::npos);
  EXPECT_NE(text.find("## sphereDetailAuto(0.5)"), std::string::npos);
}

TEST_F(Sweep, HeaderAndNamesAreExact) {
  EXPECT_EQ(header, kHeader);
  // Every scene x model x method: 10 fixed details (--quick) and one automatic.
  ASSERT_EQ(rows.size(), 4u * 4 * 3 * 11);
  std::set<std::string> seen;
  for (const Row& r : rows) seen.insert(r.at("scene") + "/" + r.at("model") + "/" + r.at("method") + "/" + r.at("mode"));
  for (const auto& s : kScenes)
    for (const auto& m : kModels)
      for (const auto& me : kMethods) {
        EXPECT_TRUE(seen.count(s + "/" + m + "/" + me + "/fixed")) << s << " " << m << " " << me;
        EXPECT_TRUE(seen.count(s + "/" + m + "/" + me + "/auto")) << s << " " << m << " " << me;
      }
  for (const Row& r : rows) {
    EXPECT_GT(num(r, "triangles"), 0);
    EXPECT_GT(num(r, "median_ms"), 0);
    EXPECT_GE(num(r, "p90_ms"), num(r, "median_ms"));
    EXPECT_TRUE(std::isfinite(num(r, "rmse_interior")));
    EXPECT_GE(num(r, "frac_gt1"), num(r, "frac_gt2"));
  }
}

TEST_F(Sweep, TrianglesFollowTheMesh) {
  // The triangles submitted: Processing's sphere has 2 d (d - 1) real ones and one zero-area
  // seam triangle per inner ring (d - 2); the flat-shading copy drops the zero-area ones.
  for (int d : {6, 64, 256}) {
    const Row* r = find("shininess", "processing", "phong", d);
    ASSERT_TRUE(r);
    EXPECT_EQ(num(*r, "triangles"), 2 * d * (d - 1) + (d - 2)) << d;
    r = find("shininess", "processing", "flat", d);
    ASSERT_TRUE(r);
    EXPECT_EQ(num(*r, "triangles"), 2 * d * (d - 1)) << d;
    r = find("specular", "processing", "gouraud", d);  // two spheres
    ASSERT_TRUE(r);
    EXPECT_EQ(num(*r, "triangles"), 2 * (2 * d * (d - 1) + (d - 2))) << d;
  }
}

TEST_F(Sweep, AgreesWithGLUnderPhongShadingAtDetail256) {
  // Measured on llvmpipe: interior RMSE 0.23..0.32 (rounding alone is 0.29), max 0.77 levels,
  // 2..8 pixels of coverage mismatch. Tolerance: RMSE 0.35, max 1 level, 20 pixels.
  for (const auto& s : kScenes)
    for (const auto& m : kModels) {
      const Row* r = find(s, m, "phong", 256);
      ASSERT_TRUE(r) << s << " " << m;
      EXPECT_LE(num(*r, "rmse_interior"), 0.35) << s << " " << m;
      EXPECT_LE(num(*r, "max_interior"), 1.0) << s << " " << m;
      EXPECT_EQ(num(*r, "frac_gt1"), 0) << s << " " << m;
      EXPECT_LE(num(*r, "coverage_mismatch"), 20) << s << " " << m;
    }
}

TEST_F(Sweep, CoarseMeshesAreFarOff) {
  // The metric can fail: detail 6 is tens of levels off under every method.
  for (const auto& me : kMethods) {
    const Row* r = find("emissive", "processing", me, 6);
    ASSERT_TRUE(r);
    EXPECT_GT(num(*r, "rmse_interior"), 10) << me;
    EXPECT_GT(num(*r, "coverage_mismatch"), 1000) << me;
  }
}

TEST_F(Sweep, ConvergenceOrders) {
  // Flat shading ~ 1/d (measured 0.95..0.98), Phong shading ~ 1/d^2 (1.73..1.96), Gouraud ~
  // 1/d^2 without a sharp highlight (1.83..1.88). The tight highlight of shininess (250) and
  // the N.L mask's step of blinn/phong at shininess 1 are not asymptotic by 96: not asserted.
  for (const auto& s : {"ambient", "emissive"})
    for (const auto& m : kModels) {
      EXPECT_NEAR(order(s, m, "flat"), 1.0, 0.15) << s << " " << m;
      EXPECT_NEAR(order(s, m, "gouraud"), 2.0, 0.3) << s << " " << m;
      EXPECT_NEAR(order(s, m, "phong"), 2.0, 0.3) << s << " " << m;
    }
  for (const auto& m : {"processing", "cook-torrance"}) {
    EXPECT_NEAR(order("specular", m, "flat"), 1.0, 0.15) << m;
    EXPECT_NEAR(order("specular", m, "phong"), 2.0, 0.3) << m;
  }
  for (const auto& m : kModels) EXPECT_NEAR(order("shininess", m, "phong"), 2.0, 0.3) << m;
}

TEST_F(Sweep, AutoDetailMeetsItsTargetWhereItIsNotCapped) {
  // Target 0.5 level. Known misses (summary.md says them): flat shading (needs > 256: capped,
  // warned), Gouraud under shininess 250 (capped), and blinn in specular (the N.L mask's step).
  int checked = 0;
  for (const Row& r : rows) {
    if (r.at("mode") != "auto" || r.at("method") == "flat") continue;
    if (std::stoi(r.at("detail")) >= 256) continue;
    if (r.at("scene") == "specular" && r.at("model") == "blinn") continue;
    EXPECT_LE(num(r, "rmse_interior"), 0.5) << r.at("scene") << " " << r.at("model") << " " << r.at("method")
                                            << " detail " << r.at("detail");
    checked++;
  }
  EXPECT_GE(checked, 25);
}

TEST(SpeedVsErrorCli, HelpAndBadUsage) {
  std::string out;
  EXPECT_EQ(run("--help", &out), 0);
  EXPECT_NE(out.find("usage: speed-vs-error --out DIR"), std::string::npos) << out;
  EXPECT_EQ(run("", &out), 2);
  EXPECT_NE(out.find("--out DIR is required"), std::string::npos) << out;
  EXPECT_EQ(run("--bogus --out /tmp/x", &out), 2);
  EXPECT_NE(out.find("unknown option '--bogus'"), std::string::npos) << out;
  EXPECT_EQ(run("--out", &out), 2);
  EXPECT_EQ(run("--out /tmp/x --frames 0", &out), 2);
  EXPECT_NE(out.find("--frames must be 1..1000, got '0'"), std::string::npos) << out;
  EXPECT_EQ(run("--out /tmp/x --frames 3x", &out), 2);
}

TEST(SpeedVsErrorCli, UnwritableDirectoryIsARuntimeFailure) {
  const fs::path file = fs::temp_directory_path() / ("sve-file-" + std::to_string(::getpid()));
  std::ofstream(file) << "x";
  std::string out;
  EXPECT_EQ(run("--quick --out '" + (file / "sub").string() + "'", &out), 1);
  EXPECT_NE(out.find("cannot write to"), std::string::npos) << out;
  fs::remove(file);
}

}  // namespace
