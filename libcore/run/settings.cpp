#include "run/settings.hpp"

#include <cmath>
#include <stdexcept>

#include "dsdsa_error.hpp"
#include "dynamics/orbit_time.hpp"
#include "io/table.hpp"
#include "model/units.hpp"

namespace dsdsa::run {
namespace {

/// The number of whole steps in the span (the end within rounding counts as a step).
double wholeSteps(double span, double step) { return std::floor(span / step * (1.0 + 1e-12)); }
double wholeSteps(const io::RunSettings& run) {
  return spanInTime(run) ? wholeSteps(run.minutes, run.step_min)
                         : wholeSteps(run.theta_end_deg, run.step_deg);
}

/// 0, step, 2 step, ..., span (the end included when it is not a multiple of the step).
std::vector<double> offsets(double span, double step) {
  const long n = static_cast<long>(wholeSteps(span, step));
  std::vector<double> out;
  out.reserve(static_cast<size_t>(n) + 2);
  for (long k = 0; k <= n; ++k) out.push_back(static_cast<double>(k) * step);
  if (span - out.back() > 1e-9 * step) out.push_back(span);
  return out;
}

void require(bool ok, const std::string& option, double value, const std::string& rule) {
  if (!ok)
    throw InputError(option + ": " + io::formatNumber(value) + " is not allowed (" + rule + ")");
}

}  // namespace

bool spanInTime(const io::RunSettings& run) { return run.minutes != 0.0 || run.step_min != 0.0; }

void checkRunSettings(const io::RunSettings& run) {
  if (spanInTime(run)) {
    if ((run.minutes == 0.0) != (run.step_min == 0.0))
      throw InputError(std::string(run.minutes == 0.0 ? "--step-min" : "--minutes") +
                       ": a span in time is sampled in time: give --minutes and --step-min "
                       "(run.minutes, run.step_min) together, or neither");
    require(std::isfinite(run.minutes) && run.minutes > 0, "--minutes", run.minutes,
            "must be > 0 min, with --step-min");
    require(std::isfinite(run.step_min) && run.step_min > 0, "--step-min", run.step_min,
            "must be > 0 min, with --minutes");
    if (!(wholeSteps(run) < static_cast<double>(kMaxRows)))
      throw InputError("minutes / step_min gives more than 10^7 rows (minutes " +
                       io::formatNumber(run.minutes) + ", step_min " +
                       io::formatNumber(run.step_min) + ")");
  } else {
    const double end = run.theta_end_deg, step = run.step_deg;
    require(std::isfinite(end) && end > 0 && end <= kMaxSpanDeg, "--theta-end/--orbits", end,
            "must be > 0 deg and at most " + io::formatNumber(kMaxSpanDeg) + " deg, 10^5 orbits");
    require(std::isfinite(step) && step > 0, "--step", step, "must be > 0");
    if (!(wholeSteps(run) < static_cast<double>(kMaxRows)))
      throw InputError("theta_end / step gives more than 10^7 rows (theta_end " +
                       io::formatNumber(end) + " deg, step " + io::formatNumber(step) + " deg)");
  }
  require(run.rtol > 0 && run.rtol < 1, "--rtol", run.rtol, "must be in (0, 1)");
  require(std::isfinite(run.atol) && run.atol > 0, "--atol", run.atol, "must be > 0");
  require(std::isfinite(run.angle_limit_deg) && run.angle_limit_deg >= 0, "--angle-limit",
          run.angle_limit_deg, "must be >= 0");
  require(std::isfinite(run.atol_angle) && run.atol_angle >= 0, "run.atol_angle", run.atol_angle,
          "must be >= 0 (0: atol)");
  require(std::isfinite(run.atol_modal_m) && run.atol_modal_m > 0, "run.atol_modal_m",
          run.atol_modal_m, "must be > 0");
  require(std::isfinite(run.fast_mode_ratio) && run.fast_mode_ratio > 0, "run.fast_mode_ratio",
          run.fast_mode_ratio, "must be > 0");
  if (run.fast_modes != "auto" && run.fast_modes != "resolved" && run.fast_modes != "quasi-static")
    throw InputError("run.fast_modes \"" + run.fast_modes +
                     "\" is not one of \"auto\", \"resolved\", \"quasi-static\"");
  (void)parseMethod(run.method);
}

std::vector<double> sampleOffsetsRad(const io::RunSettings& run) {
  using model::kDeg;
  const long n = static_cast<long>(wholeSteps(run));
  std::vector<double> offsets;
  offsets.reserve(static_cast<size_t>(n) + 2);
  for (long k = 0; k <= n; ++k) offsets.push_back(static_cast<double>(k) * run.step_deg * kDeg);
  const double end = run.theta_end_deg * kDeg;
  if (end - offsets.back() > 1e-9 * run.step_deg * kDeg) offsets.push_back(end);
  return offsets;
}

std::vector<double> sampleThetas(const model::Spacecraft& sc, const io::RunSettings& run,
                                 double theta0) {
  std::vector<double> thetas;
  if (!spanInTime(run)) {
    thetas = sampleOffsetsRad(run);
    for (double& th : thetas) th = theta0 + th;
    return thetas;
  }
  const double e = sc.orbit().eccentricity, n = sc.meanMotion();
  const double t0 = dynamics::timeSincePerigee(e, n, theta0);
  const double span_deg = (dynamics::trueAnomalyAt(e, n, t0 + run.minutes * model::kMin) -
                           dynamics::trueAnomalyAt(e, n, t0)) /
                          model::kDeg;
  require(span_deg <= kMaxSpanDeg, "--minutes", run.minutes,
          "must be at most " + io::formatNumber(kMaxSpanDeg) + " deg of true anomaly, 10^5 orbits");
  for (double t_min : offsets(run.minutes, run.step_min))
    thetas.push_back(dynamics::trueAnomalyAt(e, n, t0 + t_min * model::kMin));
  thetas.front() = theta0;  // Kepler's equation there and back gives it to round-off
  return thetas;
}

namespace {
/// dynamics::methodNames() in the order of dynamics::Method's enumerators.
constexpr dynamics::Method kMethods[] = {dynamics::Method::Auto,       dynamics::Method::Bdf,
                                         dynamics::Method::Adams,      dynamics::Method::Erk8,
                                         dynamics::Method::Dopri5,     dynamics::Method::Rkf78,
                                         dynamics::Method::Rosenbrock4};
}  // namespace

const std::vector<std::string>& methodNames() { return dynamics::methodNames(); }

std::string methodName(dynamics::Method m) {
  for (size_t k = 0; k < std::size(kMethods); ++k)
    if (kMethods[k] == m) return dynamics::methodNames()[k];
  throw std::logic_error("methodName: a dynamics::Method without a name");
}

dynamics::Method parseMethod(std::string_view name) {
  std::string list;
  for (size_t k = 0; k < std::size(kMethods); ++k) {
    const std::string& n = dynamics::methodNames()[k];
    if (n == name) return kMethods[k];
    list += std::string(list.empty() ? "" : ", ") + "\"" + n + "\"";
  }
  throw InputError("method \"" + std::string(name) + "\" is not one of " + list);
}

dynamics::IntegratorOptions integratorOptions(const io::RunSettings& run) {
  dynamics::IntegratorOptions opt;
  opt.rtol = run.rtol;
  opt.atol = run.atol;
  opt.method = parseMethod(run.method);
  opt.angle_limit_rad = run.angle_limit_deg * model::kDeg;
  opt.atol_angle_rad = run.atol_angle;
  opt.atol_modal_m = run.atol_modal_m;
  opt.fast_modes = run.fast_modes == "quasi-static" ? dynamics::FastModes::QuasiStatic
                   : run.fast_modes == "resolved"   ? dynamics::FastModes::Resolved
                                                    : dynamics::FastModes::Auto;
  opt.fast_mode_ratio = run.fast_mode_ratio;
  return opt;
}

}  // namespace dsdsa::run
