// Kinematics of the whole spacecraft (docs/model.md sections 1 and 3): the Bryant matrix over
// the AD scalars is the model's, the angular velocities are the derivatives of the frame
// changes, every material point's velocity is the derivative of its inertial position,
// deployed material slides out at the deployment rate, and the strain energy is the beam's
// closed form.
#include "dynamics/kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dynamics/dual.hpp"
#include "model/bryant.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using dynamics::M3;
using dynamics::V3;
using testing::kDeg;

Eigen::Matrix3d toEigen(const M3<double>& A) {
  Eigen::Matrix3d E;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) E(r, c) = A(r, c);
  return E;
}
Eigen::Vector3d toEigen(const V3<double>& v) { return {v.x, v.y, v.z}; }

/// The vector w of a skew-symmetric matrix W = [w x].
Eigen::Vector3d axial(const Eigen::Matrix3d& W) {
  return {0.5 * (W(2, 1) - W(1, 2)), 0.5 * (W(0, 2) - W(2, 0)), 0.5 * (W(1, 0) - W(0, 1))};
}

/// Passive (frame-change) elementary rotation about axis k: components in the original
/// frame -> components in the frame turned by `angle` about that axis.
Eigen::Matrix3d passive(int axis, double angle) {
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(axis)).toRotationMatrix().transpose();
}

// Bryant angles spread over the chart, roll up to 80 deg (away from the singularity).
const double kAngles[][3] = {
    {0.0, 0.0, 0.0}, {0.3, -0.2, 1.1}, {-2.5, 1.3, 0.4}, {3.0, -1.4, -2.9}, {1.0, 0.7, -0.6}};

TEST(DynamicsKinematics, BryantMatrixOverAnyScalarIsTheModelOne) {
  // The kinematics' own matrix type and a dual-number scalar give model::bryantMatrix
  // (tested in tests/model/bryant_test.cpp) and its derivative along the angles' rates.
  using D = dynamics::Dual<double>;
  const double rates[3] = {0.7, -1.3, 2.1}, h = 1e-6;
  for (const auto& a : kAngles) {
    const Eigen::Matrix3d A = model::bryantMatrix(a[0], a[1], a[2]);
    EXPECT_LT((toEigen(dynamics::bryantMatrix(a[0], a[1], a[2])) - A).norm(), 1e-15);
    const M3<D> Ad =
        dynamics::bryantMatrix(D(a[0], rates[0]), D(a[1], rates[1]), D(a[2], rates[2]));
    const Eigen::Matrix3d dA_fd =
        (model::bryantMatrix(a[0] + h * rates[0], a[1] + h * rates[1], a[2] + h * rates[2]) -
         model::bryantMatrix(a[0] - h * rates[0], a[1] - h * rates[1], a[2] - h * rates[2])) /
        (2 * h);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        EXPECT_DOUBLE_EQ(Ad(r, c).a, A(r, c));
        EXPECT_NEAR(Ad(r, c).b, dA_fd(r, c), 1e-8);
      }
  }
}

TEST(DynamicsKinematics, BryantRateIsTheAngularVelocityOfTheMatrix) {
  // For A mapping original to rotated components, dA/dt = -[w x] A with w the rotated
  // frame's angular velocity in its own components. Central differences, h = 1e-6:
  // truncation ~ h^2, round-off ~ 1e-16 / h = 1e-10.
  const double h = 1e-6;
  const double rates[3] = {0.7, -1.3, 2.1};
  for (const auto& a : kAngles) {
    auto at = [&](double t) {
      return toEigen(
          dynamics::bryantMatrix(a[0] + rates[0] * t, a[1] + rates[1] * t, a[2] + rates[2] * t));
    };
    const Eigen::Matrix3d A = at(0), dA = (at(h) - at(-h)) / (2 * h);
    const Eigen::Matrix3d W = -dA * A.transpose();
    EXPECT_LT((W + W.transpose()).norm(), 1e-8);  // skew, as for any rotation
    const Eigen::Vector3d w =
        toEigen(dynamics::bryantRate(a[1], a[2], rates[0], rates[1], rates[2]));
    EXPECT_LT((axial(W) - w).norm(), 1e-8) << "angles " << a[0] << " " << a[1] << " " << a[2];
  }
}

