// The linear state-space model against closed forms, the AD linearization, the nonlinear
// model's own generalized-force route, and the gyroscopic frequencies of the stability report.
#include "analysis/state_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "analysis/stability.hpp"
#include "dynamics/equations.hpp"
#include "support/fixtures.hpp"

namespace dsdsa::analysis {
namespace {

model::State atRest(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  return {0.0, q, Eigen::VectorXd::Zero(sc.dof())};
}

// A rigid body at the reference orientation in a circular orbit: J q_ddot = tau, and with
// d/dt = n d/dtheta, q'' = tau / (J n^2) about each principal axis; nothing couples.
TEST(StateSpace, RigidBodyTorqueGainIsOneOverJnSquared) {
  const model::Spacecraft sc(testing::rigidBody(500, 600, 700));
  const StateSpace ss = stateSpace(sc, atRest(sc, Eigen::VectorXd::Zero(3)));
  const double n = sc.meanMotion();
  const Eigen::Vector3d J = sc.body().J_body_kgm2;
  ASSERT_EQ(ss.B.rows(), 6);
  ASSERT_EQ(ss.B.cols(), 3);
  EXPECT_TRUE(ss.B.topRows(3).isZero(0.0));
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      const double expected = i == k ? 1.0 / (J[i] * n * n) : 0.0;
      EXPECT_NEAR(ss.B(3 + i, k), expected, 1e-12 / (J.minCoeff() * n * n)) << i << k;
    }
  EXPECT_EQ(ss.states.front(), "yaw_rad");
  EXPECT_EQ(ss.states.back(), "pitch_rate_rad_per_rad");
  EXPECT_EQ(ss.inputs, (std::vector<std::string>{"torque_x_nm", "torque_y_nm", "torque_z_nm"}));
}

// A from central differences against [[0 I] [-M^-1 K, -M^-1 G]] from the AD linearization.
TEST(StateSpace, AAgreesWithTheAdLinearizationAtAnEquilibrium) {
  const model::SpacecraftDescription d = testing::testConfig1();
  const model::Spacecraft sc(d);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(sc.dof());
  const StateSpace ss = stateSpace(sc, atRest(sc, q));
  const Linearization lin = linearizeAtRest(sc, q);
  const int n = sc.dof();
  const Eigen::LLT<Eigen::MatrixXd> llt(lin.M);
  const Eigen::MatrixXd AK = -llt.solve(lin.K), AG = -llt.solve(lin.G);
  const double scale = std::max(AK.cwiseAbs().maxCoeff(), AG.cwiseAbs().maxCoeff());
  EXPECT_LT((ss.A.bottomLeftCorner(n, n) - AK).cwiseAbs().maxCoeff(), 1e-7 * scale);
  EXPECT_LT((ss.A.bottomRightCorner(n, n) - AG).cwiseAbs().maxCoeff(), 1e-7 * scale);
  EXPECT_TRUE(ss.A.topLeftCorner(n, n).isZero(0.0));
  EXPECT_TRUE(ss.A.topRightCorner(n, n).isIdentity(0.0));
}

// B against the nonlinear model driven through its own generalized-force hook: the change of
// the accelerations per unit torque, at a disturbed (non-equilibrium) attitude of the SFU.
TEST(StateSpace, BAgreesWithTheNonlinearGeneralizedForceRoute) {
  model::SpacecraftDescription d = testing::sfu('A');
  const model::Spacecraft sc(d);
  model::State s = atRest(sc, Eigen::VectorXd::Zero(sc.dof()));
  s.q.head(3) << 0.1, -0.05, 0.2;
  s.qd.head(3) << 0.01, 0.02, -0.03;
  s.theta = 0.3;
  const StateSpace ss = stateSpace(sc, s);
  const Eigen::MatrixXd S = bodyTorqueInfluence(sc, s.q);
  const Eigen::VectorXd base = dynamics::accelerations(sc, s);
  const int n = sc.dof();
  for (int k = 0; k < 3; ++k) {
    const double tau = 1e-3;  // N m; the accelerations are linear in Q, so any size does
    model::SpacecraftDescription driven = d;
    const Eigen::VectorXd Q = S.col(k) * tau;
    driven.generalized_force = [Q](double, const Eigen::VectorXd&, const Eigen::VectorXd&) {
      return Q;
    };
    const Eigen::VectorXd dq = (dynamics::accelerations(model::Spacecraft(driven), s) - base) / tau;
    const double scale = dq.cwiseAbs().maxCoeff();
    EXPECT_LT((ss.B.col(k).tail(n) - dq).cwiseAbs().maxCoeff(), 1e-7 * scale) << k;
  }
}

// The eigenvalues of A are the gyroscopic system's: cycles per orbit = |Im lambda| (lambda per
// rad of true anomaly, 2 pi rad an orbit).
TEST(StateSpace, EigenvaluesAreTheGyroscopicFrequencies) {
  for (const auto& d : {testing::testConfig1(), testing::sfu('A'), testing::rigidBody(500, 600, 700)}) {
    const model::Spacecraft sc(d);
    const std::optional<Equilibrium> e = refineEquilibrium(d, Eigen::VectorXd::Zero(sc.dof()));
    ASSERT_TRUE(e);
    model::SpacecraftDescription charted = d;
    charted.body.reference_orientation = e->chart;
    const model::Spacecraft sc2(charted);
    const StateSpace ss = stateSpace(sc2, atRest(sc2, e->q));
    const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(ss.A, false).eigenvalues();
    std::vector<double> f;
    for (int i = 0; i < lambda.size(); ++i)
      if (lambda[i].imag() > 0) f.push_back(lambda[i].imag());
    std::sort(f.begin(), f.end());
    const std::vector<double>& ref = e->stability.frequencies_cpo;
    ASSERT_EQ(f.size(), ref.size());
    for (size_t i = 0; i < f.size(); ++i) EXPECT_NEAR(f[i], ref[i], 1e-9 * std::max(1.0, ref[i])) << i;
  }
}

TEST(StateSpace, HingeTorquesAreInputsOfTheFreeSlews) {
  const model::Spacecraft sc(testing::testConfig1());
  const StateSpace ss =
      stateSpace(sc, atRest(sc, Eigen::VectorXd::Zero(sc.dof())), ControlInputs::BodyAndHingeTorques);
  ASSERT_EQ(ss.inputs.size(), 5u);
  EXPECT_EQ(ss.inputs[3], "hinge_alpha1_z_nm");
  // A hinge torque is internal: it turns the plate one way and the body the other, so the
  // plate's angular momentum about its axis is balanced by the body's (pitch responds too).
  EXPECT_NE(ss.B(ss.B.rows() / 2 + 3, 3), 0.0);
}

}  // namespace
}  // namespace dsdsa::analysis
