// sve_report.cpp - see sve_report.h.
#include "sve_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace p3d::sve {

const char* const kCsvHeader =
    "scene,model,method,detail,triangles,median_ms,p90_ms,rmse_interior,max_interior,rmse_rim,max_rim,"
    "coverage_mismatch,frac_gt1,frac_gt2,mode";

namespace {

// A perfect 8-bit renderer rounds to the nearest level: its error is uniform in [-0.5, 0.5],
// RMSE 1/sqrt(12) = 0.289 (per channel; the max over channels is a little more).
constexpr double kRoundingRmse = 0.28867513;
// Rows below this are dominated by that rounding and are left out of the order fits.
constexpr double kFitFloor = 0.75;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

bool save(const std::string& path, const std::string& text, std::string& error) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    error = "cannot write " + path;
    return false;
  }
  return true;
}

std::vector<const Row*> select(const std::vector<Row>& rows, const std::string& scene, const std::string& model) {
  std::vector<const Row*> out;
  for (const Row& r : rows)
    if (r.scene == scene && r.model == model) out.push_back(&r);
  return out;
}

// Configurations no other beats in both time and error, fastest first.
std::vector<const Row*> paretoFront(std::vector<const Row*> rs) {
  std::sort(rs.begin(), rs.end(), [](const Row* a, const Row* b) {
    return a->medianMs != b->medianMs ? a->medianMs < b->medianMs : a->rmseInterior < b->rmseInterior;
  });
  std::vector<const Row*> front;
  double best = 1e300;
  for (const Row* r : rs)
    if (r->rmseInterior < best) front.push_back(r), best = r->rmseInterior;
  return front;
}

const char* methodColor(const std::string& m) {
  if (m == "flat") return "#d62728";
  if (m == "gouraud") return "#1f77b4";
  return "#2ca02c";
}

}  // namespace

bool writeCsv(const std::string& path, const std::vector<Row>& rows, std::string& error) {
  std::ostringstream s;
  s << kCsvHeader << "\n";
  for (const Row& r : rows) {
    s << r.scene << ',' << r.model << ',' << r.method << ',' << r.detail << ',' << r.triangles << ','
      << fmt("%.3f", r.medianMs) << ',' << fmt("%.3f", r.p90Ms) << ',' << fmt("%.4f", r.rmseInterior) << ','
      << fmt("%.3f", r.maxInterior) << ',' << fmt("%.4f", r.rmseRim) << ',' << fmt("%.3f", r.maxRim) << ','
      << r.coverageMismatch << ',' << fmt("%.6f", r.fracGt1) << ',' << fmt("%.6f", r.fracGt2) << ',' << r.mode
      << "\n";
  }
  return save(path, s.str(), error);
}

bool fitOrder(const std::vector<Row>& rows, const std::string& scene, const std::string& model,
              const std::string& method, int dMin, int dMax, double floor, double& order, int& used) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  used = 0;
  for (const Row& r : rows) {
    if (r.scene != scene || r.model != model || r.method != method || r.mode != "fixed") continue;
    if (r.detail < dMin || r.detail > dMax || !(r.rmseInterior >= floor)) continue;
    // The tessellation's part of the error: the rounding error adds in quadrature.
    const double e = std::sqrt(r.rmseInterior * r.rmseInterior - kRoundingRmse * kRoundingRmse);
    const double x = std::log(double(r.detail)), y = std::log(e);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    used++;
  }
  if (used < 3) return false;
  const double den = used * sxx - sx * sx;
  if (!(den > 0)) return false;
  order = -(used * sxy - sx * sy) / den;
  return true;
}

