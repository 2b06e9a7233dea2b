// Maneuver profiles (docs/model.md section 4): the value is continuous at every break point,
// the rate is the derivative of the value, the maneuver goes from value0 to value1, the rate
// jumps only at the break points, and a Regime continues one segment's formula past them.
#include "model/profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/scalar.hpp"

namespace dsdsa {
namespace {

using model::Profile;
using model::Regime;

// A 30 deg slew and a 1 m -> 10 m deployment, both over 15 min from 2 min; a 4 deg/min
// rotation from 2 min (sun tracking, thesis Section 6.5).
constexpr double kDeg = M_PI / 180.0;
constexpr double kStart_s = 120.0, kDuration_s = 900.0;
const Profile kSlew = Profile::sinusoidal(-30 * kDeg, 30 * kDeg, kStart_s, kDuration_s);
const Profile kDeploy = Profile::constantRate(1.0, 10.0, kStart_s, kDuration_s);
const Profile kRotation = Profile::rotation(10 * kDeg, 4 * kDeg / 60.0, kStart_s);
// A gentle spin-up to the same 4 deg/min over the same 15 min.
const Profile kGentleSpinUp = Profile::spinUp(10 * kDeg, 4 * kDeg / 60.0, kStart_s, kDuration_s);

// The spin-up of Kane, Ryan and Banerjee (1987): 6 rad/s in 15 s, from 20 deg at 3 s.
constexpr double kOs = 6.0, kT = 15.0, kT0 = 3.0, kFrom = 20 * kDeg;
const Profile kSpinUp = Profile::spinUp(kFrom, kOs, kT0, kT);

std::vector<Profile> allKinds() {
  return {Profile::constant(0.3), kSlew, kDeploy, kRotation, kGentleSpinUp};
}

// Central difference of the value: truncation h^2 |f'''| / 6 with |f'''| <= 2 slope (2 pi / T)^2
// (sinusoidal), ~1e-11 of the slope at h = 10 ms; round-off 1e-16 |f| / h ~ 1e-13 [per s].
// A wrong rate formula is off by O(1), so 1e-8 relative separates the two by five digits.
constexpr double kStep_s = 1e-2;
double centralRate(const Profile& p, double t, Regime r = {}) {
  return (p.value(t + kStep_s, r) - p.value(t - kStep_s, r)) / (2 * kStep_s);
}

TEST(ModelProfile, ValueIsContinuousAtEveryBreakPoint) {
  // The one-sided limits at a break point are each segment's formula evaluated there.
  for (const Profile& p : allKinds())
    for (double tb : p.breakPoints()) {
      SCOPED_TRACE("kind " + std::to_string(static_cast<int>(p.kind)) +
                   ", t = " + std::to_string(tb));
      const double before = p.value(tb, Regime::of(tb - 1.0));
      const double after = p.value(tb, Regime::of(tb + 1.0));
      EXPECT_NEAR(before, after, 1e-14 * (1 + std::abs(before)));
      EXPECT_NEAR(p.value(tb - 1e-9), p.value(tb + 1e-9), 1e-9);
    }
}

TEST(ModelProfile, RateIsTheDerivativeOfTheValueInsideEverySegment) {
  for (const Profile& p : allKinds()) {
    std::vector<double> edges = {0.0};
    for (double tb : p.breakPoints()) edges.push_back(tb);
    edges.push_back(edges.back() + 600.0);
    for (size_t s = 0; s + 1 < edges.size(); ++s)
      for (double f : {0.1, 0.37, 0.5, 0.81}) {
        const double t = edges[s] + f * (edges[s + 1] - edges[s]);
        SCOPED_TRACE("kind " + std::to_string(static_cast<int>(p.kind)) +
                     ", t = " + std::to_string(t));
        EXPECT_NEAR(p.rate(t), centralRate(p, t), 1e-8 * (1e-3 + std::abs(p.rate(t))));
      }
  }
}

TEST(ModelProfile, RateThroughDualNumbersIsTheRate) {
  // The equations of motion differentiate through value(): d value / dt by a dual number.
  using D = dynamics::Dual<double>;
  for (const Profile& p : allKinds())
    for (double t : {60.0, 400.0, 777.0, 1500.0}) {
      const D v = p.value(D(t, 1.0));
      EXPECT_DOUBLE_EQ(v.a, p.value(t));
      EXPECT_NEAR(v.b, p.rate(t), 1e-14);
    }
}

TEST(ModelProfile, ManeuverGoesFromValue0ToValue1) {
  for (const Profile& p : {kSlew, kDeploy}) {
    EXPECT_DOUBLE_EQ(p.value(0.0), p.value0);
    EXPECT_DOUBLE_EQ(p.value(kStart_s), p.value0);
    EXPECT_NEAR(p.value(kStart_s + kDuration_s), p.value1, 1e-14);
    EXPECT_DOUBLE_EQ(p.value(kStart_s + kDuration_s + 1e4), p.value1);
    // Both shapes are symmetric about the middle of the maneuver: halfway at tau = 1/2.
    EXPECT_NEAR(p.value(kStart_s + kDuration_s / 2), 0.5 * (p.value0 + p.value1), 1e-14);
    // The rate integrates to the change of value (Simpson, exact to ~1e-12 here).
    const int n = 600;
    const double h = kDuration_s / n;
    double integral = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      integral += w * p.rate(kStart_s + i * h);
    }
    EXPECT_NEAR(integral * h / 3, p.value1 - p.value0, 1e-9 * std::abs(p.value1 - p.value0));
  }
  // A rotation has no end: after its start it grows at its rate for ever.
  EXPECT_DOUBLE_EQ(kRotation.value(kStart_s - 1), kRotation.value0);
  EXPECT_NEAR(kRotation.value(kStart_s + 3600), kRotation.value0 + 240 * kDeg, 1e-12);
}

TEST(ModelProfile, SinusoidalSlewStartsAndEndsAtRestWithZeroAcceleration) {
  // docs/model.md section 4: zero rate and acceleration at both ends. The acceleration by
  // central differences of the rate, from inside the maneuver's own segment.
  const double slope = (kSlew.value1 - kSlew.value0) / kDuration_s;
  for (double tb : kSlew.breakPoints()) {
    const Regime inside = Regime::of(kStart_s + kDuration_s / 2);
    EXPECT_NEAR(kSlew.rate(tb, inside), 0.0, 1e-15);
    const double accel =
        (kSlew.rate(tb + kStep_s, inside) - kSlew.rate(tb - kStep_s, inside)) / (2 * kStep_s);
    EXPECT_NEAR(accel, 0.0, 1e-12 * slope);
  }
  // The peak rate, twice the mean, at mid-maneuver.
  EXPECT_NEAR(kSlew.rate(kStart_s + kDuration_s / 2), 2 * slope, 1e-15);
}

TEST(ModelProfile, RateJumpsOnlyAtTheBreakPoints) {
  // One-sided limits of the rate at each break point: the jump is the segment's slope.
  const double slope = (kDeploy.value1 - kDeploy.value0) / kDuration_s;
  const double t0 = kStart_s, t1 = kStart_s + kDuration_s;
  EXPECT_DOUBLE_EQ(kDeploy.rate(t0, Regime::of(t0 - 1)), 0.0);
  EXPECT_DOUBLE_EQ(kDeploy.rate(t0, Regime::of(t0 + 1)), slope);
  EXPECT_DOUBLE_EQ(kDeploy.rate(t1, Regime::of(t1 - 1)), slope);
  EXPECT_DOUBLE_EQ(kDeploy.rate(t1, Regime::of(t1 + 1)), 0.0);
  EXPECT_DOUBLE_EQ(kRotation.rate(t0, Regime::of(t0 - 1)), 0.0);
  EXPECT_DOUBLE_EQ(kRotation.rate(t0, Regime::of(t0 + 1)), kRotation.rate_per_s);
  // Away from the break points the rate is continuous: no jump over 2 ms anywhere else
  // (the smallest jump above is the rotation's 1.2e-3 rad/s).
  for (const Profile& p : allKinds())
    for (double t = 5.0; t < 2000.0; t += 37.0) {
      bool near_break = false;
      for (double tb : p.breakPoints()) near_break |= std::abs(t - tb) < 1.0;
      if (near_break) continue;
      // |rate'| <= 2 pi slope / T ~ 1e-5 per s^2 for the slew: 2e-8 over 2 ms.
      EXPECT_NEAR(p.rate(t - 1e-3), p.rate(t + 1e-3), 1e-7) << "t = " << t;
    }
}

TEST(ModelProfile, BreakPointsAreTheManeuverEnds) {
  EXPECT_TRUE(Profile::constant(2.0).breakPoints().empty());
  EXPECT_EQ(kSlew.breakPoints(), (std::vector<double>{kStart_s, kStart_s + kDuration_s}));
  EXPECT_EQ(kDeploy.breakPoints(), (std::vector<double>{kStart_s, kStart_s + kDuration_s}));
  EXPECT_EQ(kRotation.breakPoints(), std::vector<double>{kStart_s});
}

TEST(ModelProfile, RegimeContinuesItsSegmentPastABreakPoint) {
  // An integrator step that overshoots the end of a deployment keeps the straight line.
  const double slope = (kDeploy.value1 - kDeploy.value0) / kDuration_s;
  const Regime during = Regime::of(kStart_s + 10);
  const double t_past = kStart_s + kDuration_s + 5;
  EXPECT_NEAR(kDeploy.value(t_past, during), kDeploy.value0 + slope * (t_past - kStart_s), 1e-12);
  EXPECT_DOUBLE_EQ(kDeploy.rate(t_past, during), slope);
  // ... and one that starts before the maneuver and steps into it stays at rest.
  const Regime before = Regime::of(kStart_s - 10);
  EXPECT_DOUBLE_EQ(kDeploy.value(kStart_s + 5, before), kDeploy.value0);
  EXPECT_DOUBLE_EQ(kDeploy.rate(kStart_s + 5, before), 0.0);
  // The default regime is the segment that contains t.
  EXPECT_DOUBLE_EQ(kDeploy.value(t_past), kDeploy.value1);
}

TEST(ModelProfile, ExtremesBoundTheProfileOverTheRun) {
  const Profile back = Profile::rotation(0.5, -0.01, 100.0);
  for (const Profile& p : {kSlew, kDeploy, kRotation, back, Profile::constant(-1.0), kSpinUp})
    for (double t_end : {50.0, 600.0, 3000.0}) {
      double lo = p.value(0.0), hi = lo;
      for (int i = 0; i <= 500; ++i) {
        const double t = t_end * i / 500;
        lo = std::min(lo, p.value(t));
        hi = std::max(hi, p.value(t));
      }
      EXPECT_GE(p.maxValue(t_end), hi - 1e-12);
      EXPECT_LE(p.minValue(t_end), lo + 1e-12);
      if (p.kind == model::ProfileKind::Rotation || p.kind == model::ProfileKind::SpinUp) {
        // The rotation's and spin-up's extremes are their ends: attained, not only bounds.
        EXPECT_NEAR(p.maxValue(t_end), hi, 1e-12);
        EXPECT_NEAR(p.minValue(t_end), lo, 1e-12);
      }
    }
}

TEST(ModelProfile, SpinUpFollowsTheClosedForms) {
  // During the ramp (tau = t - t0 in [0, T]): rate Os/T (tau - T/(2 pi) sin(2 pi tau/T)),
  // angle its integral Os/T (tau^2/2 + (T/(2 pi))^2 (cos(2 pi tau/T) - 1)), acceleration
  // Os/T (1 - cos(2 pi tau/T)) (the dual part of the rate). After it: Os, and the angle
  // grows from from + Os T/2 at Os. Before: at rest at `from`.
  using D = dynamics::Dual<double>;
  const double w = 2 * M_PI / kT;
  for (double t : {0.0, 1.0, 3.0, 4.5, 7.0, 10.5, 12.0, 17.9, 18.0, 18.1, 30.0, 100.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    double angle = kFrom, rate = 0, accel = 0;
    const double tau = t - kT0;
    if (tau > kT) {
      angle = kFrom + kOs * kT / 2 + kOs * (tau - kT);
      rate = kOs;
    } else if (tau >= 0) {
      angle = kFrom + kOs / kT * (tau * tau / 2 + (std::cos(w * tau) - 1) / (w * w));
      rate = kOs / kT * (tau - std::sin(w * tau) / w);
      accel = kOs / kT * (1 - std::cos(w * tau));
    }
    EXPECT_NEAR(kSpinUp.value(t), angle, 1e-13 * (1 + std::abs(angle)));
    EXPECT_NEAR(kSpinUp.rate(t), rate, 1e-13 * kOs);
    EXPECT_NEAR(kSpinUp.rate(D(t, 1.0)).b, accel, 1e-13 * kOs);
    EXPECT_NEAR(kSpinUp.value(D(t, 1.0)).b, rate, 1e-13 * kOs);
  }
  // The maneuver's landmarks: half the final rate and the peak acceleration 2 Os/T at mid-ramp,
  // the final rate at the end.
  EXPECT_NEAR(kSpinUp.rate(kT0 + kT / 2), kOs / 2, 1e-14 * kOs);
  EXPECT_NEAR(kSpinUp.rate(D(kT0 + kT / 2, 1.0)).b, 2 * kOs / kT, 1e-14 * kOs);
  EXPECT_NEAR(kSpinUp.rate(kT0 + kT), kOs, 1e-14 * kOs);
  EXPECT_EQ(kSpinUp.breakPoints(), (std::vector<double>{kT0, kT0 + kT}));
}

TEST(ModelProfile, SpinUpIsContinuousToTheAccelerationAtBothEnds) {
  // Angle, rate and acceleration: each segment's formula at the break point agrees with the
  // next one's (the one-sided limits), so the spin-up starts and ends without a jerk jump.
  using D = dynamics::Dual<double>;
  for (double tb : kSpinUp.breakPoints()) {
    SCOPED_TRACE("t = " + std::to_string(tb));
    const Regime before = Regime::of(tb - 0.5), after = Regime::of(tb + 0.5);
    EXPECT_NEAR(kSpinUp.value(tb, before), kSpinUp.value(tb, after), 1e-14 * kOs * kT);
    EXPECT_NEAR(kSpinUp.rate(tb, before), kSpinUp.rate(tb, after), 1e-14 * kOs);
    EXPECT_NEAR(kSpinUp.rate(D(tb, 1.0), before).b, 0.0, 1e-14 * kOs);
    EXPECT_NEAR(kSpinUp.rate(D(tb, 1.0), after).b, 0.0, 1e-14 * kOs);
  }
}

TEST(ModelProfile, SpinUpAngleDerivativeIsItsRateNumerically) {
  // Central differences of the angle against the rate. h = 1 ms: truncation h^2 |rate''| / 6
  // <= h^2 (Os/T) (2 pi/T)^2 / 6 ~ 1e-8 rad/s; round-off 1e-16 * 240 rad / 1e-3 s ~ 3e-11.
  const double h = 1e-3;
  for (double t = 0.37; t < 40.0; t += 0.731) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const double num = (kSpinUp.value(t + h) - kSpinUp.value(t - h)) / (2 * h);
    EXPECT_NEAR(num, kSpinUp.rate(t), 1e-7);
  }
  // The ramp's rate integrates to the angle gained, Os T/2 (Simpson).
  const int n = 600;
  const double step = kT / n;
  double integral = 0;
  for (int i = 0; i <= n; ++i)
    integral += ((i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2)) * kSpinUp.rate(kT0 + i * step);
  EXPECT_NEAR(integral * step / 3, kSpinUp.value(kT0 + kT) - kFrom, 1e-9 * kOs * kT);
  EXPECT_NEAR(kSpinUp.value(kT0 + kT) - kFrom, kOs * kT / 2, 1e-12 * kOs * kT);
}

void expectInvalid(const Profile& p, const std::string& expected) {
  try {
    p.validate("slew[2]");
    ADD_FAILURE() << "accepted; expected: " << expected;
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("slew[2]"), std::string::npos) << msg;
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
}

TEST(ModelProfile, ValidateRejectsInconsistentProfiles) {
  EXPECT_NO_THROW(kSlew.validate("slew"));
  EXPECT_NO_THROW(kRotation.validate("rotation"));
  expectInvalid(Profile::sinusoidal(0, 1, -60, 100), "before the run starts");
  expectInvalid(Profile::constantRate(0, 1, 0, 0), "ends before it starts");
  expectInvalid(Profile::sinusoidal(0, 1, 0, -5), "ends before it starts");
  expectInvalid(Profile::constant(std::nan("")), "finite");
  expectInvalid(Profile::rotation(0, INFINITY, 0), "finite");
  expectInvalid(Profile::spinUp(0, 1, 0, 0), "ends before it starts");
  expectInvalid(Profile::spinUp(0, INFINITY, 0, 10), "finite");
}

}  // namespace
}  // namespace dsdsa
