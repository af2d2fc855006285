// sve_report.h - what build/bin/speed-vs-error writes: results.csv, one SVG plot per scene and
// model (error against time, Pareto front marked) and summary.md. See docs/speed-vs-error.md.
#pragma once
#include <string>
#include <vector>

namespace p3d::sve {

// One configuration of the sweep: a row of results.csv. Errors are in 8-bit levels, the
// larger over R, G, B of |GL - reference| per pixel (the reference before rounding).
struct Row {
  std::string scene, model, method;
  int detail = 0;
  long triangles = 0;
  double medianMs = 0, p90Ms = 0;
  double rmseInterior = 0, maxInterior = 0, rmseRim = 0, maxRim = 0;
  long coverageMismatch = 0;
  double fracGt1 = 0, fracGt2 = 0;
  std::string mode = "fixed";  // "fixed": sphereDetail(detail); "auto": sphereDetailAuto(target)
};

// The exact first line of results.csv (a contract: tests compare it).
extern const char* const kCsvHeader;

bool writeCsv(const std::string& path, const std::vector<Row>& rows, std::string& error);

// The least-squares slope of log(error) against log(detail) over rows of one scene, model
// and method with detail in [dMin, dMax] and mode "fixed": the convergence order is minus it.
// Rows whose rmse_interior is below `floor` (where 8-bit rounding dominates) are left out.
// Returns false when fewer than 3 rows remain.
bool fitOrder(const std::vector<Row>& rows, const std::string& scene, const std::string& model,
              const std::string& method, int dMin, int dMax, double floor, double& order, int& used);

// DIR/<scene>-<model>.svg: rmse_interior (log) against median_ms (log), one colour per
// method, detail labels, the Pareto front (no other configuration both faster and more
// accurate) drawn as a line, auto rows as rings.
bool writePlot(const std::string& path, const std::vector<Row>& rows, const std::string& scene,
               const std::string& model, std::string& error);

struct SummaryInfo {
  double autoTarget = 0.5;
  int frames = 0, passes = 1;
  double seconds = 0;
  std::string device;
  bool quick = false;
};
bool writeSummary(const std::string& path, const std::vector<Row>& rows, const SummaryInfo& info,
                  std::string& error);

}  // namespace p3d::sve
