// The equations of motion from the appendage moments (assembled.hpp, the route the
// integrator uses) against the same equations summed point by point over the material
// (kinematics.hpp): two computations of M, f, the momenta and L that must agree to
// round-off at random states, for every kind of appendage and motion.
#include <gtest/gtest.h>

#include <random>

#include "dynamics/equations.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

State randomState(const model::Spacecraft& sc, std::mt19937& rng, double u_scale) {
  std::uniform_real_distribution<double> u(-1, 1);
  State s;
  s.theta = 0.1 + 0.8 * (u(rng) + 1.0) / 2.0;
  s.q.resize(sc.dof());
  s.qd.resize(sc.dof());
  for (int i = 0; i < sc.dof(); ++i) {
    const bool modal = sc.layout().names[i][0] == 'u';
    s.q[i] = (modal ? u_scale : 0.6) * u(rng);
    s.qd[i] = (modal ? 50 * u_scale : 0.6) * u(rng);
  }
  return s;
}

double maxAbs(const Eigen::MatrixXd& x) { return x.cwiseAbs().maxCoeff(); }

void expectSameEquations(const model::SpacecraftDescription& d, double u_scale);

/// The same with the geometric stiffening of every appendage on (docs/model.md section 2.3):
/// the shortening's terms by moments against the shortened points.
void expectSameEquationsStiffened(model::SpacecraftDescription d, double u_scale) {
  for (model::Appendage& a : d.appendages) a.geometric_stiffening = true;
  SCOPED_TRACE("geometric stiffening on");
  expectSameEquations(d, u_scale);
}

void expectSameEquations(const model::SpacecraftDescription& d, double u_scale) {
  const model::Spacecraft sc(d);
  std::mt19937 rng(23);
  for (int trial = 0; trial < 6; ++trial) {
    const State s = randomState(sc, rng, u_scale);
    const dynamics::Equations a = dynamics::equationsOfMotion(sc, s);
    const dynamics::Equations p = dynamics::equationsOfMotionPointwise(sc, s);
    SCOPED_TRACE("trial " + std::to_string(trial));
    EXPECT_NEAR(a.lagrangian, p.lagrangian, 1e-12 * std::abs(p.lagrangian));
    EXPECT_NEAR(a.lagrangian, dynamics::lagrangianValue(sc, s), 1e-12 * std::abs(p.lagrangian));
    EXPECT_LE(maxAbs(a.M - p.M), 1e-12 * maxAbs(p.M)) << "assembled\n"
                                                      << a.M << "\npointwise\n"
                                                      << p.M;
    EXPECT_LE(maxAbs(a.f - p.f), 1e-11 * maxAbs(p.f))
        << "assembled " << a.f.transpose() << "\npointwise " << p.f.transpose();
    EXPECT_LE(maxAbs(a.momentum - p.momentum), 1e-12 * maxAbs(p.momentum));
  }
}

TEST(DynamicsAssembled, RigidBodyHasNoAppendageTerms) {
  expectSameEquations(testing::rigidBody(300, 500, 700, 0.1), 0.0);
}

TEST(DynamicsAssembled, BeamDeployingWithSlewOnEveryAxis) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
  model::Appendage& a = d.appendages[0];
  a.hinge_body_m = {1.0, -2.0, 3.0};
  a.length = model::Profile::constantRate(3, 33, 0, 45 * 60);
  a.slew[0].mode = model::AxisMode::Prescribed;
  a.slew[0].profile = model::Profile::sinusoidal(0, 90 * kDeg, 60, 30 * 60);
  a.slew[1].mode = model::AxisMode::Free;
  a.slew[2].mode = model::AxisMode::Free;
  expectSameEquations(d, 0.3);
  expectSameEquationsStiffened(d, 0.3);
}

TEST(DynamicsAssembled, RigidPlatesDeployingAndSlewing) {
  model::SpacecraftDescription d = testing::sfu('B', 10.0);
  for (model::Appendage& a : d.appendages) {
    a.length = model::Profile::constantRate(1, 10, 0, 15 * 60);
    a.slew[1].mode = model::AxisMode::Prescribed;
    a.slew[1].profile = model::Profile::sinusoidal(-30 * kDeg, 30 * kDeg, 0, 15 * 60);
    a.slew[2].mode = model::AxisMode::Free;
  }
  d.orbit.eccentricity = 0.2;
  expectSameEquations(d, 0.05);
  expectSameEquationsStiffened(d, 0.05);
}

TEST(DynamicsAssembled, PlatesWithWidthModesAndDiamondPlanform) {
  model::SpacecraftDescription d = testing::sfu('A', 10.0);
  d.appendages[0].plate_modes = {{1, 0}, {1, 1}, {2, 2}};
  d.appendages[0].length = model::Profile::constantRate(2, 10, 0, 15 * 60);
  d.appendages[1].planform = model::Planform::Diamond;
  d.appendages[1].plate_modes = {{1, 0}, {2, 1}};
  d.appendages[1].slew[0].mode = model::AxisMode::Free;
  expectSameEquations(d, 0.05);
  expectSameEquationsStiffened(d, 0.05);
}

TEST(DynamicsAssembled, ManyAppendagesAtOnce) {
  model::SpacecraftDescription d = testing::testConfig1();
  model::SpacecraftDescription shuttle = testing::shuttle(20 * kDeg);
  model::Appendage beam = shuttle.appendages[0];
  beam.modes_x = 3;
  beam.modes_y = 1;
  beam.hinge_body_m = {0.0, 1.5, -0.5};
  beam.length = model::Profile::constantRate(10, 33, 0, 20 * 60);
  beam.slew[2].mode = model::AxisMode::Prescribed;
  beam.slew[2].profile = model::Profile::sinusoidal(0, 60 * kDeg, 0, 25 * 60);
  d.appendages.push_back(beam);
  d.orbit.eccentricity = 0.05;
  expectSameEquations(d, 0.2);
  expectSameEquationsStiffened(d, 0.2);
}

/// The body's attitude is one tape operation with a path of its own for A_s = identity (the
/// usual reference orientation): a general rotation and a permutation (exact zeros in A_s)
/// take the other path.
TEST(DynamicsAssembled, ReferenceOrientationsOtherThanIdentity) {
  Eigen::Matrix3d permutation;
  permutation << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  for (const Eigen::Matrix3d& As :
       {Eigen::Matrix3d(testing::rotX(0.4) * testing::rotZ(-0.2)), permutation}) {
    model::SpacecraftDescription d = testing::shuttle(30 * kDeg, 0.1);
    d.body.reference_orientation = As;
    d.appendages[0].hinge_body_m = {0.5, -1.0, 2.0};
    SCOPED_TRACE("held beam");
    expectSameEquations(d, 0.3);
    d.appendages[0].slew[1].mode = model::AxisMode::Free;
    SCOPED_TRACE("free slew");
    expectSameEquations(d, 0.3);
  }
}

}  // namespace
}  // namespace dsdsa
