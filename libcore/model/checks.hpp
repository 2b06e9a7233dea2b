#pragma once
// The checks shared by model::validate and the appendage kinds: each throws InputError
// naming the quantity (its file key) and the allowed range. Nothing is clamped.
#include <string>

#include "model/appendage_kind.hpp"

namespace dsdsa::model {

inline constexpr int kMaxModeIndex = 30;  ///< beyond this the shapes are not tabulated

/// Ranges of ParameterKey.
inline constexpr KeyRange kNonNegative{0.0, std::numeric_limits<double>::infinity(), true, false};
inline constexpr KeyRange kPositive{0.0, std::numeric_limits<double>::infinity(), false, false};

[[noreturn]] void fail(const std::string& what, const std::string& msg);
/// A number as the messages print it (numberText: 12 significant digits, as the tables).
std::string num(double v);
void requirePositive(const std::string& what, double v, const std::string& unit);
void requireNonNegative(const std::string& what, double v, const std::string& unit);
/// A prescribed profile's peak rate (Profile::peakRate) at most `max` [rad/s or m/s]; the
/// message names the key under `what` that sets it (rate_deg_per_min or duration_min) and
/// gives both in `unit` (per `unit_scale` of the SI rate: deg/s, m/s).
void requirePeakRate(const std::string& what, const Profile& p, double max, double unit_scale,
                     const std::string& unit);
/// Finite and inside `r`; the message gives the range, e.g. "(must be in (-1, 0.5))".
void requireInRange(const std::string& what, double v, const std::string& unit, const KeyRange& r);

}  // namespace dsdsa::model
