// The reference orientation of the central body (docs/model.md section 1, A = A_s A_B) and the
// generalized-force hook.
#include <gtest/gtest.h>

#include "analysis/linearize.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

State at(const model::Spacecraft& sc, double yaw, double roll, double pitch) {
  State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q.head(3) << yaw, roll, pitch;
  return s;
}

// Orientation (f) of Chapter 4 (x0 +Z, y0 +Y, z0 -X) is roll = -90 deg in plain Bryant
// angles: singular there, regular in the chart A_s = that orientation, where the
// equivalent potential and the orientation matrix are the same.
TEST(DynamicsReference, SingularOrientationIsRegularInItsOwnChart) {
  auto plain = testing::testConfig1();
  const model::Spacecraft sc_plain(plain);
  EXPECT_THROW(dynamics::accelerations(sc_plain, at(sc_plain, 0, -90 * kDeg, 0)), EvaluationError);

  auto charted = plain;
  Eigen::Matrix3d As;  // rows: body axes in orbital components (orbital -> body)
  As << 0, 0, 1, 0, 1, 0, -1, 0, 0;
  charted.body.reference_orientation = As;
  const model::Spacecraft sc(charted);
  const State s = at(sc, 0, 0, 0);
  EXPECT_NO_THROW(dynamics::accelerations(sc, s));
  EXPECT_LT((dynamics::orbitalToBody(sc, s.q) - As).cwiseAbs().maxCoeff(), 1e-15);
  // Near the singularity the plain chart agrees with the regular one.
  const State near = at(sc_plain, 0, -90 * kDeg + 1e-3, 0);
  const double Ve_plain = -dynamics::lagrangianValue(sc_plain, near);
  const State near_c = at(sc, 0, 1e-3, 0);  // the same orientation offset, about y0
  EXPECT_NEAR(-dynamics::lagrangianValue(sc, near_c), Ve_plain, 1e-9 * std::abs(Ve_plain));
}

// Any orientation described as A_s A_B: the Lagrangian depends only on A, so with the
// roles of A_s and the angles exchanged the value is the same.
TEST(DynamicsReference, LagrangianDependsOnlyOnTheOrientation) {
  auto d = testing::sfu('B');
  const model::Spacecraft sc_plain(d);
  const State s = at(sc_plain, 0.3, -0.2, 0.5);
  auto d2 = d;
  d2.body.reference_orientation = dynamics::orbitalToBody(sc_plain, s.q);
  const model::Spacecraft sc(d2);
  const State s0 = at(sc, 0, 0, 0);
  EXPECT_NEAR(dynamics::lagrangianValue(sc, s0), dynamics::lagrangianValue(sc_plain, s),
              1e-12 * std::abs(dynamics::lagrangianValue(sc_plain, s)));
  EXPECT_LT(
      (dynamics::systemInertia_body(sc, s0) - dynamics::systemInertia_body(sc_plain, s)).norm(),
      1e-9);
}

// The generalized-force hook: a pitch torque tau on a rigid body at rest in its
// equilibrium gives J3 d2psi/dt2 = tau, i.e. psi'' = tau / (J3 theta_dot^2) =
// tau / (n^2 nu^2 J3) (thesis GENFOR); in an elliptic orbit nu varies: perigee and apogee.
TEST(DynamicsForce, PitchTorqueGivesItsAcceleration) {
  const double J3 = 700, tau = 1e-3, e = 0.1;
  auto d = testing::rigidBody(300, 500, J3, e);
  d.generalized_force = [tau](double, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(q.size());
    Q[2] = tau;
    return Q;
  };
  const model::Spacecraft sc(d);
  auto free = d;
  free.generalized_force = {};
  const model::Spacecraft sc_free(free);
  const double n = sc.meanMotion();
  for (double theta : {0.0, M_PI}) {
    State s = at(sc, 0, 0, 0);
    s.theta = theta;
    const double nu = std::pow(1 + e * std::cos(theta), 2) / std::pow(1 - e * e, 1.5);
    const double extra = dynamics::accelerations(sc, s)[2] - dynamics::accelerations(sc_free, s)[2];
    EXPECT_NEAR(extra, tau / (n * n * nu * nu * J3), 1e-9 * tau / (n * n * J3));
  }
}

}  // namespace
}  // namespace dsdsa
