// dsdsa-equilibria: relative equilibria of a spacecraft file, their stiffness matrices,
// both stability verdicts and natural frequencies; or a stability chart over two keys
// (thesis Chapter 4). See docs/dsdsa-equilibria.md.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/chart.hpp"
#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "dsdsa/version.hpp"
#include "dsdsa_error.hpp"
#include "io/spacecraft_file.hpp"
#include "io/table.hpp"

namespace {

using dsdsa::InputError;
namespace an = dsdsa::analysis;


struct Options {
  std::string file;
  double at_minute = 0.0;
  int starts = 200;
  bool all = false, stable_only = false;
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  std::string free_start = "random";
  std::vector<std::string> chart;
};

/// The frozen description (profiles at the requested time) and the initial coordinates.
std::pair<dsdsa::model::SpacecraftDescription, Eigen::VectorXd> problem(
    const Options& o, const std::vector<std::string>& sets, dsdsa::io::SpacecraftFile* file_out) {
  const dsdsa::io::SpacecraftFile f = dsdsa::io::loadSpacecraftFile(o.file, sets);
  const dsdsa::model::Spacecraft sc(f.description);  // validates
  const dsdsa::model::State s0 = dsdsa::io::initialState(sc, f);
  if (file_out) *file_out = f;
  return {an::frozenDescription(f.description, o.at_minute * 60.0), s0.q};
}

std::vector<std::string> metadata(const Options& o, const dsdsa::io::SpacecraftFile& f) {
  std::vector<std::string> m;
  m.push_back(std::string("dsdsa-equilibria ") + dsdsa::kVersion);
  m.push_back("input: " + f.source + " (fnv1a64 " + f.content_hash + ")");
  if (!f.title.empty()) m.push_back("title: " + f.title);
  std::ostringstream opts;
  opts << "options: --at-minute " << o.at_minute << " --starts " << o.starts << " --seed " << o.seed
       << " --free-start " << o.free_start << (o.stable_only ? " --stable-only" : " --all");
  for (const std::string& s : o.sets) opts << " --set " << s;
  for (const std::string& c : o.chart) opts << " --chart " << c;
  m.push_back(opts.str());
  m.push_back("frozen at t = " + dsdsa::io::formatCell(o.at_minute) +
              " min: every prescribed slew and length held at its value then; circular orbit, all "
              "rates zero");
  return m;
}

int runSearch(const Options& o, std::ostream& out) {
  dsdsa::io::SpacecraftFile f;
  const auto [frozen, q0] = problem(o, o.sets, &f);
  an::SearchOptions so;
  so.starts = o.starts;
  so.seed = o.seed;
  so.random_free_angles = o.free_start == "random";
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<an::Equilibrium> eq = an::findEquilibria(frozen, so);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dsdsa::model::Spacecraft sc(frozen);
  const int n = sc.dof();

  std::vector<std::string> meta = metadata(o, f);
  int k_stable = 0, lin_stable = 0;
  for (const an::Equilibrium& e : eq) {
    k_stable += e.stability.k_verdict == an::KVerdict::Definite;
    lin_stable += e.stability.linear_verdict == an::LinearVerdict::Stable;
  }
  meta.push_back("equilibria: " + std::to_string(eq.size()) + " from " + std::to_string(o.starts) +
                 " starts (" + std::to_string(k_stable) + " stable by K, " +
                 std::to_string(lin_stable) + " linearly stable), search " +
                 dsdsa::io::formatCell(secs) + " s");
  meta.push_back(
      "orientation: the body axes along the orbital axes (X local vertical, Y along-track, Z orbit "
      "normal)");
  meta.push_back(
      "chart: reference orientation A_s the angles are measured from (A = A_s A_B(yaw, roll, "
      "pitch))");
  meta.push_back(
      "Ve_kgm2 = (V - T0)/n^2; k_eig*: eigenvalues of K = Hessian of Ve; freq*_cpo: cycles per "
      "orbit");
  meta.push_back(
      "k_verdict: stable (K positive definite, Liapunov; sufficient) | indefinite | semidefinite");
  meta.push_back(
      "linear_verdict: eigenvalues of M q'' + G q' + K q = 0: stable (all imaginary) | unstable | "
      "marginal");

  std::vector<std::string> cols = {"index", "orientation", "chart"};
  for (int i = 0; i < n; ++i) cols.push_back(sc.layout().columnName(i));
  cols.push_back("Ve_kgm2");
  cols.push_back("grad_norm");
  for (int i = 0; i < n; ++i) cols.push_back("k_eig" + std::to_string(i + 1));
  cols.insert(cols.end(),
              {"k_verdict", "linear_verdict", "max_re_per_rad", "unstable_coordinates"});
  for (int i = 0; i < n; ++i) cols.push_back("freq" + std::to_string(i + 1) + "_cpo");
  cols.push_back("hits");

  for (const std::string& m : meta) out << "# " << m << "\n";
  for (size_t i = 0; i < cols.size(); ++i) out << (i ? "\t" : "") << cols[i];
  out << "\n";
  int index = 0;
  for (const an::Equilibrium& e : eq) {
    ++index;
    const an::StabilityReport& r = e.stability;
    if (o.stable_only && r.k_verdict != an::KVerdict::Definite &&
        r.linear_verdict != an::LinearVerdict::Stable)
      continue;
    std::vector<std::string> cells = {std::to_string(index), an::orientationName(e.orientation),
                                      an::orientationName(e.chart)};
    for (int i = 0; i < n; ++i)
      cells.push_back(dsdsa::io::formatCell(sc.layout().toColumnUnit(i, e.q[i])));
    cells.push_back(dsdsa::io::formatCell(e.potential));
    cells.push_back(dsdsa::io::formatCell(e.gradient_norm));
    for (int i = 0; i < n; ++i) cells.push_back(dsdsa::io::formatCell(r.k_eigenvalues[i]));
    cells.push_back(an::name(r.k_verdict));
    cells.push_back(an::name(r.linear_verdict));
    cells.push_back(dsdsa::io::formatCell(r.max_real_part));
    std::string unstable;
    for (const std::string& u : r.unstable_coordinates)
      unstable += (unstable.empty() ? "" : ",") + u;
    cells.push_back(unstable.empty() ? "-" : unstable);
    for (int i = 0; i < n; ++i)
      cells.push_back(i < static_cast<int>(r.frequencies_cpo.size())
                          ? dsdsa::io::formatCell(r.frequencies_cpo[i])
                          : "");
    cells.push_back(std::to_string(e.hits));
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "\t" : "") << cells[i];
    out << "\n";
  }
  return 0;
}