bool writePlot(const std::string& path, const std::vector<Row>& rows, const std::string& scene,
               const std::string& model, std::string& error) {
  const auto rs = select(rows, scene, model);
  if (rs.empty()) return save(path, "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n", error);
  const double W = 640, H = 440, L = 70, R = 130, T = 40, B = 50;
  // Log axes over the data, padded to whole decades' halves.
  double x0 = 1e300, x1 = 0, y0 = 1e300, y1 = 0;
  auto yv = [](const Row* r) { return std::max(r->rmseInterior, 0.05); };
  for (const Row* r : rs) {
    x0 = std::min(x0, std::max(r->medianMs, 0.01)), x1 = std::max(x1, std::max(r->medianMs, 0.01));
    y0 = std::min(y0, yv(r)), y1 = std::max(y1, yv(r));
  }
  const double lx0 = std::floor(std::log10(x0) * 2) / 2, lx1 = std::ceil(std::log10(x1) * 2) / 2 + 1e-9;
  const double ly0 = std::min(std::floor(std::log10(y0) * 2) / 2, -0.5), ly1 = std::ceil(std::log10(y1) * 2) / 2 + 1e-9;
  auto px = [&](double ms) { return L + (std::log10(std::max(ms, 0.01)) - lx0) / (lx1 - lx0) * (W - L - R); };
  auto py = [&](double e) { return T + (ly1 - std::log10(std::max(e, 0.05))) / (ly1 - ly0) * (H - T - B); };

  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L << "\" y=\"22\" font-size=\"14\">" << scene << " / " << model
    << ": interior RMSE against frame time (log-log)</text>\n";
  // Grid at 1, 2, 5 x 10^k.
  for (int k = int(std::floor(lx0)); k <= int(std::ceil(lx1)); k++)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k), lv = std::log10(v);
      if (lv < lx0 - 1e-9 || lv > lx1) continue;
      s << "<line x1=\"" << px(v) << "\" y1=\"" << T << "\" x2=\"" << px(v) << "\" y2=\"" << H - B
        << "\" stroke=\"#ddd\"/><text x=\"" << px(v) << "\" y=\"" << H - B + 15 << "\" text-anchor=\"middle\">"
        << fmt("%g", v) << "</text>\n";
    }
  for (int k = int(std::floor(ly0)); k <= int(std::ceil(ly1)); k++)
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, k), lv = std::log10(v);
      if (lv < ly0 - 1e-9 || lv > ly1) continue;
      s << "<line x1=\"" << L << "\" y1=\"" << py(v) << "\" x2=\"" << W - R << "\" y2=\"" << py(v)
        << "\" stroke=\"#ddd\"/><text x=\"" << L - 5 << "\" y=\"" << py(v) + 4 << "\" text-anchor=\"end\">"
        << fmt("%g", v) << "</text>\n";
    }
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\"" << H - T - B
    << "\" fill=\"none\" stroke=\"#444\"/>\n";
  s << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">median frame time (ms)</text>\n";
  s << "<text transform=\"translate(16," << (T + H - B) / 2
    << ") rotate(-90)\" text-anchor=\"middle\">RMSE inside the silhouette (8-bit levels)</text>\n";
  // One level: the summary's threshold.
  s << "<line x1=\"" << L << "\" y1=\"" << py(1) << "\" x2=\"" << W - R << "\" y2=\"" << py(1)
    << "\" stroke=\"#888\" stroke-dasharray=\"5,4\"/><text x=\"" << W - R - 4 << "\" y=\"" << py(1) - 4
    << "\" text-anchor=\"end\" fill=\"#666\">1 level</text>\n";
  // A line through the points, as separate segments (some SVG renderers, ImageMagick's among
  // them, close an open <polyline> or <path>).
  auto segments = [&](const std::vector<const Row*>& pts, const std::string& style) {
    std::ostringstream d;
    for (size_t i = 1; i < pts.size(); i++)
      d << "<line x1=\"" << px(pts[i - 1]->medianMs) << "\" y1=\"" << py(yv(pts[i - 1])) << "\" x2=\""
        << px(pts[i]->medianMs) << "\" y2=\"" << py(yv(pts[i])) << "\" " << style << "/>\n";
    return d.str();
  };
  // The Pareto front, then the points, each method a line through its details.
  const auto front = paretoFront(rs);
  s << segments(front, "stroke=\"#999\" stroke-width=\"3\"");
  for (const char* m : {"flat", "gouraud", "phong"}) {
    std::vector<const Row*> line;
    for (const Row* r : rs)
      if (r->method == m && r->mode == "fixed") line.push_back(r);
    std::sort(line.begin(), line.end(), [](const Row* a, const Row* b) { return a->detail < b->detail; });
    s << segments(line, std::string("stroke=\"") + methodColor(m) + "\" stroke-width=\"1\"");
  }
  for (const Row* r : rs) {
    const bool onFront = std::find(front.begin(), front.end(), r) != front.end();
    const double x = px(r->medianMs), y = py(yv(r));
    if (r->mode == "auto")
      s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"7\" fill=\"none\" stroke=\"" << methodColor(r->method)
        << "\" stroke-width=\"2\"/>\n";
    s << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << (onFront ? 4 : 2.5) << "\" fill=\""
      << methodColor(r->method) << "\"" << (onFront ? " stroke=\"#000\"" : "") << "/>\n";
    if (r->mode == "fixed")
      s << "<text x=\"" << x + 4 << "\" y=\"" << y - 4 << "\" font-size=\"8\" fill=\"#555\">" << r->detail << "</text>\n";
  }
  // Legend.
  double ly = T + 10;
  for (const char* m : {"flat", "gouraud", "phong"}) {
    s << "<circle cx=\"" << W - R + 18 << "\" cy=\"" << ly << "\" r=\"4\" fill=\"" << methodColor(m)
      << "\"/><text x=\"" << W - R + 28 << "\" y=\"" << ly + 4 << "\">" << m << " shading</text>\n";
    ly += 18;
  }
  s << "<circle cx=\"" << W - R + 18 << "\" cy=\"" << ly << "\" r=\"7\" fill=\"none\" stroke=\"#444\" stroke-width=\"2\"/>"
    << "<text x=\"" << W - R + 28 << "\" y=\"" << ly + 4 << "\">sphereDetailAuto</text>\n";
  ly += 18;
  s << "<line x1=\"" << W - R + 10 << "\" y1=\"" << ly << "\" x2=\"" << W - R + 26 << "\" y2=\"" << ly
    << "\" stroke=\"#999\" stroke-width=\"3\"/><text x=\"" << W - R + 28 << "\" y=\""
    << ly + 4 << "\">Pareto front</text>\n";
  s << "<text x=\"" << W - R + 10 << "\" y=\"" << ly + 22 << "\" font-size=\"9\" fill=\"#555\">labels: detail</text>\n";
  s << "</svg>\n";
  return save(path, s.str(), error);
}

