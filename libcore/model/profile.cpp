#include "model/profile.hpp"

#include <algorithm>
#include <sstream>

#include "number_text.hpp"

namespace dsdsa::model {

double scalarValue(double x) { return x; }

int Profile::phase(double t) const {
  if (t < start_s) return -1;
  if (kind != ProfileKind::Rotation && t > start_s + duration_s) return 1;
  return 0;
}

void Profile::validate(const std::string& what) const {
  auto fail = [&](const std::string& msg) { throw InputError(what + ": " + msg); };
  if (!std::isfinite(value0) || !std::isfinite(value1) || !std::isfinite(start_s) ||
      !std::isfinite(duration_s) || !std::isfinite(rate_per_s))
    fail("every profile value must be finite");
  if (start_s < 0) {
    fail("maneuver start " + numberText(start_s / 60.0) +
         " min is before the run starts (allowed: >= 0)");
  }
  if ((kind == ProfileKind::Sinusoidal || kind == ProfileKind::ConstantRate ||
       kind == ProfileKind::SpinUp) &&
      !(duration_s > 0)) {
    fail("maneuver duration " + numberText(duration_s / 60.0) +
         " min: the profile ends before it starts (allowed: > 0)");
  }
}

std::vector<double> Profile::breakPoints() const {
  switch (kind) {
    case ProfileKind::Constant:
      return {};
    case ProfileKind::Rotation:
      return {start_s};
    case ProfileKind::Sinusoidal:
    case ProfileKind::ConstantRate:
    case ProfileKind::SpinUp:
      return {start_s, start_s + duration_s};
  }
  return {};
}

double Profile::peakRate() const {
  switch (kind) {
    case ProfileKind::Constant:
      return 0.0;
    case ProfileKind::Sinusoidal:
      return 2.0 * std::abs(value1 - value0) / duration_s;
    case ProfileKind::ConstantRate:
      return std::abs(value1 - value0) / duration_s;
    case ProfileKind::Rotation:
    case ProfileKind::SpinUp:
      return std::abs(rate_per_s);
  }
  return 0.0;
}

double Profile::maxValue(double t_end_s) const {
  const double end = std::max(t_end_s, 0.0);
  // Monotonic in t: the extreme values are at the ends.
  if (kind == ProfileKind::Rotation || kind == ProfileKind::SpinUp)
    return std::max(value0, value(end));
  return std::max(value0, value1);
}

double Profile::minValue(double t_end_s) const {
  const double end = std::max(t_end_s, 0.0);
  if (kind == ProfileKind::Rotation || kind == ProfileKind::SpinUp)
    return std::min(value0, value(end));
  return std::min(value0, value1);
}

}  // namespace dsdsa::model
