#pragma once
// Maneuver profiles of a scalar quantity in time (docs/model.md section 4).
// SI inside: time in seconds from the start of the run, value in radians or metres.
// Evaluated over any scalar type (double, dual numbers, AD jets) so that the
// equations of motion can differentiate through them.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"

namespace dsdsa::model {

/// Which piece of a piecewise profile applies. By default the piece that contains the
/// evaluation time; `Regime::of(t)` picks the piece that contains t instead, so that an
/// integrator step past a break point continues its own segment's formula smoothly, and
/// the two one-sided limits at a break point can be taken (docs/model.md section 1).
struct Regime {
  double t_s = std::numeric_limits<double>::quiet_NaN();
  static Regime of(double t_s) { return Regime{t_s}; }
  double timeFor(double t) const { return std::isnan(t_s) ? t : t_s; }
};

enum class ProfileKind {
  Constant,      ///< value0 for all time (held, or a failed maneuver)
  Sinusoidal,    ///< value0 + (value1 - value0)(tau - sin(2 pi tau)/(2 pi)), tau in [0, 1]
  ConstantRate,  ///< straight line from value0 to value1 over [start, start + duration]
  Rotation,      ///< value0 + rate (t - start) for t >= start, no end (sun tracking)
  /// The spin-up of Kane, Ryan and Banerjee (1987): the rate ramps as
  /// Os/T (tau - T/(2 pi) sin(2 pi tau/T)), tau = t - start in [0, T], from 0 to Os = rate,
  /// then stays at Os; the acceleration Os/T (1 - cos(2 pi tau/T)) is 0 at both ends.
  SpinUp,
};

/// A profile of one prescribed quantity. Immutable plain data.
struct Profile {
  ProfileKind kind = ProfileKind::Constant;
  double value0 = 0.0;      ///< value before the maneuver [rad or m]
  double value1 = 0.0;      ///< value after the maneuver (Sinusoidal, ConstantRate)
  double start_s = 0.0;     ///< maneuver start [s]
  double duration_s = 0.0;  ///< maneuver duration [s] (Sinusoidal, ConstantRate; SpinUp ramp)
  double rate_per_s = 0.0;  ///< rate [rad/s or m/s] (Rotation; SpinUp final rate)

  static Profile constant(double v) { return Profile{ProfileKind::Constant, v, v, 0, 0, 0}; }
  static Profile sinusoidal(double v0, double v1, double start_s, double duration_s) {
    return Profile{ProfileKind::Sinusoidal, v0, v1, start_s, duration_s, 0};
  }
  static Profile constantRate(double v0, double v1, double start_s, double duration_s) {
    return Profile{ProfileKind::ConstantRate, v0, v1, start_s, duration_s, 0};
  }
  static Profile rotation(double v0, double rate_per_s, double start_s) {
    return Profile{ProfileKind::Rotation, v0, v0, start_s, 0, rate_per_s};
  }
  /// From v0 at rest, the rate ramped to `final_rate_per_s` over [start, start + duration].
  static Profile spinUp(double v0, double final_rate_per_s, double start_s, double duration_s) {
    return Profile{ProfileKind::SpinUp, v0, v0, start_s, duration_s, final_rate_per_s};
  }

  /// Throws InputError naming `what` when the profile is inconsistent.
  void validate(const std::string& what) const;
  /// Times [s] at which the rate may jump (where generalized momenta are carried over).
  std::vector<double> breakPoints() const;
  /// Largest and smallest value the profile takes over [0, t_end] (for range checks).
  double maxValue(double t_end_s) const;
  double minValue(double t_end_s) const;
  bool isConstant() const { return kind == ProfileKind::Constant; }
  /// The largest |rate| the profile takes [rad/s or m/s] (a sinusoidal maneuver's peak is
  /// twice its mean rate).
  double peakRate() const;

  /// Value at time t [s].
  template <class S>
  S value(const S& t, Regime regime = {}) const;
  /// d value / dt at time t [per s].
  template <class S>
  S rate(const S& t, Regime regime = {}) const;

 private:
  /// Where t lies: -1 before the maneuver, 0 during, +1 after.
  int phase(double t) const;
};

double scalarValue(double x);

template <class S>
S Profile::value(const S& t, Regime regime) const {
  using std::cos;
  using std::sin;
  const double kTwoPi = 2.0 * M_PI;
  switch (kind) {
    case ProfileKind::Constant:
      return S(value0);
    case ProfileKind::Rotation:
      if (phase(regime.timeFor(scalarValue(t))) < 0) return S(value0);
      return S(value0) + (t - start_s) * rate_per_s;
    case ProfileKind::SpinUp: {
      const int p = phase(regime.timeFor(scalarValue(t)));
      if (p < 0) return S(value0);
      const double T = duration_s;
      if (p > 0) return S(value0 + 0.5 * rate_per_s * T) + (t - (start_s + T)) * rate_per_s;
      // The integral of the rate: Os/T (tau^2/2 + (T/(2 pi))^2 (cos(2 pi tau/T) - 1)).
      const S tau = t - start_s;
      const double c = T / kTwoPi;
      return S(value0) + (0.5 * (tau * tau) + (c * c) * (cos(tau / c) - 1.0)) * (rate_per_s / T);
    }
    case ProfileKind::Sinusoidal:
    case ProfileKind::ConstantRate: {
      const int p = phase(regime.timeFor(scalarValue(t)));
      if (p < 0) return S(value0);
      if (p > 0) return S(value1);
      const S tau = (t - start_s) / duration_s;
      const S shape = kind == ProfileKind::Sinusoidal ? S(tau - sin(kTwoPi * tau) / kTwoPi) : tau;
      return S(value0) + shape * (value1 - value0);
    }
  }
  return S(value0);
}

template <class S>
S Profile::rate(const S& t, Regime regime) const {
  using std::cos;
  using std::sin;
  const double kTwoPi = 2.0 * M_PI;
  switch (kind) {
    case ProfileKind::Constant:
      return S(0.0);
    case ProfileKind::Rotation:
      return phase(regime.timeFor(scalarValue(t))) < 0 ? S(0.0) : S(rate_per_s);
    case ProfileKind::SpinUp: {
      const int p = phase(regime.timeFor(scalarValue(t)));
      if (p < 0) return S(0.0);
      if (p > 0) return S(rate_per_s);
      const S tau = t - start_s;
      const double c = duration_s / kTwoPi;
      return (tau - c * sin(tau / c)) * (rate_per_s / duration_s);
    }
    case ProfileKind::Sinusoidal:
    case ProfileKind::ConstantRate: {
      if (phase(regime.timeFor(scalarValue(t))) != 0) return S(0.0);
      const double slope = (value1 - value0) / duration_s;
      if (kind == ProfileKind::ConstantRate) return S(slope);
      const S tau = (t - start_s) / duration_s;
      return (1.0 - cos(kTwoPi * tau)) * slope;
    }
  }
  return S(0.0);
}

}  // namespace dsdsa::model