std::string formatValue(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  std::string t = s.str();
  if (t.find_first_of(".eE") == std::string::npos && t.find("inf") == std::string::npos)
    t += ".0";  // TOML float
  return t;
}

int runChart(const Options& o, std::ostream& out) {
  if (o.chart.size() != 2) throw InputError("--chart takes two sweeps, KEY1=A:B:N KEY2=C:D:M");
  const an::ChartAxis a = an::parseChartAxis(o.chart[0]), b = an::parseChartAxis(o.chart[1]);
  dsdsa::io::SpacecraftFile f;
  problem(o, o.sets, &f);  // the nominal file must load as given
  an::SearchOptions so;
  so.seed = o.seed;
  auto build = [&](double va, double vb) {
    std::vector<std::string> sets = o.sets;
    sets.push_back(a.key + "=" + formatValue(va));
    sets.push_back(b.key + "=" + formatValue(vb));
    return problem(o, sets, nullptr);
  };
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<an::ChartPoint> pts = an::stabilityChart(a, b, build, so);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<std::string> meta = metadata(o, f);
  meta.push_back(
      "stability chart: the file's nominal equilibrium (initial state refined to the nearest "
      "stationary "
      "point) at each grid point, " +
      std::to_string(pts.size()) + " points, " + dsdsa::io::formatCell(secs) + " s");
  int invalid = 0;
  for (const an::ChartPoint& p : pts)
    if (!p.valid && invalid++ == 0)
      meta.push_back("first rejected grid point: " + p.invalid_reason);
  meta.push_back(
      "valid: 0 when the file with these values is rejected (" + std::to_string(invalid) +
      " points); k_stable: 1 when K is positive definite; linear_stable: 1 when all eigenvalues of "
      "the linearized system are imaginary; found: 0 when no stationary point was reached");
  dsdsa::io::TableWriter w(out, meta,
                           {a.key, b.key, "valid", "found", "k_stable", "linear_stable",
                            "min_k_eigenvalue", "orientation_drift"});
  for (const an::ChartPoint& p : pts) {
    const double nan = std::nan("");
    if (!p.valid || !p.found) {
      w.row({p.a, p.b, p.valid ? 1.0 : 0.0, 0.0, nan, nan, nan, nan});
      continue;
    }
    // How far the nominal equilibrium moved from the nominal orientation (Frobenius norm).
    const Eigen::Matrix3d A0 = p.equilibrium.orientation;
    w.row({p.a, p.b, 1.0, 1.0, p.k_verdict == an::KVerdict::Definite ? 1.0 : 0.0,
           p.linear_verdict == an::LinearVerdict::Stable ? 1.0 : 0.0, p.min_k_eigenvalue,
           (A0 - f.description.body.reference_orientation).norm()});
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "dsdsa-equilibria: relative equilibria of a spacecraft in a circular orbit (stationary "
      "points of the\n"
      "equivalent potential V_e = V - T0 with all rates zero and every maneuver frozen at "
      "--at-minute),\n"
      "each with the eigenvalues of its stiffness matrix K, the Liapunov verdict (K positive "
      "definite),\n"
      "the verdict of the linearized gyroscopic system, the unstable coordinates and the natural\n"
      "frequencies in cycles per orbit. With --chart, a stability chart over two file keys "
      "instead.\n\n"
      "Examples:\n"
      "  dsdsa-equilibria data/ch4/orientation-a-stable.toml --free-start nominal --starts 300\n"
      "  dsdsa-equilibria data/ch4/orientation-a-stable.toml --chart "
      "central_body.j2_kgm2=400:900:26 \\\n"
      "      central_body.j3_kgm2=400:900:26 > chart.tsv && gnuplot -e \"in='chart.tsv'; "
      "out='chart.png'\" scripts/stability-chart.gp"};
  app.add_option("FILE", o.file, "spacecraft file, or - for standard input")->required();
  app.add_option("--at-minute", o.at_minute,
                 "freeze every prescribed quantity at this time [min] (default 0)");
  app.add_option("--starts", o.starts, "random starts of the search (default 200)");
  auto* all = app.add_flag("--all", o.all, "list every equilibrium found (default)");
  app.add_flag("--stable-only", o.stable_only,
               "list only equilibria stable by K or linearly stable")
      ->excludes(all);
  app.add_option("--set", o.sets,
                 "override a file key, TOML syntax (repeatable): --set orbit.period_min=100");
  app.add_option("--seed", o.seed, "seed of the random starts (default 1)");
  app.add_option("--free-start", o.free_start,
                 "free appendage rotations start random (default) or nominal")
      ->check(CLI::IsMember({"random", "nominal"}));
  app.add_option("--chart", o.chart, "stability chart: KEY1=FROM:TO:N KEY2=FROM:TO:M")->expected(2);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  std::ostringstream out;  // nothing reaches stdout unless the whole run succeeds
  try {
    if (o.starts < 1)
      throw InputError("--starts must be at least 1, got " + std::to_string(o.starts));
    if (!std::isfinite(o.at_minute) || o.at_minute < 0)
      throw InputError("--at-minute must be a finite time >= 0 [min]");
    const int rc = o.chart.empty() ? runSearch(o, out) : runChart(o, out);
    std::cout << out.str();
    return rc;
  } catch (const InputError& e) {
    std::cerr << "dsdsa-equilibria: " << e.what() << "\n";
    return 2;
  } catch (const dsdsa::EvaluationError& e) {
    std::cerr << "dsdsa-equilibria: evaluation stopped: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "dsdsa-equilibria: " << e.what() << "\n";
    return 3;
  }
}
