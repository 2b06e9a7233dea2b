// dsdsa-equilibria --periodic --chart: the Floquet chart table (issue 17, beyond the thesis).
#include <algorithm>
#include <chrono>
#include <ostream>

#include "analysis/chart.hpp"
#include "analysis/periodic_chart.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "model/units.hpp"
#include "run/equilibria_metadata.hpp"
#include "run/periodic_table.hpp"

namespace dsdsa::run {
namespace an = analysis;

namespace {

constexpr const char* kEccentricity = "orbit.eccentricity";

std::vector<std::string> chartCells(double va, double vb, const an::PeriodicChartPoint& p) {
  std::vector<std::string> c = {numberCell(va), numberCell(vb), p.valid ? "1" : "0"};
  if (!p.valid) {
    c.resize(12);
    c[3] = "0";
    return c;
  }
  c.push_back(p.found ? "1" : "0");
  if (!p.found) {
    c.resize(12);
    return c;
  }
  const an::PeriodicSolution& s = p.solution;
  const bool conv = p.converged;
  const bool has = s.q0.size() >= 3;
  c.push_back(conv ? "1" : "0");
  c.push_back(numberCell(s.eccentricity));
  c.push_back(conv ? numberCell(s.floquet.max_abs_multiplier) : "");
  c.push_back(conv ? (p.verdict == an::FloquetVerdict::Stable ? "1" : "0") : "");
  c.push_back(conv ? numberCell(s.floquet.multiplier_product) : "");
  c.push_back(conv ? numberCell(s.closure) : "");
  c.push_back(conv && has ? numberCell(s.q0[2] / model::kDeg) : "");
  c.push_back(conv && has ? numberCell(s.qd0[2]) : "");
  return c;
}

/// Every grid point's result, KEY1 (a) outer: one continuation per value of the other key
/// when a key is the eccentricity, else one per grid point to the file's e.
std::vector<an::PeriodicChartPoint> gridPoints(const EquilibriaRun& r,
                                               const io::SpacecraftDocument& doc,
                                               const an::ChartAxis& a, const an::ChartAxis& b,
                                               double file_e, const an::PeriodicOptions& opt) {
  const std::vector<double> va = a.values(), vb = b.values();
  const size_t na = va.size(), nb = vb.size();
  std::vector<an::PeriodicChartPoint> out(na * nb);
  const bool ea = a.key == kEccentricity, eb = b.key == kEccentricity;
  if (ea || eb) {
    const an::ChartAxis& e = ea ? a : b;
    const an::ChartAxis& k = ea ? b : a;
    if (e.to < e.from)
      throw InputError("--periodic --chart: orbit.eccentricity must ascend (FROM <= TO), got " +
                       io::formatNumber(e.from) + ":" + io::formatNumber(e.to));
    auto problem = [&](double v) {
      std::vector<std::string> sets = r.sets;
      sets.push_back(tomlOverride(k.key, v));
      return chartProblem(doc, sets, r.at_minute, nullptr);
    };
    const std::vector<an::PeriodicChartPoint> pts = an::periodicChart(e, k, problem, opt, r.jobs);
    const size_t nk = k.values().size();
    for (size_t i = 0; i < na; ++i)
      for (size_t j = 0; j < nb; ++j) out[i * nb + j] = ea ? pts[i * nk + j] : pts[j * nk + i];
    return out;
  }
  auto problem = [&](int i) {
    std::vector<std::string> sets = r.sets;
    sets.push_back(tomlOverride(a.key, va[static_cast<size_t>(i) / nb]));
    sets.push_back(tomlOverride(b.key, vb[static_cast<size_t>(i) % nb]));
    return chartProblem(doc, sets, r.at_minute, nullptr);
  };
  const auto cont =
      an::periodicContinuations(static_cast<int>(na * nb), problem, {file_e}, opt, r.jobs);
  for (size_t i = 0; i < out.size(); ++i) out[i] = cont[i][0];
  return out;
}

/// The work of every continuation: with an eccentricity key, a continuation's last point
/// (the highest e) holds its whole work; otherwise each point is a continuation.
an::PeriodicWork chartWork(const an::ChartAxis& a, const an::ChartAxis& b,
                           const std::vector<an::PeriodicChartPoint>& pts) {
  an::PeriodicWork w;
  const size_t na = a.values().size(), nb = b.values().size();
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nb; ++j) {
      const bool last =
          a.key == kEccentricity ? i + 1 == na : b.key != kEccentricity || j + 1 == nb;
      if (last) w += pts[i * nb + j].solution.work;
    }
  return w;
}

}  // namespace

void writePeriodicChart(const EquilibriaRun& r, std::ostream& out) {
  checkEquilibriaRun(r);
  const auto [a, b] = parseChartAxes(r.chart);
  const io::SpacecraftDocument doc(io::readSpacecraftText(r.file), r.file);
  io::SpacecraftFile f;
  chartProblem(doc, r.sets, r.at_minute, &f);  // the nominal file must load as given
  const an::PeriodicOptions opt;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<an::PeriodicChartPoint> pts =
      gridPoints(r, doc, a, b, f.description.orbit.eccentricity, opt);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool by_e = a.key == kEccentricity || b.key == kEccentricity;
  const int continuations =
      by_e ? (a.key == kEccentricity ? b.count : a.count) : static_cast<int>(pts.size());

  std::vector<std::string> meta = equilibriaMetadata(r, f);
  meta.push_back(
      "periodic chart: the file's nominal equilibrium (initial state refined, circular orbit) "
      "continued in e, " +
      std::string(by_e ? "one continuation per value of the other key through the chart's "
                         "eccentricities"
                       : "from e = 0 to the file's e at each grid point") +
      ", " + std::to_string(pts.size()) + " points");
  for (const std::string& line : periodicNotes(opt)) meta.push_back(line);
  meta.push_back(periodicWorkLine(chartWork(a, b, pts), continuations));
  int invalid = 0;
  for (const an::PeriodicChartPoint& p : pts)
    if (!p.valid && invalid++ == 0)
      meta.push_back("first rejected grid point: " + io::escapeText(p.invalid_reason));
  meta.push_back(
      "valid: 0 when the file with these values is rejected (" + std::to_string(invalid) +
      " points); found: 0 when no circular-orbit equilibrium was reached; converged: 0 when the "
      "continuation stopped at eccentricity_reached (then no verdict); floquet_stable: 1 when "
      "every multiplier has modulus <= 1 + tolerance; pitch_deg, pitch_rate_deg_per_deg: the "
      "periodic solution's initial pitch and rate at the file's true anomaly");
  meta.push_back(timeLine(secs, std::min(continuations, an::resolveJobs(r.jobs))));
  io::TableWriter w(
      out, meta,
      {a.key, b.key, "valid", "found", "converged", "eccentricity_reached", "max_abs_multiplier",
       "floquet_stable", "multiplier_product", "closure", "pitch_deg", "pitch_rate_deg_per_deg"});
  const std::vector<double> va = a.values(), vb = b.values();
  for (size_t i = 0; i < va.size(); ++i)
    for (size_t j = 0; j < vb.size(); ++j)
      w.textRow(chartCells(va[i], vb[j], pts[i * vb.size() + j]));
}

}  // namespace dsdsa::run
