// Geometric (stress) stiffening (docs/model.md section 2.3; issue 19): the spin-up benchmark
// of Kane, Ryan and Banerjee (1987) against the planar consistent model derived here, the
// divergence of the thesis' model in the same run, and the Jacobi integral with the
// shortening in the kinematics.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "dynamics/integrate.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;

// The benchmark: a 10 m beam, rhoA 1.2 kg/m, EI 14000 N m^2, three modes in the plane of
// rotation, spun to 6 rad/s in 15 s with the rate Omega(t) = Os/T (t - T/(2 pi) sin(2 pi t/T)).
constexpr double kL = 10.0, kRhoA = 1.2, kEI = 14000.0, kOs = 6.0, kT = 15.0;
constexpr int kModes = 3;
// The orbit only sets the scale of the true anomaly (gravity off): n = 0.1 rad/s.
constexpr double kMeanMotion = 0.1;
// The hub: inertia and mass so large that the beam does not move it (its rotation is the one
// the torque J Omega' gives it, to 1e-9).
constexpr double kHubJ = 1e12, kHubMass = 1e9;

double spinRate(double t) {
  if (t >= kT) return kOs;
  return kOs / kT * (t - kT / (2 * M_PI) * std::sin(2 * M_PI * t / kT));
}
double spinAcceleration(double t) {
  if (t >= kT) return 0.0;
  return kOs / kT * (1.0 - std::cos(2 * M_PI * t / kT));
}

// ---- The planar consistent model, derived independently of libcore -------------------
// Cantilever modes phi_j(xi) = cosh k xi - cos k xi - s (sinh k xi - sin k xi), roots of
// 1 + cosh k cos k = 0 by Newton's method; int phi_i phi_j = delta_ij.
struct Cantilever {
  double k, s;
  double d1(double x) const {
    return k * (std::sinh(k * x) + std::sin(k * x) - s * (std::cosh(k * x) - std::cos(k * x)));
  }
  double d0(double x) const {
    return std::cosh(k * x) - std::cos(k * x) - s * (std::sinh(k * x) - std::sin(k * x));
  }
  double d2(double x) const {
    return k * k * (std::cosh(k * x) + std::cos(k * x) - s * (std::sinh(k * x) + std::sin(k * x)));
  }
};

Cantilever cantilever(int j) {
  double k = (j - 0.5) * M_PI;  // close to the root for j >= 2; the first is near 1.875
  if (j == 1) k = 1.875;
  for (int it = 0; it < 50; ++it)
    k -= (1 + std::cosh(k) * std::cos(k)) /
         (std::sinh(k) * std::cos(k) - std::cosh(k) * std::sin(k));
  return {k, (std::cosh(k) + std::cos(k)) / (std::sinh(k) + std::sin(k))};
}

template <class F>
double integrate01(F f) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, 1.0, 15, 1e-15);
}

/// M q'' + (K + Omega^2 (K_G - M)) q = -Omega' b for the in-plane modes of a beam clamped
/// at the spin axis, from T = 1/2 int rhoA |v|^2 with the axial shortening to second order:
/// M = rhoA L delta, K = EI/L^3 int phi'' phi'', b = rhoA L^2 int xi phi,
/// K_G = rhoA L int (1 - xi^2)/2 phi_i' phi_j' (primes d/dxi).
struct PlanarConsistent {
  Eigen::MatrixXd M, K, KG;
  Eigen::VectorXd b, tip;
  explicit PlanarConsistent(int n) : M(n, n), K(n, n), KG(n, n), b(n), tip(n) {
    std::vector<Cantilever> c;
    for (int j = 1; j <= n; ++j) c.push_back(cantilever(j));
    for (int i = 0; i < n; ++i) {
      b[i] = kRhoA * kL * kL * integrate01([&](double x) { return x * c[i].d0(x); });
      tip[i] = c[i].d0(1.0);
      for (int j = 0; j < n; ++j) {
        M(i, j) = kRhoA * kL * integrate01([&](double x) { return c[i].d0(x) * c[j].d0(x); });
        K(i, j) =
            kEI / std::pow(kL, 3) * integrate01([&](double x) { return c[i].d2(x) * c[j].d2(x); });
        KG(i, j) = kRhoA * kL * integrate01([&](double x) {
                     return 0.5 * (1 - x * x) * c[i].d1(x) * c[j].d1(x);
                   });
      }
    }
  }
};

