#pragma once
// Unit conversions at the I/O edge (SI inside: rad, m, s; degrees and minutes outside).
#include <numbers>

namespace dsdsa::model {

inline constexpr double kDeg = std::numbers::pi / 180.0;  ///< one degree [rad]
inline constexpr double kMin = 60.0;                      ///< one minute [s]

/// rad -> deg and deg -> rad.
constexpr double toDeg(double rad) { return rad / kDeg; }
constexpr double toRad(double deg) { return deg * kDeg; }

}  // namespace dsdsa::model
