#pragma once
// The true anomaly theta is the independent variable (docs/model.md section 1, Orbit).
// Keplerian relations, over any scalar: nu = theta_dot / n = (1 + e cos theta)^2 /
// (1 - e^2)^(3/2); time from perigee by Kepler's equation, unwrapped over revolutions.
#include <cmath>

#include "dynamics/scalar.hpp"

namespace dsdsa::dynamics {

/// (1 - e^2)^(3/2), kept per thread for the last eccentricity (the power is the dearest
/// operation of the orbital rate; the same value, bit for bit).
inline double oneMinusE2Pow15(double e) {
  thread_local double last_e = -1.0, value = 0.0;
  if (e != last_e) {
    value = std::pow(1.0 - e * e, 1.5);
    last_e = e;
  }
  return value;
}

/// theta_dot / n, the nondimensional orbital rate.
template <class S>
S orbitalRateRatio(double e, const S& theta) {
  using std::cos;
  if (e == 0.0) return S(1.0);  // a circular orbit: exactly 1
  const S p = 1.0 + e * cos(theta);
  return p * p / oneMinusE2Pow15(e);
}

/// Time since perigee [s] at true anomaly theta (not wrapped: theta = 2 pi k + ... gives
/// k periods more), n the mean motion [rad/s].
template <class S>
S timeSincePerigee(double e, double n, const S& theta) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (e == 0.0) return theta / n;  // a circular orbit: the mean anomaly is theta
  const double k = std::round(scalarValue(theta) / (2.0 * M_PI));
  const S th = theta - 2.0 * M_PI * k;  // in [-pi, pi]: cos(th / 2) >= 0
  const S E = 2.0 * atan2(std::sqrt(1.0 - e) * sin(th / 2.0), std::sqrt(1.0 + e) * cos(th / 2.0));
  return (E - e * sin(E) + 2.0 * M_PI * k) / n;
}

/// True anomaly at a time since perigee [s] (inverse of timeSincePerigee; Newton on
/// Kepler's equation, for converting maneuver times and output ranges).
double trueAnomalyAt(double e, double n, double t_s);

}  // namespace dsdsa::dynamics
