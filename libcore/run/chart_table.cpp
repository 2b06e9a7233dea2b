// dsdsa-equilibria --chart: the stability chart table (thesis Chapter 4).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <sstream>

#include "analysis/chart.hpp"
#include "analysis/equivalent_potential.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"
#include "run/equilibria_metadata.hpp"
#include "run/equilibria_table.hpp"
#include "run/sweep.hpp"

namespace dsdsa::run {
namespace an = analysis;

namespace {

std::vector<std::string> chartMetadata(const EquilibriaRun& r, const io::SpacecraftFile& f,
                                       const std::vector<an::ChartPoint>& pts, double secs) {
  std::vector<std::string> meta = equilibriaMetadata(r, f);
  meta.push_back(
      "stability chart: the file's nominal equilibrium (initial state refined to the nearest "
      "stationary point) at each grid point, " +
      std::to_string(pts.size()) + " points");
  meta.push_back(
      timeLine(secs, std::min<int>(static_cast<int>(pts.size()), an::resolveJobs(r.jobs))));
  int invalid = 0;
  for (const an::ChartPoint& p : pts)
    if (!p.valid && invalid++ == 0)
      meta.push_back("first rejected grid point: " + io::escapeText(p.invalid_reason));
  meta.push_back(
      "valid: 0 when the file with these values is rejected (" + std::to_string(invalid) +
      " points); k_stable: 1 when K is positive definite; linear_stable: 1 when all eigenvalues of "
      "the linearized system are imaginary; found: 0 when no stationary point was reached");
  return meta;
}

}  // namespace

std::pair<an::ChartAxis, an::ChartAxis> parseChartAxes(const std::vector<std::string>& chart) {
  if (chart.size() != 2) throw InputError("--chart takes two sweeps, KEY1=A:B:N KEY2=C:D:M");
  an::ChartAxis a = an::parseChartAxis(chart[0]), b = an::parseChartAxis(chart[1]);
  if (a.key == b.key)
    throw InputError("--chart " + chart[0] + " " + chart[1] + ": the key " + a.key +
                     " is swept twice (a chart is over two different keys)");
  return {std::move(a), std::move(b)};
}

std::string tomlOverride(const std::string& key, double value) {
  return key + "=" + tomlNumber(value);  // run/sweep.hpp
}

/// The frozen description and the initial coordinates of the file with these overrides.
std::pair<model::SpacecraftDescription, Eigen::VectorXd> chartProblem(
    const io::SpacecraftDocument& doc, const std::vector<std::string>& sets, double at_minute,
    io::SpacecraftFile* file_out) {
  const io::SpacecraftFile f = doc.interpret(sets);
  const model::Spacecraft sc(f.description);  // validates
  const model::State s0 = io::initialState(sc, f);
  if (file_out) *file_out = f;
  return {an::frozenDescription(f.description, at_minute * 60.0), s0.q};
}

void writeStabilityChart(const EquilibriaRun& r, std::ostream& out) {
  checkEquilibriaRun(r);
  const auto [a, b] = parseChartAxes(r.chart);
  // The file is read and parsed once; each grid point interprets a copy of the document
  // with its two values set.
  const io::SpacecraftDocument doc(io::readSpacecraftText(r.file), r.file);
  io::SpacecraftFile f;
  chartProblem(doc, r.sets, r.at_minute, &f);  // the nominal file must load as given
  an::SearchOptions so;
  so.seed = r.seed;
  auto build = [&](double va, double vb) {
    std::vector<std::string> sets = r.sets;
    sets.push_back(tomlOverride(a.key, va));
    sets.push_back(tomlOverride(b.key, vb));
    return chartProblem(doc, sets, r.at_minute, nullptr);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<an::ChartPoint> pts = an::stabilityChart(a, b, build, so, r.jobs);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  io::TableWriter w(out, chartMetadata(r, f, pts, secs),
                    {a.key, b.key, "valid", "found", "k_stable", "linear_stable",
                     "min_k_eigenvalue", "orientation_drift"});
  for (const an::ChartPoint& p : pts) {
    if (!p.valid || !p.found) {
      w.textRow({numberCell(p.a), numberCell(p.b), p.valid ? "1" : "0", "0", "", "", "", ""});
      continue;
    }
    // How far the nominal equilibrium moved from the nominal orientation (Frobenius norm).
    const Eigen::Matrix3d A0 = p.equilibrium.orientation;
    w.textRow({numberCell(p.a), numberCell(p.b), "1", "1",
               p.k_verdict == an::KVerdict::Definite ? "1" : "0",
               p.linear_verdict == an::LinearVerdict::Stable ? "1" : "0",
               numberCell(p.min_k_eigenvalue),
               numberCell((A0 - f.description.body.reference_orientation).norm())});
  }
}

}  // namespace dsdsa::run
