#pragma once
// Run settings (the file's [run] table with the command line's overrides), checked once for
// every tool, and the one spelling of the integration methods.
#include <string>
#include <string_view>
#include <vector>

#include "dynamics/integrate.hpp"
#include "io/spacecraft_file.hpp"

namespace dsdsa::run {

/// The longest span a run may ask for [deg]: 10^5 orbits.
inline constexpr double kMaxSpanDeg = 3.6e7;
/// The most rows a table may have.
inline constexpr long kMaxRows = 10'000'000;
/// The shortest span a run may ask for: 1e-9 deg of true anomaly (--theta-end), 1e-9 min
/// (--minutes). Below it the end is within the integrators' round-off of the start.
inline constexpr double kMinSpanDeg = 1e-9;
inline constexpr double kMinSpanMin = 1e-9;

/// InputError (one line, naming the option, the value printed by io::formatNumber) unless
/// kMinSpanDeg <= theta_end_deg <= kMaxSpanDeg, step_deg > 0 with at most kMaxRows rows (or, for
/// a span in time, minutes >= kMinSpanMin and step_min > 0 with at most kMaxRows rows, both
/// given, and at least kMinSpanDeg of true anomaly: sampleThetas), 0 < rtol < 1,
/// atol > 0, angle_limit_deg >= 0, all finite, and the method one of methodNames().
void checkRunSettings(const io::RunSettings& run);

/// True when the run's span and step are in time (minutes, step_min), not in true anomaly.
bool spanInTime(const io::RunSettings& run);

/// The sampled offsets from the initial true anomaly [rad]: 0, step, 2 step, ..., theta_end
/// (the end included when it is not a multiple of the step, and always when the step is longer
/// than the span), a rule: no storage per row.
/// Call checkRunSettings first.
dynamics::SampleTimes sampleOffsetsRad(const io::RunSettings& run);

/// The sampled true anomalies [rad] of a run of `sc` from theta0: theta0 + sampleOffsetsRad,
/// or for a span in time the anomalies at t = 0, step_min, 2 step_min, ..., minutes (the end
/// included when it is not a multiple of the step) by Kepler's equation (docs/model.md
/// section 1, Orbit). InputError for a span in time beyond kMaxSpanDeg of true anomaly.
dynamics::SampleTimes sampleThetas(const model::Spacecraft& sc, const io::RunSettings& run,
                                   double theta0);

/// "auto", "bdf", "adams", "erk8", "dopri5", "rkf78", "rosenbrock4": the names of dynamics::Method.
const std::vector<std::string>& methodNames();
std::string methodName(dynamics::Method m);
/// InputError for a name not in methodNames().
dynamics::Method parseMethod(std::string_view name);

/// The integrator's options for these settings.
dynamics::IntegratorOptions integratorOptions(const io::RunSettings& run);

}  // namespace dsdsa::run