bool writeSummary(const std::string& path, const std::vector<Row>& rows, const SummaryInfo& info, std::string& error) {
  std::vector<std::string> scenes, models;
  for (const Row& r : rows) {
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
    if (std::find(models.begin(), models.end(), r.model) == models.end()) models.push_back(r.model);
  }
  int topDetail = 0;
  for (const Row& r : rows) topDetail = std::max(topDetail, r.mode == "fixed" ? r.detail : 0);

  std::ostringstream s;
  s << "# Speed against error\n\n";
  s << "Generated by `build/bin/speed-vs-error`" << (info.quick ? " --quick" : "") << " ("
    << rows.size() << " configurations in " << fmt("%.0f", info.seconds) << " s; " << info.passes
    << " pass(es) over the sweep, each " << info.frames
    << " timed frame(s) after one warm-up per configuration, median of the passes' medians; " << info.device << ", 400x300, "
    << "single-sampled). Errors: 8-bit levels, the larger over R, G, B of |GL - reference|, "
    << "against the ray-cast true sphere before rounding (a perfect 8-bit picture has RMSE 0.29). "
    << "How to read this: docs/speed-vs-error.md.\n\n";

  s << "## Agreement with the reference at detail " << topDetail << ", Phong shading\n\n"
    << "| scene | model | RMSE interior | max interior | frac > 1 level |\n|---|---|---|---|---|\n";
  for (const auto& sc : scenes)
    for (const auto& m : models)
      for (const Row& r : rows)
        if (r.scene == sc && r.model == m && r.method == "phong" && r.mode == "fixed" && r.detail == topDetail)
          s << "| " << sc << " | " << m << " | " << fmt("%.3f", r.rmseInterior) << " | " << fmt("%.2f", r.maxInterior)
            << " | " << fmt("%.5f", r.fracGt1) << " |\n";

  s << "\n## Cheapest configuration under 1 level RMSE (inside the silhouette)\n\n"
    << "The fastest fixed detail whose interior RMSE is under 1 level, per scene and model "
    << "(ambient and emissive have no highlight: there every model draws the same picture).\n\n"
    << "| scene | model | method | detail | triangles | median ms | RMSE interior | max interior |\n"
    << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& sc : scenes)
    for (const auto& m : models) {
      const Row* best = nullptr;
      for (const Row& r : rows)
        if (r.scene == sc && r.model == m && r.mode == "fixed" && r.rmseInterior < 1 &&
            (!best || r.medianMs < best->medianMs))
          best = &r;
      if (!best) {
        s << "| " << sc << " | " << m << " | none under 1 level | | | | | |\n";
        continue;
      }
      s << "| " << sc << " | " << m << " | " << best->method << " | " << best->detail << " | " << best->triangles
        << " | " << fmt("%.2f", best->medianMs) << " | " << fmt("%.3f", best->rmseInterior) << " | "
        << fmt("%.2f", best->maxInterior) << " |\n";
    }

  s << "\n## Convergence order (interior RMSE ~ detail^-order)\n\n"
    << "Least-squares slope of log error against log detail over details 8..128 (200 and 256 "
    << "are left out: Processing's 0.5-degree sine table quantises their angles), using only "
    << "rows with RMSE >= " << fmt("%.2f", kFitFloor) << " and with the rounding error (0.29) "
    << "taken out in quadrature. Theory: flat shading 1 (the normal is off by half a facet), "
    << "Phong shading 2 (only the chord's parallax), Gouraud 2 once the highlight is resolved.\n\n"
    << "| scene | model | flat | gouraud | phong |\n|---|---|---|---|---|\n";
  for (const auto& sc : scenes)
    for (const auto& m : models) {
      s << "| " << sc << " | " << m;
      for (const char* me : {"flat", "gouraud", "phong"}) {
        double order = 0;
        int used = 0;
        if (fitOrder(rows, sc, m, me, 8, 128, kFitFloor, order, used))
          s << " | " << fmt("%.2f", order) << " (" << used << " pts)";
        else
          s << " | n/a (" << used << " pts)";
      }
      s << " |\n";
    }

  s << "\n## sphereDetailAuto(" << fmt("%g", info.autoTarget) << ")\n\n"
    << "The detail the runtime chose for the sphere's size on screen and the shading method, "
    << "and what it measured. Target: interior RMSE <= " << fmt("%g", info.autoTarget) << " level.\n\n"
    << "| scene | model | method | chosen detail | median ms | RMSE interior | under target |\n"
    << "|---|---|---|---|---|---|---|\n";
  int total = 0, under = 0;
  for (const Row& r : rows) {
    if (r.mode != "auto") continue;
    const bool ok = r.rmseInterior <= info.autoTarget;
    total++, under += ok;
    s << "| " << r.scene << " | " << r.model << " | " << r.method << " | " << r.detail << " | "
      << fmt("%.2f", r.medianMs) << " | " << fmt("%.3f", r.rmseInterior) << " | "
      << (ok ? "yes" : r.detail >= 256 ? "**no** (capped at 256, warned)" : "**no**") << " |\n";
  }
  s << "\n" << under << " of " << total << " automatic choices are under the target.\n";
  return save(path, s.str(), error);
}

}  // namespace p3d::sve
