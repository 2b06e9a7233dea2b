// The equations of motion against closed forms and an independent route (issue 3,
// tests 3 to 6 and 8).
#include "dynamics/equations.hpp"

#include <gtest/gtest.h>

#include <random>

#include "analysis/linearize.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using model::State;
using testing::kDeg;

State rest(const model::Spacecraft& sc, double theta = 0.0) {
  State s;
  s.theta = theta;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  return s;
}

// Test 3: a rigid body about the Lagrange orientation, circular orbit.
TEST(DynamicsLinear, RigidBodyPitchAndRollYawFrequencies) {
  const double J1 = 300, J2 = 500, J3 = 700;  // minor axis along the local vertical
  const model::Spacecraft sc(testing::rigidBody(J1, J2, J3));
  const analysis::Linearization lin = analysis::linearize(sc, rest(sc));
  // Pitch: omega^2 = 3 (J2 - J1) / J3 (orbit-rate units).
  EXPECT_NEAR(lin.K(2, 2) / lin.M(2, 2), 3 * (J2 - J1) / J3, 1e-8);
  EXPECT_NEAR(lin.G(2, 0), 0.0, 1e-8);
  EXPECT_NEAR(lin.G(2, 1), 0.0, 1e-8);
  // Roll (about y0, along-track) and yaw (about x0, local vertical): classical
  // characteristic equation s^4 + s^2 (1 + 3 kr + kr ky) + 4 kr ky = 0 with
  // kr = (J3 - J1) / J2, ky = (J3 - J2) / J1.
  const double kr = (J3 - J1) / J2, ky = (J3 - J2) / J1;
  const double b = 1 + 3 * kr + kr * ky, c = 4 * kr * ky;
  const Eigen::VectorXcd lambda = analysis::linearEigenvalues(lin);
  int roll_yaw_roots = 0;
  for (int i = 0; i < lambda.size(); ++i) {
    const std::complex<double> s2 = lambda[i] * lambda[i];
    if (std::abs(s2 + 3 * (J2 - J1) / J3) < 1e-6) continue;  // the pitch pair
    EXPECT_LT(std::abs(s2 * s2 + b * s2 + c), 1e-8 * (1 + b * b)) << "root " << lambda[i];
    ++roll_yaw_roots;
  }
  EXPECT_EQ(roll_yaw_roots, 4);
}

// Test 4: rigid body in pure pitch, elliptic orbit, at random states:
// (1 + e cos th) psi'' - 2 e sin th (1 + psi') + 3 (J2 - J1)/J3 sin psi cos psi = 0.
TEST(DynamicsElliptic, RigidPitchEquation) {
  const double J1 = 1077195, J2 = 8284868, J3 = 8662178, e = 0.1;
  const model::Spacecraft sc(testing::rigidBody(J1, J2, J3, e));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    State s = rest(sc, 10 * u(rng));
    const double psi = 3 * u(rng), dpsi = u(rng);
    s.q[2] = psi;
    s.qd[2] = dpsi;
    const Eigen::VectorXd qdd = dynamics::accelerations(sc, s);
    const double th = s.theta;
    const double expected =
        (2 * e * std::sin(th) * (1 + dpsi) - 3 * (J2 - J1) / J3 * std::sin(psi) * std::cos(psi)) /
        (1 + e * std::cos(th));
    EXPECT_NEAR(qdd[2], expected, 1e-10 * (1 + std::abs(expected)));
    EXPECT_NEAR(qdd[0], 0.0, 1e-12);
    EXPECT_NEAR(qdd[1], 0.0, 1e-12);
  }
}