/// Tip deflection [m] of the planar consistent model at the times `t` (Boost.Odeint).
std::vector<double> consistentTip(const std::vector<double>& t) {
  const PlanarConsistent pc(kModes);
  const Eigen::MatrixXd Minv = pc.M.inverse();
  using Vec = std::vector<double>;
  auto rhs = [&](const Vec& x, Vec& dx, double time) {
    const double w = spinRate(time), wd = spinAcceleration(time);
    Eigen::Map<const Eigen::VectorXd> q(x.data(), kModes), qd(x.data() + kModes, kModes);
    const Eigen::VectorXd qdd = Minv * (-wd * pc.b - (pc.K + w * w * (pc.KG - pc.M)) * q);
    for (int i = 0; i < kModes; ++i) {
      dx[i] = qd[i];
      dx[kModes + i] = qdd[i];
    }
  };
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<Vec>());
  Vec x(2 * kModes, 0.0);
  std::vector<double> tip;
  odeint::integrate_times(stepper, rhs, x, t.begin(), t.end(), 1e-3, [&](const Vec& s, double) {
    double d = 0;
    for (int i = 0; i < kModes; ++i) d += pc.tip[i] * s[i];
    tip.push_back(d);
  });
  return tip;
}

// ---- The same run in the general model -------------------------------------------------
/// A hub of huge inertia spun about z0 by the torque J Omega'(t) (the generalized force on
/// pitch), gravity off; the beam from the hub's centre along x0, deflecting along y0
/// (x_i = +y0), in kModes modes.
model::SpacecraftDescription spinUp(bool stiffening) {
  model::SpacecraftDescription d = testing::rigidBody(kHubJ, kHubJ, kHubJ);
  d.body.mass_kg = kHubMass;
  d.gravity_gradient = false;
  d.orbit.period_s = 2 * M_PI / kMeanMotion;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = kRhoA * kL;
  a.length_m = kL;
  a.length = model::Profile::constant(kL);
  a.ei_x_nm2 = a.ei_y_nm2 = kEI;
  a.modes_x = kModes;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.geometric_stiffening = stiffening;
  d.appendages.push_back(a);
  d.generalized_force = [](double theta, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(q.size());
    Q[2] = kHubJ * spinAcceleration(theta / kMeanMotion);  // circular orbit from theta = 0
    return Q;
  };
  return d;
}

struct SpinRun {
  std::vector<double> t_s, tip_m, hub_rate;
  bool stopped = false;
};

SpinRun runGeneral(bool stiffening, const std::vector<double>& t) {
  const model::Spacecraft sc(spinUp(stiffening));
  State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  s0.qd[2] = -1.0;  // pitch' = -1 per rad: the hub at rest in inertial space
  std::vector<double> thetas;
  for (double ti : t) thetas.push_back(kMeanMotion * ti);
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Rkf78;
  opt.rtol = 1e-10;
  opt.atol = 1e-11;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, opt);
  SpinRun out;
  out.stopped = r.stopped;
  for (const State& s : r.samples) {
    out.t_s.push_back(s.theta / kMeanMotion);
    out.tip_m.push_back(dynamics::tipDeflection_appendage(sc, s, 0)[0]);
    out.hub_rate.push_back((s.qd[2] + 1.0) * kMeanMotion);
  }
  return out;
}

