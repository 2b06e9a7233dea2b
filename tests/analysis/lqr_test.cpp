// The lqr control law (docs/model.md section 3.7): SLICOT SB02OD's Riccati solution, its
// closed-loop eigenvalues against Eigen's of A - B K, and the linear closed loop against the
// nonlinear simulation for a small disturbance.
#include "analysis/lqr.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <unsupported/Eigen/MatrixFunctions>

#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/integrate.hpp"
#include "io/spacecraft_file.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

model::ControlSpec lqr(double q_angle, double q_rate, double r_torque, double q_modal = 0.0) {
  model::ControlSpec c;
  c.law = model::ControlLaw::Lqr;
  c.q_angle = q_angle;
  c.q_rate = q_rate;
  c.r_torque = r_torque;
  c.q_modal = q_modal;
  return c;
}

model::State rest(int n) {
  model::State s;
  s.q = Eigen::VectorXd::Zero(n);
  s.qd = Eigen::VectorXd::Zero(n);
  return s;
}

std::vector<std::complex<double>> sorted(const Eigen::VectorXcd& v) {
  std::vector<std::complex<double>> out(v.data(), v.data() + v.size());
  std::ranges::sort(out, [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return out;
}

void expectGoodDesign(const analysis::LqrDesign& d) {
  const Eigen::MatrixXd& A = d.model.A;
  const Eigen::MatrixXd& B = d.model.B;
  const Eigen::MatrixXd& X = d.riccati.X;
  const Eigen::MatrixXd residual =
      A.transpose() * X + X * A - X * B * d.R.inverse() * B.transpose() * X + d.Q;
  const double scale = (A.transpose() * X).norm() + d.Q.norm();
  EXPECT_LT(residual.norm(), 1e-9 * scale);
  const Eigen::MatrixXd Acl = A - B * d.K;
  const Eigen::VectorXcd eigen = Acl.eigenvalues();
  const auto a = sorted(eigen), b = sorted(d.riccati.closed_loop_eigenvalues);
  ASSERT_EQ(a.size(), b.size());
  double largest = 0;
  for (const auto& z : a) largest = std::max(largest, std::abs(z));
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(a[i].real(), 0.0) << "closed-loop eigenvalue " << a[i];
    EXPECT_LT(std::abs(a[i] - b[i]), 1e-8 * largest) << a[i] << " vs SLICOT " << b[i];
  }
  // X symmetric positive semidefinite.
  EXPECT_LT((X - X.transpose()).norm(), 1e-12 * X.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(X).eigenvalues().minCoeff(),
            -1e-9 * X.norm());
}

TEST(Lqr, RigidSfuBodyRiccatiAndClosedLoopEigenvalues) {
  model::SpacecraftDescription d = testing::rigidBody(4250, 9290, 11150);
  d.control = lqr(1.0, 1.0, 1.0);
  const model::Spacecraft sc(d);
  expectGoodDesign(analysis::designLqr(sc, rest(3)));
}

TEST(Lqr, FlexibleShuttleWithDampedModes) {
  model::SpacecraftDescription d = testing::shuttle(0.3, 0.0);
  d.appendages[0].damping_ratio = {0.01, 0.01, 0.01, 0.01};
  d.control = lqr(1.0, 1.0, 1e-2, 1.0);
  const model::Spacecraft sc(d);
  expectGoodDesign(analysis::designLqr(sc, rest(7)));
}

/// The undamped, Lagrange-stable libration of a rigid body with every weight zero: its
/// imaginary-axis eigenvalues are unseen by the cost, and no stabilizing solution exists.
TEST(Lqr, UnweightedUndampedLibrationHasNoStabilizingSolution) {
  model::SpacecraftDescription d = testing::rigidBody(4250, 9290, 11150);
  d.control = lqr(0.0, 0.0, 1.0);
  const model::Spacecraft sc(d);
  try {
    analysis::designLqr(sc, rest(3));
    FAIL() << "a design without a stabilizing solution was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no stabilizing"), std::string::npos) << e.what();
  }
}

/// A small disturbance (0.2 deg on each angle): the nonlinear closed loop follows
/// x(theta) = exp((A - B K) theta) x0 to second order in the disturbance.
TEST(Lqr, LinearAndNonlinearClosedLoopsAgree) {
  model::SpacecraftDescription d = testing::rigidBody(4250, 9290, 11150);
  d.control = lqr(1.0, 1.0, 1.0);
  d.control->reference_rad = {0.0, 0.0, 0.0};
  analysis::fillLqrGain(d, rest(3));
  const model::Spacecraft sc(d);
  const analysis::LqrDesign design = analysis::designLqr(sc, rest(3));
  EXPECT_LT((design.K - d.control->lqr_gain).norm(), 1e-12 * design.K.norm());
  model::State s0 = rest(3);
  const double a = 0.2 * testing::kDeg;
  s0.q << a, -a, a;
  std::vector<double> thetas;
  for (int k = 0; k <= 20; ++k) thetas.push_back(0.05 * k);
  dynamics::IntegratorOptions opt;
  opt.method = dynamics::Method::Dopri5;
  opt.rtol = 1e-12;
  opt.atol = 1e-15;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, thetas, opt);
  ASSERT_EQ(r.samples.size(), thetas.size());
  const Eigen::MatrixXd Acl = design.model.A - design.model.B * design.K;
  Eigen::VectorXd x0(6);
  x0 << s0.q, s0.qd;
  double worst = 0, moved = 0;
  for (size_t k = 0; k < thetas.size(); ++k) {
    const Eigen::VectorXd x = (Acl * thetas[k]).exp() * x0;
    Eigen::VectorXd xs(6);
    xs << r.samples[k].q, r.samples[k].qd;
    worst = std::max(worst, (x - xs).head(3).cwiseAbs().maxCoeff());
    moved = std::max(moved, (x - x0).head(3).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(moved, 0.5 * a);   // the loop does act over the span
  EXPECT_LT(worst, 1e-2 * a);  // second order: a^2 ~ 1e-5 rad
}

TEST(Lqr, TheFileReaderDesignsTheGain) {
  const std::string text = R"(
[orbit]
eccentricity = 0.0
period_min = 90.0
[central_body]
mass_kg = 1000.0
j1_kgm2 = 800.0
j2_kgm2 = 900.0
j3_kgm2 = 1000.0
[control]
law = "lqr"
q_angle = 2.0
q_rate = 1.0
r_torque = 0.5
pitch_deg = 3.0
)";
  const io::SpacecraftFile f = io::parseSpacecraftFile(text, "lqr.toml");
  ASSERT_TRUE(f.description.control);
  const model::ControlSpec& c = *f.description.control;
  ASSERT_EQ(c.lqr_gain.rows(), 3);
  ASSERT_EQ(c.lqr_gain.cols(), 6);
  EXPECT_NEAR(c.lqr_reference_state[2], 3.0 * testing::kDeg, 1e-15);
  // At the reference the torque is zero; off it, it pushes back.
  model::State s = rest(3);
  s.q[2] = 3.0 * testing::kDeg;
  EXPECT_LT(dynamics::equationsOfMotion(*f.spacecraft, s).control_torque_nm.norm(), 1e-15);
  s.q[2] = 4.0 * testing::kDeg;
  EXPECT_LT(dynamics::equationsOfMotion(*f.spacecraft, s).control_torque_nm.z(), 0.0);
}

}  // namespace
}  // namespace dsdsa