// Test 5: Test Config 1 about orientation (a). Closed forms derived from docs/model.md:
// with the plate roll inertia Ip = m d^2 / 3, the plate pitch inertia Iw = m l^2 / 12, the
// CM distance D = L + l / 2 and the system moments J1* = J01 + 2 Ip,
// J2* = J02 + 2 (Iw + m D^2), J3* = J03 + 2 (Iw + Ip + m D^2), in (yaw, roll, pitch, b1, b2)
// with b_i the plate rotation about +x0:
//   M = [J1* 0 0 Ip Ip; 0 J2* 0 0 0; 0 0 J3* 0 0; Ip 0 0 Ip 0; Ip 0 0 0 Ip],
//   G_yaw,roll = J3* - J1* - J2* = -G_roll,yaw,
//   K = diag(J3* - J2*, 4 (J3* - J1*), 3 (J2* - J1*), Ip, Ip) with K_yaw,bi = Ip.
// Plate 2's z_i is -x0, so alpha_2 = -b2.
TEST(DynamicsLinear, TestConfig1AboutOrientationA) {
  const double J01 = 500, J02 = 600, J03 = 700, m = 20, l = 3, d = 0.5, L = 1;
  const model::Spacecraft sc(testing::testConfig1(J01, J02, J03, m, l, d, L));
  ASSERT_EQ(sc.dof(), 5);
  const analysis::Linearization lin = analysis::linearize(sc, rest(sc));
  const double Ip = m * d * d / 3, Iw = m * l * l / 12, D = L + l / 2;
  const double J1 = J01 + 2 * Ip, J2 = J02 + 2 * (Iw + m * D * D),
               J3 = J03 + 2 * (Iw + Ip + m * D * D);
  Eigen::MatrixXd M(5, 5), G = Eigen::MatrixXd::Zero(5, 5), K = Eigen::MatrixXd::Zero(5, 5);
  M << J1, 0, 0, Ip, Ip, 0, J2, 0, 0, 0, 0, 0, J3, 0, 0, Ip, 0, 0, Ip, 0, Ip, 0, 0, 0, Ip;
  G(0, 1) = J3 - J1 - J2;
  G(1, 0) = -G(0, 1);
  K.diagonal() << J3 - J2, 4 * (J3 - J1), 3 * (J2 - J1), Ip, Ip;
  K(0, 3) = K(3, 0) = K(0, 4) = K(4, 0) = Ip;
  const Eigen::VectorXd flip = (Eigen::VectorXd(5) << 1, 1, 1, 1, -1).finished();
  const Eigen::MatrixXd T = flip.asDiagonal();
  const double scale = J3;
  EXPECT_LT((lin.M - T * M * T).cwiseAbs().maxCoeff() / scale, 1e-12) << lin.M;
  EXPECT_LT((lin.G - T * G * T).cwiseAbs().maxCoeff() / scale, 1e-8) << lin.G;
  EXPECT_LT((lin.K - T * K * T).cwiseAbs().maxCoeff() / scale, 1e-8) << lin.K;
}

/// A random admissible state: angles within +-0.5 rad, modal amplitudes of `u_scale` m.
State randomState(const model::Spacecraft& sc, std::mt19937& rng, double u_scale, double theta) {
  std::uniform_real_distribution<double> u(-1, 1);
  State s = rest(sc, theta);
  for (int i = 0; i < sc.dof(); ++i) {
    const bool modal = sc.layout().names[i][0] == 'u';
    s.q[i] = (modal ? u_scale : 0.5) * u(rng);
    s.qd[i] = (modal ? 50 * u_scale : 0.5) * u(rng);
  }
  return s;
}

