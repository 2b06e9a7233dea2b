#include "io/sim_run.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "dsdsa_error.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/system_properties.hpp"
#include "model/units.hpp"

namespace dsdsa::io {
namespace {
using model::kDeg;
constexpr long kMaxRows = 10'000'000;
}  // namespace

dynamics::Method parseMethod(const std::string& name) {
  if (name == "dopri5") return dynamics::Method::Dopri5;
  if (name == "rkf78") return dynamics::Method::Rkf78;
  if (name == "rosenbrock4") return dynamics::Method::Rosenbrock4;
  if (name == "bdf") return dynamics::Method::Bdf;
  if (name == "erk8") return dynamics::Method::Erk8;
  if (name == "auto") return dynamics::Method::Auto;
  throw InputError("method \"" + name +
                   "\" is not one of \"auto\", \"bdf\", \"erk8\", \"dopri5\", \"rkf78\", "
                   "\"rosenbrock4\"");
}

std::vector<std::string> simColumns(const model::Spacecraft& sc) {
  std::vector<std::string> c = {"theta_deg", "orbit", "t_min"};
  for (int i = 0; i < sc.dof(); ++i) c.push_back(sc.layout().columnName(i));
  for (size_t i = 0; i < sc.appendages().size(); ++i)
    c.push_back("l" + std::to_string(i + 1) + "_m");
  c.push_back("jacobi_rel");
  return c;
}

std::vector<double> sampleAnomalies(double theta0_rad, const RunSettings& run) {
  const double n_steps = std::floor(run.theta_end_deg / run.step_deg * (1.0 + 1e-12));
  if (!(n_steps < static_cast<double>(kMaxRows)))
    throw InputError("theta_end / step gives more than 10^7 rows (theta_end " +
                     std::to_string(run.theta_end_deg) + " deg, step " +
                     std::to_string(run.step_deg) + " deg)");
  std::vector<double> th;
  const long n = static_cast<long>(n_steps);
  for (long k = 0; k <= n; ++k)
    th.push_back(theta0_rad + static_cast<double>(k) * run.step_deg * kDeg);
  const double end = theta0_rad + run.theta_end_deg * kDeg;
  if (end - th.back() > 1e-9 * run.step_deg * kDeg) th.push_back(end);
  return th;
}

bool jacobiConserved(const model::Spacecraft& sc) {
  return sc.orbit().eccentricity == 0.0 && !sc.hasPrescribedMotion() &&
         !sc.description().generalized_force;
}

SimResult simulate(const SpacecraftFile& f, const RunSettings& run,
                   const std::function<void(double fraction)>& progress) {
  const model::Spacecraft sc(f.description);
  const model::State s0 = initialState(sc, f);
  // A sample within rounding of a break point (a maneuver ending on a sample, e.g. 12 min
  // = 48 deg) is handled by dynamics::integrate, which puts it on the break point.
  const std::vector<double> thetas = sampleAnomalies(s0.theta, run);
  dynamics::IntegratorOptions opt;
  opt.rtol = run.rtol;
  opt.atol = run.atol;
  opt.method = parseMethod(run.method);
  opt.angle_limit_rad = run.angle_limit_deg * kDeg;
  opt.atol_angle_rad = run.atol_angle;
  opt.atol_modal_m = run.atol_modal_m;

  SimResult r;
  r.columns = simColumns(sc);
  r.jacobi_conserved = jacobiConserved(sc);
  const double H0 = r.jacobi_conserved ? dynamics::jacobiIntegral(sc, s0) : 0.0;
  const double e = sc.orbit().eccentricity, n = sc.meanMotion();
  const double t0 = dynamics::timeSincePerigee(e, n, s0.theta);
  const double span = thetas.back() - thetas.front();

  auto row = [&](const model::State& s) {
    std::vector<double> v;
    v.reserve(r.columns.size());
    const double dth = s.theta - s0.theta;
    const double t = dynamics::timeSincePerigee(e, n, s.theta) - t0;
    v.push_back(dth / kDeg);
    v.push_back(dth / (2.0 * M_PI));
    v.push_back(t / 60.0);
    for (int i = 0; i < sc.dof(); ++i) v.push_back(sc.layout().toColumnUnit(i, s.q[i]));
    for (const auto& a : sc.appendages()) v.push_back(a.length.value(t));
    if (r.jacobi_conserved) {
      const double H = dynamics::jacobiIntegral(sc, s);
      v.push_back(H0 != 0.0 ? (H - H0) / std::abs(H0) : H - H0);
    } else {
      v.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    r.rows.push_back(std::move(v));
    if (progress && span > 0) progress((s.theta - thetas.front()) / span);
  };
  try {
    const dynamics::IntegrationResult res = dynamics::integrate(sc, s0, thetas, opt, row);
    r.stopped = res.stopped;
    r.stop_reason = res.stop_reason;
    r.rhs_evaluations = res.rhs_evaluations;
    r.method_report = res.method_report;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {  // e.g. odeint's step-size underflow
    r.stopped = true;
    const double last = r.rows.empty() ? 0.0 : r.rows.back()[0];
    r.stop_reason = std::string("the integrator gave up: ") + ex.what() +
                    " (last sample at theta_deg = " + std::to_string(last) + ")";
  }
  return r;
}

std::vector<std::string> samplingNotes(const SpacecraftFile& f, const RunSettings& run,
                                       const SimResult& res) {
  std::vector<std::string> notes;
  if (res.rows.empty() || run.step_deg <= 0.0) return notes;
  const model::Spacecraft sc(f.description);
  const std::vector<double>& last = res.rows.back();
  const double theta = last[0] * kDeg;
  // d theta / dt = n nu: a period of w [rad/s] spans 360 n nu / w deg of true anomaly.
  const double rate = sc.meanMotion() * dynamics::orbitalRateRatio(sc.orbit().eccentricity, theta);
  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    const model::AppendageCoordinates& c = sc.layout().appendages[i];
    if (c.modal_count == 0) continue;
    const std::string lname = "l" + std::to_string(i + 1) + "_m";
    double length = sc.appendages()[i].length_m;
    for (size_t k = 0; k < res.columns.size(); ++k)
      if (res.columns[k] == lname) length = last[k];
    const Eigen::VectorXd w = dynamics::clampedModalFrequencies(sc, i, length);
    for (int m = 0; m < c.modal_count; ++m) {
      const double period_deg = 360.0 * rate / w[m];
      if (run.step_deg <= 0.5 * period_deg) continue;
      std::ostringstream os;
      os << "the output step " << run.step_deg << " deg is longer than half the period of mode "
         << sc.layout().names[c.modal_offset + m] << " (appendage " << i + 1 << " \""
         << sc.appendages()[i].name << "\", " << std::setprecision(3) << period_deg
         << " deg of true anomaly at l = " << length << " m): that column is aliased; --step "
         << period_deg / 8.0 << " resolves it";
      notes.push_back(os.str());
    }
  }
  return notes;
}

}  // namespace dsdsa::io