std::vector<double> times(double end_s, int count) {
  std::vector<double> t;
  for (int k = 0; k <= count; ++k) t.push_back(end_s * k / count);
  return t;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

TEST(DynamicsStiffening, PlanarConsistentModelHasTheKnownCentrifugalStiffness) {
  // The consistent model's own check: K_G of a rotating cantilever for the first mode,
  // rhoA L int (1 - xi^2)/2 phi_1'^2 = 1.1933 rhoA L (Southwell's coefficient, with
  // the softening -M it gives the first in-plane mode omega^2 = omega_0^2 + 0.1933 Omega^2).
  const PlanarConsistent pc(1);
  EXPECT_NEAR(pc.KG(0, 0) / (kRhoA * kL), 1.1933, 5e-4);
  EXPECT_NEAR(pc.M(0, 0) / (kRhoA * kL), 1.0, 1e-12);
}

TEST(DynamicsStiffening, SpinUpMatchesThePlanarConsistentModel) {
  const std::vector<double> t = times(25.0, 250);
  const SpinRun run = runGeneral(true, t);
  ASSERT_FALSE(run.stopped);
  ASSERT_EQ(run.tip_m.size(), t.size());
  const std::vector<double> ref = consistentTip(t);
  ASSERT_EQ(ref.size(), t.size());
  double diff = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    EXPECT_NEAR(run.hub_rate[k], spinRate(t[k]), 1e-6) << "the hub follows the spin-up";
    diff = std::max(diff, std::abs(run.tip_m[k] - ref[k]));
  }
  const double peak = maxAbs(ref);
  // Bounded: the tip lags by a few tenths of a metre and comes back.
  EXPECT_GT(peak, 0.1);
  EXPECT_LT(maxAbs(run.tip_m), 1.0);
  // The general model keeps the terms of higher order in the deflection that the linear
  // consistent model drops (Coriolis of the shortening rate, the shortening's own inertia);
  // at |u|/L of a few percent they are below a percent of the peak deflection (measured:
  // 1.6 mm of a 0.574 m peak).
  EXPECT_LT(diff, 0.01 * peak) << "max |tip - consistent| " << diff << " m of peak " << peak;
}

TEST(DynamicsStiffening, WithoutStiffeningTheSpinUpDiverges) {
  // Past the first cantilever frequency (3.8 rad/s) Omega^2 M exceeds K: the thesis'
  // model has no restoring force and the tip runs away.
  const std::vector<double> t = times(25.0, 250);
  const SpinRun run = runGeneral(false, t);
  const double reached = maxAbs(run.tip_m);
  EXPECT_TRUE(run.stopped || reached > 5.0) << "max |tip| " << reached << " m";
}

TEST(DynamicsStiffening, JacobiIntegralIsConservedWithStiffening) {
  // Circular orbit, gravity gradient on, nothing prescribed: a soft beam at 45 deg in the
  // orbit plane, both directions excited, with a free slew; H = T2 - T0 + V is constant.
  model::SpacecraftDescription d = testing::shuttle(0.0, 0.0);
  model::Appendage& a = d.appendages[0];
  a.geometric_stiffening = true;
  a.ei_x_nm2 = a.ei_y_nm2 = 50.0;
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, 0).normalized());
  a.hinge_body_m = {2.0, 0.0, 0.0};
  a.slew[1].mode = model::AxisMode::Free;
  const model::Spacecraft sc(d);
  State s0;
  s0.q = Eigen::VectorXd::Zero(sc.dof());
  s0.qd = Eigen::VectorXd::Zero(sc.dof());
  const model::CoordinateLayout& lay = sc.layout();
  s0.q[lay.indexOf("pitch")] = 0.1;
  s0.q[lay.indexOf("u1_x1")] = 1.5;
  s0.q[lay.indexOf("u1_y1")] = -1.0;
  s0.q[lay.indexOf("u1_x2")] = 0.2;
  s0.qd[lay.indexOf("u1_y2")] = 0.5;
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  opt.method = dynamics::Method::Dopri5;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, times(M_PI, 20), opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  const double H0 = dynamics::jacobiIntegral(sc, s0);
  double drift = 0;
  for (const State& s : r.samples)
    drift = std::max(drift, std::abs(dynamics::jacobiIntegral(sc, s) - H0) / std::abs(H0));
  EXPECT_LT(drift, 1e-9);
  // The shortening is in the equations: the same state without it has another H.
  d.appendages[0].geometric_stiffening = false;
  const double H_off = dynamics::jacobiIntegral(model::Spacecraft(d), s0);
  EXPECT_GT(std::abs(H_off - H0), 1e-6 * std::abs(H0));
}

}  // namespace
}  // namespace dsdsa