/// The second route: Lagrange's equations by differences of L in double precision.
/// L is exactly quadratic in q', so central differences in q' with a unit step are
/// exact up to round-off (momenta and M); in q and theta a fourth-order stencil.
struct FdEquations {
  Eigen::MatrixXd M;
  Eigen::VectorXd f;
};
FdEquations equationsByFiniteDifferences(const model::Spacecraft& sc, const State& s) {
  const int n = sc.dof();
  auto L = [&](const State& x) { return dynamics::lagrangianValue(sc, x); };
  auto shifted = [](State x, int which, int i, double by) {
    (which == 0 ? x.q : x.qd)[i] += by;
    return x;
  };
  auto momentum = [&](const State& x) {
    Eigen::VectorXd p(n);
    for (int i = 0; i < n; ++i) p[i] = (L(shifted(x, 1, i, 1.0)) - L(shifted(x, 1, i, -1.0))) / 2.0;
    return p;
  };
  auto stencil = [](auto&& g, double h) {
    return (-g(2 * h) + 8 * g(h) - 8 * g(-h) + g(-2 * h)) / (12 * h);
  };
  const double h = 1e-3;
  Eigen::MatrixXd M(n, n);
  Eigen::VectorXd dLdq(n);
  for (int i = 0; i < n; ++i) {
    M.col(i) = (momentum(shifted(s, 1, i, 1.0)) - momentum(shifted(s, 1, i, -1.0))) / 2.0;
    dLdq[i] = stencil([&](double by) { return L(shifted(s, 0, i, by)); }, h);
  }
  // d/dtheta (dL/dq') along (q', q'' = 0, theta).
  auto along = [&](double by) {
    State x = s;
    x.q += by * s.qd;
    x.theta += by;
    return momentum(x);
  };
  const Eigen::VectorXd dp =
      (along(-2 * h) - along(2 * h) + 8.0 * (along(h) - along(-h))) / (12 * h);
  return {M, dLdq - dp};
}

/// Random states with theta in (0.1, theta_max) rad: inside the maneuvers, so that the
/// difference stencils do not straddle a jump of a prescribed rate. M and f must agree to
/// near round-off; the accelerations in the kinetic-energy norm |a|_M = sqrt(a^T M a),
/// since M is ill-conditioned (rigid-body inertia against short-beam modal masses:
/// cond(M) reaches 1e8 here) and a plain norm would measure the conditioning, not the route.
void expectRoutesAgree(const model::SpacecraftDescription& d, double u_scale, double theta_max) {
  const model::Spacecraft sc(d);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 4; ++trial) {
    const State s = randomState(sc, rng, u_scale, 0.1 + (theta_max - 0.1) * u(rng));
    const dynamics::Equations ad = dynamics::equationsOfMotion(sc, s);
    const FdEquations fd = equationsByFiniteDifferences(sc, s);
    // 1e-10: round-off of differences of L, which exceeds the entries of M by ~1e3.
    EXPECT_LT((ad.M - fd.M).cwiseAbs().maxCoeff(), 1e-10 * ad.M.cwiseAbs().maxCoeff());
    EXPECT_LT((ad.f - fd.f).norm(), 1e-9 * ad.f.norm())
        << "AD " << ad.f.transpose() << "\nFD " << fd.f.transpose();
    const Eigen::VectorXd a_ad = ad.M.llt().solve(ad.f), a_fd = fd.M.llt().solve(fd.f);
    const auto mnorm = [&](const Eigen::VectorXd& a) { return std::sqrt(a.dot(ad.M * a)); };
    EXPECT_LT(mnorm(a_ad - a_fd), 1e-6 * mnorm(a_ad))
        << "AD " << a_ad.transpose() << "\nFD " << a_fd.transpose();
  }
}

// Test 6: the AD route against finite differences of L during deployment and slew.
TEST(DynamicsRoutes, BeamDeployingAndSlewing) {
  model::SpacecraftDescription d = testing::shuttle(30 * kDeg);
  d.appendages[0].length = model::Profile::constantRate(3, 33, 0, 45 * 60);
  d.appendages[0].slew[0].mode = model::AxisMode::Prescribed;
  d.appendages[0].slew[0].profile = model::Profile::sinusoidal(0, 90 * kDeg, 60, 30 * 60);
  d.appendages[0].slew[1].mode = model::AxisMode::Free;
  expectRoutesAgree(d, 0.2, 1.0);
}

