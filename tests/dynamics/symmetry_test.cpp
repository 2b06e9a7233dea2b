// Symmetry: an in-plane maneuver must not excite out-of-plane motion (issue 3, test 7),
// and the analytic particle velocities equal the time derivative of particle positions.
#include <gtest/gtest.h>

#include "dynamics/energy.hpp"
#include "dynamics/integrate.hpp"
#include "modes/mode_shapes.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

State rest(const model::Spacecraft& sc) {
  State s;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

std::vector<double> samples(double theta_end, int count) {
  std::vector<double> t;
  for (int k = 0; k <= count; ++k) t.push_back(theta_end * k / count);
  return t;
}

constexpr double kZeroTol = 1e-12;  // out-of-plane coordinates stay zero to round-off

// SFU Orientation A deploying in the orbit plane: roll, yaw and the out-of-plane paddle
// vibration stay zero; pitch is excited (the thesis' Figure 6-6).
TEST(DynamicsSymmetry, SfuOrientationADeploymentStaysInPlane) {
  model::SpacecraftDescription d = testing::sfu('A');
  for (model::Appendage& a : d.appendages)
    a.length = model::Profile::constantRate(6, 10, 0, 4 * 60);
  const model::Spacecraft sc(d);
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-9;
  const double n = sc.meanMotion();
  const auto r = dynamics::integrate(sc, rest(sc), samples(n * 5 * 60, 20), opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  double pitch = 0;
  for (const State& s : r.samples) {
    EXPECT_LT(std::abs(s.q[0]), kZeroTol);
    EXPECT_LT(std::abs(s.q[1]), kZeroTol);
    EXPECT_LT(std::abs(s.q[3]), kZeroTol);
    EXPECT_LT(std::abs(s.q[4]), kZeroTol);
    pitch = std::max(pitch, std::abs(s.q[2]));
  }
  EXPECT_GT(pitch, 1e-4);  // the deployment does excite pitch
}

// A planar slew in the orbit plane (the Chapter 5 configuration, a flexible beam slewing
// about an axis parallel to the orbit normal) excites no out-of-plane motion.
TEST(DynamicsSymmetry, PlanarSlewExcitesNoOutOfPlaneMotion) {
  model::SpacecraftDescription d = testing::rigidBody(0.1, 0.5, 0.6);
  d.body.mass_kg = 1;
  model::Appendage a;
  a.mass_kg = 0.02;
  a.length_m = 3;
  a.hinge_body_m = {1, 0, 0};
  a.nominal_orientation =
      testing::frameFromAxes(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  a.modes_x = a.modes_y = 1;  // in-plane (x_i = +y0) and out-of-plane (y_i = +z0)
  const double n = 2 * M_PI / d.orbit.period_s, k1 = 1.87510407;
  a.ei_x_nm2 = a.ei_y_nm2 =
      60.0 * 60.0 * n * n * a.mass_kg * std::pow(a.length_m, 3) / std::pow(k1, 4);
  a.length = model::Profile::constant(3);
  a.slew[1].mode = model::AxisMode::Prescribed;  // about y_i = z0
  a.slew[1].profile = model::Profile::sinusoidal(0, 30 * kDeg, 0, 10 * kDeg / n);
  d.appendages.push_back(a);
  const model::Spacecraft sc(d);
  State s0 = rest(sc);
  s0.q[2] = 5.7 * kDeg;
  s0.q[3] = 0.1 * 3;  // u1_x1 (in-plane)
  dynamics::IntegratorOptions opt;
  opt.rtol = 1e-10;
  const auto r = dynamics::integrate(sc, s0, samples(30 * kDeg, 30), opt);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  for (const State& s : r.samples) {
    EXPECT_LT(std::abs(s.q[0]), kZeroTol);  // yaw
    EXPECT_LT(std::abs(s.q[1]), kZeroTol);  // roll
    EXPECT_LT(std::abs(s.q[4]), kZeroTol);  // out-of-plane vibration u1_y1
  }
}

// The kinematics' particle velocity equals the theta-derivative of the position of the
// same material particle (fixed distance from the tip), by central differences of the
// positions: checks the deployment stretch, the sliding and the slew rates.
TEST(DynamicsKinematics, VelocityIsDerivativeOfParticlePosition) {
  model::SpacecraftDescription d = testing::shuttle(20 * kDeg, 0.1);
  model::Appendage& a = d.appendages[0];
  a.length = model::Profile::constantRate(5, 33, 0, 3000);
  a.slew[0].mode = model::AxisMode::Prescribed;
  a.slew[0].profile = model::Profile::sinusoidal(0, 1.0, 0, 2000);
  a.slew[2].mode = model::AxisMode::Free;
  const model::Spacecraft sc(d);
  const int n = sc.dof();
  std::vector<double> q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = 0.1 * std::sin(1.0 + i);
    qd[i] = 0.2 * std::cos(2.0 + i);
  }
  const double theta = 0.7, h = 1e-5;
  dynamics::PointCollector<double> base_points;
  const auto base = dynamics::sampleSystem(sc, q, qd, theta, model::Regime{}, base_points);
  const model::AppendageTables& tab = sc.tables(0);
  const size_t first = tab.stowed_frac.size();
  auto positionOfParticle = [&](double dtheta, size_t p) {
    // The particle at xi_p now sits, at theta + dtheta, at distance l - l(theta)(1 - xi_p)
    // from the hinge: evaluate the configuration there by moving the sample point.
    std::vector<double> qq(n);
    for (int i = 0; i < n; ++i) qq[i] = q[i] + dtheta * qd[i];
    const double t_now = dynamics::scalarValue(dynamics::runTime(sc, theta));
    const double l_now = a.length.value(t_now);
    const double t_then = dynamics::scalarValue(dynamics::runTime(sc, theta + dtheta));
    const double l_then = a.length.value(t_then);
    const double xi_then = 1.0 - l_now * (1.0 - tab.xi[p]) / l_then;
    dynamics::PointCollector<double> ignored;
    const auto smp = dynamics::sampleSystem(sc, qq, qd, theta + dtheta, model::Regime{}, ignored);
    // The particle's position at xi_then, with the mode shapes from the modes library.
    Eigen::Vector3d r_i(0, 0, l_then * xi_then);
    for (int m = 0; m < sc.layout().appendages[0].modal_count; ++m) {
      const int j = tab.mode_names[m][1] - '0';
      r_i[tab.mode_axis[m]] +=
          modes::cantilever(j, xi_then).f * qq[sc.layout().appendages[0].modal_offset + m];
    }
    // Body-frame position hinge + C r_i, C from the slew angles at theta + dtheta.
    const auto mo = dynamics::appendageMotion(sc, 0, qq, qd, t_then, 1.0, model::Regime{});
    const auto C =
        dynamics::toScalar<double>(a.nominal_orientation) *
        dynamics::transpose(dynamics::bryantMatrix(mo.alpha[0], mo.alpha[1], mo.alpha[2]));
    const auto pos_b = dynamics::toScalar<double>(a.hinge_body_m) +
                       C * dynamics::V3<double>{r_i[0], r_i[1], r_i[2]};
    // Inertial position relative to o0, in orbital-frame components rotated to inertial.
    const auto A = smp.A;
    const Eigen::Vector3d orb(dynamics::dot(A.col(0), pos_b), dynamics::dot(A.col(1), pos_b),
                              dynamics::dot(A.col(2), pos_b));
    return Eigen::Vector3d(Eigen::AngleAxisd(theta + dtheta, Eigen::Vector3d::UnitZ()) * orb);
  };
  for (size_t p = 0; p < tab.xi.size(); p += 5) {
    const Eigen::Vector3d fd = (positionOfParticle(h, p) - positionOfParticle(-h, p)) / (2 * h);
    const auto& pt = base_points.points[first + p];
    // Analytic: body-frame velocity per rad of theta -> inertial components.
    const Eigen::Vector3d orb(dynamics::dot(base.A.col(0), pt.vel),
                              dynamics::dot(base.A.col(1), pt.vel),
                              dynamics::dot(base.A.col(2), pt.vel));
    const Eigen::Vector3d analytic = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * orb;
    EXPECT_LT((fd - analytic).norm(), 1e-7 * (1 + analytic.norm()))
        << "point " << p << "\nfd " << fd.transpose() << "\nan " << analytic.transpose();
  }
}

}  // namespace
}  // namespace dsdsa