TEST(DynamicsKinematics, CheckRegularRejectsTheSingularityAndNonFiniteCoordinates) {
  const double q[3] = {0.1, 0.2, 0.3}, qd[3] = {0.0, 0.0, 0.0};
  EXPECT_NO_THROW(dynamics::checkRegular(89.9 * kDeg, q, qd, 3));
  EXPECT_THROW(dynamics::checkRegular(M_PI / 2, q, qd, 3), EvaluationError);
  EXPECT_THROW(dynamics::checkRegular(-M_PI / 2 + 1e-8, q, qd, 3), EvaluationError);
  const double bad[3] = {0.1, NAN, 0.3}, inf[3] = {0.0, 0.0, INFINITY};
  EXPECT_THROW(dynamics::checkRegular(0.0, bad, qd, 3), EvaluationError);
  EXPECT_THROW(dynamics::checkRegular(0.0, q, inf, 3), EvaluationError);
}

/// A spacecraft that exercises every term of the kinematics: a reference orientation, an
/// elliptic orbit, a flexible beam on an offset hinge with a prescribed slew and a held
/// axis, and a flexible plate (width moment) with a free slew.
model::SpacecraftDescription everyTerm() {
  model::SpacecraftDescription d = testing::shuttle(0.3, 0.1);
  d.body.reference_orientation = testing::rotX(0.4) * testing::rotZ(-0.2);
  d.orbit.initial_true_anomaly_rad = 0.3;
  model::Appendage& beam = d.appendages[0];
  beam.hinge_body_m = {1.0, -0.5, 2.0};
  beam.modes_x = beam.modes_y = 1;
  beam.slew[0].mode = model::AxisMode::Prescribed;
  beam.slew[0].profile = model::Profile::sinusoidal(0.0, 30 * kDeg, 10.0, 200.0);
  beam.slew[2].profile = model::Profile::constant(0.2);  // held
  model::Appendage plate = testing::sfu('A').appendages[0];
  plate.slew[2].mode = model::AxisMode::Free;
  d.appendages.push_back(plate);
  return d;
}

/// Generalized coordinates along a straight line in theta through (q0, q'), all nonzero.
std::vector<double> coordinatesAt(const model::Spacecraft& sc, double dtheta, bool rates) {
  std::vector<double> q(sc.dof());
  for (int i = 0; i < sc.dof(); ++i) {
    const bool modal = sc.layout().names[i][0] == 'u';
    const double q0 = modal ? 0.05 * (i % 3 + 1) : 0.1 * (i + 1);
    const double qd = (modal ? 0.2 : 0.3) * ((i % 2) ? -1 : 1);
    q[i] = rates ? qd : q0 + qd * dtheta;
  }
  return q;
}

struct Frame {
  Eigen::Matrix3d R_BI;  ///< inertial -> body components
  dynamics::PointCollector<double> points;
  dynamics::SystemSample<double> sample;
};

/// The orbital frame turns at theta_dot about Z relative to an inertial frame that
/// coincides with it at theta = 0: r_O = R3(theta) r_I; body components r_B = A r_O.
Frame sampleAt(const model::Spacecraft& sc, double theta, double theta_ref) {
  Frame f;
  const std::vector<double> q = coordinatesAt(sc, theta - theta_ref, false);
  const std::vector<double> qd = coordinatesAt(sc, theta - theta_ref, true);
  f.sample = dynamics::sampleSystem(sc, q, qd, theta, model::Regime{}, f.points);
  f.R_BI = toEigen(f.sample.A) * passive(2, theta);
  return f;
}

