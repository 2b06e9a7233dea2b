// Modal viscous damping as a generalized force (docs/model.md section 3.7): the Jacobi
// integral falls at the rate of the dissipation computed from the modal rates, and a damped
// vibration decays at zeta omega.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/integrate.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

/// The Shuttle beam (four modes) in a circular orbit, gravity gradient on, with a damping
/// ratio per mode.
model::SpacecraftDescription dampedShuttle() {
  model::SpacecraftDescription d = testing::shuttle(0.3, 0.0);
  d.appendages[0].damping_ratio = {0.02, 0.05, 0.01, 0.1};
  return d;
}

model::State vibrating(const model::Spacecraft& sc) {
  model::State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q << 0.02, -0.01, 0.03, 0.2, 0.01, -0.15, 0.02;
  s.qd[0] = 0.01;
  return s;
}

TEST(Damping, UndampedSpacecraftHasNoForce) {
  const model::Spacecraft sc(testing::shuttle(0.3, 0.0));
  EXPECT_FALSE(dynamics::hasGeneralizedForces(sc));
  EXPECT_EQ(dynamics::modalDampingForce(sc, vibrating(sc)).norm(), 0.0);
}

TEST(Damping, ForceIsTwoZetaOmegaModalMassRate) {
  const model::Spacecraft sc(dampedShuttle());
  ASSERT_TRUE(dynamics::hasModalDamping(sc));
  model::State s = vibrating(sc);
  s.qd.tail(4) << 30.0, -20.0, 10.0, 5.0;  // m per rad of true anomaly
  const Eigen::VectorXd Q = dynamics::modalDampingForce(sc, s);
  const Eigen::VectorXd w = dynamics::clampedModalFrequencies(sc, 0, 33.0);
  const Eigen::VectorXd zeta =
      Eigen::Map<const Eigen::VectorXd>(sc.appendages()[0].damping_ratio.data(), 4);
  // The modal mass is the kinetic energy's coefficient of the mode's rate: the diagonal of
  // the physical mass matrix M / nu, up to the shift of the centre of mass (the beam is
  // 129 kg of 79,839).
  const Eigen::MatrixXd M = dynamics::equationsOfMotion(sc, s).M;
  for (int j = 0; j < 4; ++j) {
    const double rate_m_per_s = s.qd[3 + j] * sc.meanMotion();
    EXPECT_NEAR(Q[3 + j], -2.0 * zeta[j] * w[j] * M(3 + j, 3 + j) * rate_m_per_s,
                3e-3 * std::abs(Q[3 + j]))
        << j;
  }
  EXPECT_EQ(Q.head(3).norm(), 0.0);
}

/// dH/dtheta by the five-point central difference of H along the run equals q' . Q / n^2 (the
/// normalised Jacobi integral of docs/model.md section 6.3; circular orbit, nothing
/// prescribed). The beam's second modes vibrate at ~180 rad per rad of true anomaly: the
/// stencil's h = 2e-4 resolves them (truncation ~ (2 w h)^4 / 30 ~ 1e-6).
TEST(Damping, JacobiIntegralFallsAtTheDissipationRate) {
  const model::Spacecraft sc(dampedShuttle());
  const double h = 2e-4;  // rad of true anomaly
  std::vector<double> thetas = {0.0};
  for (int k = 0; k <= 6; ++k)
    for (int o = -2; o <= 2; ++o) thetas.push_back(0.05 + 0.2 * k + o * h);
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Rkf78;
  opt.rtol = 1e-13;
  opt.atol = 1e-14;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, vibrating(sc), thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  ASSERT_EQ(r.samples.size(), thetas.size());
  const double n = sc.meanMotion();
  for (size_t k = 1; k + 4 < r.samples.size(); k += 5) {
    auto H = [&](size_t i) { return dynamics::jacobiIntegral(sc, r.samples[k + i]); };
    const double dH = (8 * (H(3) - H(1)) - (H(4) - H(0))) / (12 * h);
    const model::State& mid = r.samples[k + 2];
    const double dissipation = mid.qd.dot(dynamics::modalDampingForce(sc, mid)) / (n * n);
    ASSERT_LT(dissipation, 0.0);
    EXPECT_NEAR(dH, dissipation, 5e-5 * std::abs(dissipation)) << "theta " << mid.theta;
  }
}

/// A beam on a massive body (no coupling to speak of), gravity gradient off: the modal
/// coordinate's peaks decay as exp(-zeta omega t), omega the clamped frequency.
TEST(Damping, VibrationDecaysAtZetaOmega) {
  model::SpacecraftDescription d = testing::rigidBody(1e8, 1e8, 1e8);
  d.body.mass_kg = 1e6;
  d.gravity_gradient = false;
  model::Appendage a;
  a.name = "beam";
  a.mass_kg = 10;
  a.length_m = 10;
  a.ei_x_nm2 = a.ei_y_nm2 = 1000;
  a.modes_x = 1;
  a.length = model::Profile::constant(10);
  a.damping_ratio = {0.02};
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  const double w = dynamics::clampedModalFrequencies(sc, 0, 10.0)[0];  // [rad/s]
  const double n = sc.meanMotion();
  const double w_theta = w / n;  // per rad of true anomaly
  const double period = 2 * M_PI / (w_theta * std::sqrt(1 - 0.02 * 0.02));
  model::State s0;
  s0.q = Eigen::VectorXd::Zero(4);
  s0.qd = Eigen::VectorXd::Zero(4);
  s0.q[3] = 0.1;
  std::vector<double> thetas;
  for (int k = 0; k <= 40 * 200; ++k) thetas.push_back(k * period / 200);
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Dopri5;
  opt.rtol = 1e-11;
  opt.atol = 1e-14;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  // Peaks by a parabola through each local maximum and its neighbours.
  std::vector<std::pair<double, double>> peaks;  // (theta, value)
  for (size_t k = 1; k + 1 < r.samples.size(); ++k) {
    const double a0 = r.samples[k - 1].q[3], a1 = r.samples[k].q[3], a2 = r.samples[k + 1].q[3];
    if (!(a1 > a0 && a1 >= a2)) continue;
    const double den = a0 - 2 * a1 + a2;
    const double x = 0.5 * (a0 - a2) / den;
    peaks.push_back({r.samples[k].theta + x * period / 200, a1 - 0.25 * (a0 - a2) * x});
  }
  ASSERT_GE(peaks.size(), 30u);
  const auto& p1 = peaks[2];
  const auto& p2 = peaks[peaks.size() - 2];
  const double decay_per_s = std::log(p1.second / p2.second) / ((p2.first - p1.first) / n);
  EXPECT_NEAR(decay_per_s, 0.02 * w, 1e-3 * 0.02 * w);
  // The logarithmic decrement per cycle: 2 pi zeta / sqrt(1 - zeta^2).
  const double cycles = static_cast<double>(peaks.size() - 4);
  EXPECT_NEAR(std::log(p1.second / p2.second) / cycles, 2 * M_PI * 0.02 / std::sqrt(1 - 4e-4),
              1e-3 * 2 * M_PI * 0.02);
}

TEST(Damping, ValidationNamesTheKey) {
  model::SpacecraftDescription d = dampedShuttle();
  d.appendages[0].damping_ratio = {0.1, 0.2};
  try {
    const model::Spacecraft sc(d);
    FAIL() << "two ratios for four modes accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("appendage[1].damping_ratio"), std::string::npos)
        << e.what();
  }
  d.appendages[0].damping_ratio = {0.1, -0.2, 0.0, 0.0};
  EXPECT_THROW(model::Spacecraft{d}, InputError);
}

}  // namespace
}  // namespace dsdsa
