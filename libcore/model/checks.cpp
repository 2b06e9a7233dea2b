#include "model/checks.hpp"

#include <cmath>

#include "number_text.hpp"

namespace dsdsa::model {

void fail(const std::string& what, const std::string& msg) { throw InputError(what + ": " + msg); }

std::string num(double v) { return numberText(v); }

void requirePositive(const std::string& what, double v, const std::string& unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(what, num(v) + " " + unit + " is not allowed (must be > 0)");
}

void requireNonNegative(const std::string& what, double v, const std::string& unit) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(what, num(v) + " " + unit + " is not allowed (must be >= 0)");
}

void requirePeakRate(const std::string& what, const Profile& p, double max, double unit_scale,
                     const std::string& unit) {
  const double rate = p.peakRate();
  if (rate <= max) return;
  // The key that sets the rate: a rotation's rate, else the maneuver's duration.
  const bool rotation = p.kind == ProfileKind::Rotation || p.kind == ProfileKind::SpinUp;
  fail(what + (rotation ? ".rate_deg_per_min" : ".duration_min"), "a peak rate of " + num(rate / unit_scale) + " " + unit +
                 " is not allowed (must be <= " + num(max / unit_scale) + " " + unit +
                 ": beyond the linear modal model and any run time)");
}

void requireInRange(const std::string& what, double v, const std::string& unit, const KeyRange& r) {
  const bool above = r.min_inclusive ? v >= r.min : v > r.min;
  const bool below = r.max_inclusive ? v <= r.max : v < r.max;
  if (above && below && std::isfinite(v)) return;
  const std::string value = num(v) + (unit.empty() ? "" : " " + unit);
  std::string allowed;
  if (std::isinf(r.max))
    allowed = std::string(r.min_inclusive ? ">= " : "> ") + num(r.min);
  else if (std::isinf(r.min))
    allowed = std::string(r.max_inclusive ? "<= " : "< ") + num(r.max);
  else
    allowed = std::string("in ") + (r.min_inclusive ? "[" : "(") + num(r.min) + ", " + num(r.max) +
              (r.max_inclusive ? "]" : ")");
  fail(what, value + " is not allowed (must be " + allowed + ")");
}

}  // namespace dsdsa::model