TEST(DynamicsKinematics, BodyAngularVelocityIsTheDerivativeOfItsAttitude) {
  // omega / theta_dot from the Bryant rates, the reference orientation and the orbital
  // rate, against [omega x] = -dR_BI/dtheta R_BI^T by central differences.
  const model::Spacecraft sc(everyTerm());
  const double theta = 0.35, h = 1e-6;
  const Frame f = sampleAt(sc, theta, theta);
  const Eigen::Matrix3d dR =
      (sampleAt(sc, theta + h, theta).R_BI - sampleAt(sc, theta - h, theta).R_BI) / (2 * h);
  EXPECT_LT((axial(-dR * f.R_BI.transpose()) - toEigen(f.sample.omega)).norm(), 1e-8);
  // nu and the run time are the orbit's (0 at the initial true anomaly).
  EXPECT_DOUBLE_EQ(f.sample.nu, dynamics::orbitalRateRatio(0.1, theta));
  EXPECT_NEAR(dynamics::runTime(sc, 0.3), 0.0, 1e-12);
  EXPECT_NEAR(dynamics::runTime(sc, 0.3 + 2 * M_PI), sc.orbit().period_s, 1e-8);
}

/// Each point's inertial position R_BI^T pos, differenced in theta and expressed in body
/// components, against its velocity / theta_dot; returns the largest speed checked.
double expectVelocitiesAreDerivatives(const model::Spacecraft& sc, double h) {
  const double theta = 0.35;
  const Frame f = sampleAt(sc, theta, theta);
  const Frame plus = sampleAt(sc, theta + h, theta), minus = sampleAt(sc, theta - h, theta);
  EXPECT_EQ(f.points.points.size(), plus.points.points.size());
  EXPECT_GT(f.points.points.size(), 10u);
  double largest = 0;
  for (size_t p = 0; p < f.points.points.size(); ++p) {
    const auto& pt = f.points.points[p];
    const Eigen::Vector3d r_plus = plus.R_BI.transpose() * toEigen(plus.points.points[p].pos);
    const Eigen::Vector3d r_minus = minus.R_BI.transpose() * toEigen(minus.points.points[p].pos);
    const Eigen::Vector3d v_fd = f.R_BI * (r_plus - r_minus) / (2 * h);
    EXPECT_LT((v_fd - toEigen(pt.vel)).norm(), 1e-6) << "point " << p << " of mass " << pt.mass;
    largest = std::max(largest, toEigen(pt.vel).norm());
  }
  return largest;
}

TEST(DynamicsKinematics, MaterialPointVelocityIsTheDerivativeOfItsPosition) {
  // Slew (prescribed through the orbit's time scale, free), libration, vibration and the
  // plate's width pair, all at once. The length is constant, so the quadrature points are
  // material points. h = 1e-5: truncation h^2 |r'''| / 6 ~ 1e-8 m/rad for |r'''| ~ 1e3
  // m/rad^3, round-off 1e-16 * 35 m / h.
  const model::Spacecraft sc(everyTerm());
  EXPECT_GT(expectVelocitiesAreDerivatives(sc, 1e-5), 10.0);  // not on points at rest
}

TEST(DynamicsKinematics, SectionPointsMoveWithTheTiltedTwistedSection) {
  // The beam with torsion modes and section inertia (docs/model.md section 2.5): its sections'
  // points, tilted with the bending slope and twisted, move with the section's angular
  // velocity Omega + w_tilt + tau' t, the derivative of their positions.
  model::SpacecraftDescription d = everyTerm();
  model::Appendage& beam = d.appendages[0];
  beam.modes_x = 2;
  beam.torsion_modes = 2;
  beam.gj_nm2 = 500.0;
  beam.polar_inertia_kgm = 0.8;
  const model::Spacecraft sc(d);
  EXPECT_GT(expectVelocitiesAreDerivatives(sc, 1e-5), 10.0);
}