TEST(DynamicsRoutes, PlatesDeployingAndSlewing) {
  model::SpacecraftDescription d = testing::sfu('B', 10.0);
  for (model::Appendage& a : d.appendages) {
    a.length = model::Profile::constantRate(1, 10, 0, 15 * 60);
    a.slew[1].mode = model::AxisMode::Prescribed;
    a.slew[1].profile = model::Profile::sinusoidal(-30 * kDeg, 30 * kDeg, 0, 15 * 60);
    a.plate_modes = {{1, 0}, {2, 1}};
    a.slew[2].mode = model::AxisMode::Free;
  }
  d.orbit.eccentricity = 0.2;
  expectRoutesAgree(d, 0.05, 0.9);
}

// Test 8: M symmetric positive definite at random admissible states.
TEST(DynamicsMassMatrix, SymmetricPositiveDefinite) {
  model::SpacecraftDescription d = testing::sfu('A', 10.0);
  d.appendages[0].slew[0].mode = model::AxisMode::Free;
  const model::Spacecraft sc(d);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const State s = randomState(sc, rng, 0.3, trial);
    const Eigen::MatrixXd M = dynamics::equationsOfMotion(sc, s).M;
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12 * M.cwiseAbs().maxCoeff());
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
    EXPECT_GT(ev.minCoeff(), 0.0) << ev.transpose();
  }
}

TEST(DynamicsSingularity, BryantSingularityIsAnError) {
  const model::Spacecraft sc(testing::rigidBody(300, 500, 700));
  State s = rest(sc);
  s.q[1] = M_PI / 2;
  EXPECT_THROW(dynamics::accelerations(sc, s), EvaluationError);
  s.q[1] = 0.0;
  s.qd[0] = std::nan("");
  EXPECT_THROW(dynamics::accelerations(sc, s), EvaluationError);
}

}  // namespace
}  // namespace dsdsa

namespace dsdsa {
namespace {

// A plate rigid across its width is summed with its width as a second moment (a pair of
// points); the same plate with an extra width mode (k = 1) held at zero goes through the
// full quadrature across the width. The two must agree to round-off.
TEST(DynamicsRoutes, PlateWidthMomentEqualsQuadratureAcrossWidth) {
  model::SpacecraftDescription rigid = testing::sfu('B');
  for (model::Appendage& a : rigid.appendages) {
    a.length = model::Profile::constantRate(2, 10, 0, 900);
    a.slew[0].mode = model::AxisMode::Prescribed;
    a.slew[0].profile = model::Profile::sinusoidal(0, 0.5, 0, 600);
  }
  model::SpacecraftDescription wide = rigid;
  for (model::Appendage& a : wide.appendages) a.plate_modes = {{1, 0}, {1, 1}};
  const model::Spacecraft sr(rigid), sw(wide);
  ASSERT_EQ(sr.dof() + 2, sw.dof());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    State a = rest(sr, 0.2 + 0.1 * trial), b = rest(sw, 0.2 + 0.1 * trial);
    for (int i = 0; i < sr.dof(); ++i) {
      a.q[i] = 0.3 * u(rng);
      a.qd[i] = 0.3 * u(rng);
    }
    // sw's layout: angles, u1_x1, u1_x1w1, u2_x1, u2_x1w1.
    const std::vector<int> map{0, 1, 2, 3, 5};
    for (int i = 0; i < sr.dof(); ++i) {
      b.q[map[i]] = a.q[i];
      b.qd[map[i]] = a.qd[i];
    }
    const dynamics::Equations er = dynamics::equationsOfMotion(sr, a),
                              ew = dynamics::equationsOfMotion(sw, b);
    EXPECT_NEAR(er.lagrangian, ew.lagrangian, 1e-12 * std::abs(er.lagrangian));
    for (int i = 0; i < sr.dof(); ++i) {
      EXPECT_NEAR(er.f[i], ew.f[map[i]], 1e-9 * er.f.norm()) << i;
      for (int j = 0; j < sr.dof(); ++j)
        EXPECT_NEAR(er.M(i, j), ew.M(map[i], map[j]), 1e-12 * er.M.norm());
    }
  }
}

}  // namespace
}  // namespace dsdsa
