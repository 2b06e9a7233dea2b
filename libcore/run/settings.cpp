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

/// 0, step, 2 step, ..., span (the end included when it is not a multiple of the step), as a
/// rule (no storage).
dynamics::SampleTimes offsets(double span, double step) {
  const auto n = static_cast<size_t>(wholeSteps(span, step));
  // The end within 1e-9 steps of the last whole step is that step; but no span ends at its
  // start: a step longer than the span gives the start and the end.
  const bool end_extra = n == 0 || span - static_cast<double>(n) * step > 1e-9 * step;
  return dynamics::SampleTimes(n + 1 + (end_extra ? 1 : 0), [n, step, span](size_t k) {
    return k <= n ? static_cast<double>(k) * step : span;
  });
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
    require(std::isfinite(run.minutes) && run.minutes >= kMinSpanMin, "--minutes", run.minutes,
            "must be at least " + io::formatNumber(kMinSpanMin) + " min, with --step-min");
    require(std::isfinite(run.step_min) && run.step_min > 0, "--step-min", run.step_min,
            "must be > 0 min, with --minutes");
    if (!(wholeSteps(run) < static_cast<double>(kMaxRows)))
      throw InputError("minutes / step_min gives more than 10^7 rows (minutes " +
                       io::formatNumber(run.minutes) + ", step_min " +
                       io::formatNumber(run.step_min) + ")");
  } else {
    const double end = run.theta_end_deg, step = run.step_deg;
    require(std::isfinite(end) && end >= kMinSpanDeg && end <= kMaxSpanDeg, "--theta-end/--orbits",
            end,
            "must be at least " + io::formatNumber(kMinSpanDeg) + " deg and at most " +
                io::formatNumber(kMaxSpanDeg) + " deg, 10^5 orbits");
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
  require(std::isfinite(run.atol_modal_m) && run.atol_modal_m >= 0, "run.atol_modal_m",
          run.atol_modal_m, "must be >= 0 (0: atol)");
  require(std::isfinite(run.fast_mode_ratio) && run.fast_mode_ratio > 0, "run.fast_mode_ratio",
          run.fast_mode_ratio, "must be > 0");
  if (run.fast_modes != "auto" && run.fast_modes != "resolved" && run.fast_modes != "quasi-static")
    throw InputError("run.fast_modes \"" + run.fast_modes +
                     "\" is not one of \"auto\", \"resolved\", \"quasi-static\"");
  (void)parseMethod(run.method);
}

dynamics::SampleTimes sampleOffsetsRad(const io::RunSettings& run) {
  using model::kDeg;
  const dynamics::SampleTimes deg = offsets(run.theta_end_deg, run.step_deg);
  return dynamics::SampleTimes(deg.size(), [deg](size_t k) { return deg[k] * kDeg; });
}

dynamics::SampleTimes sampleThetas(const model::Spacecraft& sc, const io::RunSettings& run,
                                   double theta0) {
  if (!spanInTime(run)) {
    const dynamics::SampleTimes off = sampleOffsetsRad(run);
    return dynamics::SampleTimes(off.size(), [off, theta0](size_t k) { return theta0 + off[k]; });
  }
  const double e = sc.orbit().eccentricity, n = sc.meanMotion();
  const double t0 = dynamics::timeSincePerigee(e, n, theta0);
  const double span_deg = (dynamics::trueAnomalyAt(e, n, t0 + run.minutes * model::kMin) -
                           dynamics::trueAnomalyAt(e, n, t0)) /
                          model::kDeg;
  require(span_deg <= kMaxSpanDeg, "--minutes", run.minutes,
          "must be at most " + io::formatNumber(kMaxSpanDeg) + " deg of true anomaly, 10^5 orbits");
  require(span_deg >= kMinSpanDeg, "--minutes", run.minutes,
          "is " + io::formatNumber(span_deg) + " deg of true anomaly: must be at least " +
              io::formatNumber(kMinSpanDeg) + " deg");
  const dynamics::SampleTimes minutes = offsets(run.minutes, run.step_min);
  // Kepler's equation there and back gives theta0 to round-off: the first sample is theta0.
  return dynamics::SampleTimes(minutes.size(), [minutes, e, n, t0, theta0](size_t k) {
    return k == 0 ? theta0 : dynamics::trueAnomalyAt(e, n, t0 + minutes[k] * model::kMin);
  });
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