TEST(DynamicsKinematics, DeployedMaterialSlidesOutAtTheDeploymentRate) {
  // docs/model.md section 1: the mass is constant (stowed at the hinge + deployed rho l),
  // stowed material moves with the body, deployed material slides along z_i at l'.
  model::SpacecraftDescription d = testing::shuttle(0.0, 0.0);
  d.appendages[0].length = model::Profile::constantRate(3.0, 33.0, 0.0, 2700.0);
  const model::Spacecraft sc(d);
  const double rate_m_per_s = 30.0 / 2700.0;
  const std::vector<double> q(sc.dof(), 0.0), qd(sc.dof(), 0.0);
  for (double theta : {0.5, 1.5, 3.0}) {
    dynamics::PointCollector<double> c;
    const auto s = dynamics::sampleSystem(sc, q, qd, theta, model::Regime{}, c);
    const double l = d.appendages[0].length.value(dynamics::runTime(sc, theta));
    const double dt_dtheta = 1.0 / (sc.meanMotion() * s.nu);
    // Beam at the body's origin along z0 = Z (Lagrange orientation, at rest in the orbit
    // frame): relative velocity = vel - omega x pos.
    const Eigen::Vector3d sliding = rate_m_per_s * dt_dtheta * Eigen::Vector3d::UnitZ();
    double mass = 0, sliding_mass = 0;
    for (const auto& pt : c.points) {
      const Eigen::Vector3d v_rel = toEigen(pt.vel) - toEigen(dynamics::cross(s.omega, pt.pos));
      mass += pt.mass;
      if (v_rel.norm() < 1e-12) continue;  // stowed
      EXPECT_LT((v_rel - sliding).norm(), 1e-12 * sliding.norm());
      sliding_mass += pt.mass;
    }
    EXPECT_NEAR(mass, d.appendages[0].mass_kg, 1e-10);
    EXPECT_NEAR(sliding_mass, d.appendages[0].mass_kg * l / 33.0, 1e-10) << "l = " << l;
  }
}

TEST(DynamicsKinematics, StrainEnergyIsTheCantileverClosedForm) {
  // V = 1/2 EI int (u'')^2 dz = 1/2 EI k_j^4 / l^3 u_j^2 per mode: the cantilever shapes
  // (docs/model.md section 2) satisfy phi'''' = k^4 phi, are orthogonal and have
  // int_0^1 phi_j^2 = 1, so the modes do not couple.
  model::SpacecraftDescription d = testing::shuttle();
  d.appendages[0].ei_y_nm2 = 900.0;
  const model::Spacecraft sc(d);
  const double k[2] = {1.87510407, 4.69409113};
  std::vector<double> q(sc.dof(), 0.0);
  double expected_per_l3 = 0;
  for (int i = 3; i < sc.dof(); ++i) {
    const std::string& name = sc.layout().names[i];  // u1_x1, u1_x2, u1_y1, u1_y2
    const int mode = name.back() - '1';
    const double ei = name[3] == 'x' ? d.appendages[0].ei_x_nm2 : d.appendages[0].ei_y_nm2;
    q[i] = 0.01 * i;
    expected_per_l3 += 0.5 * ei * std::pow(k[mode], 4) * q[i] * q[i];
  }
  ASSERT_EQ(sc.dof(), 7);
  for (double l : {33.0, 10.0, 3.0}) {
    const double V = dynamics::strainEnergy(sc, 0, q, l);
    EXPECT_NEAR(V, expected_per_l3 / (l * l * l), 1e-6 * V) << "l = " << l;
  }
}

TEST(DynamicsKinematics, AppendageMotionTakesFreeHeldAndPrescribedAngles) {
  const model::Spacecraft sc(everyTerm());
  const std::vector<double> q = coordinatesAt(sc, 0.0, false), qd = coordinatesAt(sc, 0.0, true);
  const double t = 60.0, dt_dtheta = 900.0;
  const auto beam = dynamics::appendageMotion(sc, 0, q, qd, t, dt_dtheta, model::Regime{});
  const model::Profile& slew = sc.appendages()[0].slew[0].profile;
  EXPECT_DOUBLE_EQ(beam.alpha[0], slew.value(t));
  EXPECT_DOUBLE_EQ(beam.alpha_rate[0], slew.rate(t) * dt_dtheta);
  EXPECT_DOUBLE_EQ(beam.alpha[2], 0.2);
  EXPECT_DOUBLE_EQ(beam.alpha_rate[2], 0.0);
  EXPECT_DOUBLE_EQ(beam.length, 33.0);
  EXPECT_DOUBLE_EQ(beam.length_rate, 0.0);
  const int free_index = sc.layout().appendages[1].slew_index[2];
  ASSERT_GE(free_index, 3);
  const auto plate = dynamics::appendageMotion(sc, 1, q, qd, t, dt_dtheta, model::Regime{});
  EXPECT_DOUBLE_EQ(plate.alpha[2], q[free_index]);
  EXPECT_DOUBLE_EQ(plate.alpha_rate[2], qd[free_index]);
}

}  // namespace
}  // namespace dsdsa
