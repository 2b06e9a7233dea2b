// Thesis Chapter 4: Test Config 1 about its six stationary orientations (a)-(f), and
// gyroscopic stabilisation of a rigid body in the DeBra-Delp region (issue 5).
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "dynamics/integrate.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using testing::kDeg;

// The six orientations of docs/model.md section 5 (body axes along the orbital axes).
const char* const kSix[6] = {"x0=+X y0=+Y z0=+Z", "x0=+X y0=+Z z0=-Y", "x0=+Y y0=-X z0=+Z",
                             "x0=+Y y0=+Z z0=+X", "x0=-Z y0=+X z0=-Y", "x0=+Z y0=+Y z0=-X"};

struct Config1 {
  double J01, J02, J03, m, l, d, L;
};

// Hand derivation from docs/model.md (sections 1, 3, 5). At q' = 0 in a circular orbit
// V_e / n^2 = 1/2 (3 J_XX - J_ZZ) + const, with J_XX, J_ZZ the system's moments about the
// local vertical and the orbit normal (MacCullagh plus T0 = 1/2 n^2 J_ZZ). For a part with
// principal axes along the orbital axes and moments J_X, J_Y, J_Z about them, a small
// rotation about X, Y, Z has the stiffness
//     k_X = J_Z - J_Y,   k_Y = 4 (J_Z - J_X),   k_Z = 3 (J_Y - J_X).
// Small libration angles in a chart centred on the orientation are rotations about X, Y, Z
// (yaw, roll, pitch), so K_lib = diag(k_X, k_Y, k_Z) of the system moments J* (central body
// plus plates): J1* = J01 + 2 Ip, J2* = J02 + 2 (Iw + m D^2), J3* = J03 + 2 (Iw + Ip + m D^2),
// Ip = m d^2/3 (plate about its long axis), Iw = m l^2/12, D = L + l/2.
// Each plate turns about x0 (its CM on that axis, so only its central moments in the
// y0-z0 plane rotate: Iw about y0 (its width), Iw + Ip about z0 (its normal)). If x0 lies
// along orbital axis a with sign s, and plate i's alpha is about s_i x0 (s_1 = +1,
// s_2 = -1: plate 2's z_i is -x0), its potential depends on the total rotation
// (theta_a + s s_i alpha_i), so with k_p = k_a of the plate's moments:
//     K(alpha_i, alpha_i) = k_p,   K(lib_a, alpha_i) = s s_i k_p.
// (a) x0 +X, y0 +Y, z0 +Z: J_X,Y,Z = J1*, J2*, J3*; a = X, k_p = (Iw + Ip) - Iw = Ip:
//     K = [[J3*-J2*, 0, 0, Ip, -Ip], [0, 4(J3*-J1*), 0,0,0], [0,0, 3(J2*-J1*), 0,0],
//          [Ip, 0,0, Ip, 0], [-Ip, 0,0,0, Ip]]  (as in tests/dynamics, alpha_2 = -b2).
//     Positive definite <=> J3* - J2* > 2 Ip (Schur complement of the plates; = J03 > J02),
//     J3* > J1*, J2* > J1*.
// (c) x0 +Y, y0 -X, z0 +Z: J_X,Y,Z = J2*, J1*, J3*; a = Y, k_p = 4 ((Iw + Ip) - Iw) = 4 Ip:
//     K = diag(J3*-J1*, 4(J3*-J2*), 3(J1*-J2*), 4Ip, 4Ip), K(roll, alpha_i) = +-4 Ip.
//     Positive definite <=> J3* > J1*, J3* - J2* > 2 Ip, J1* > J2*.
// (e) x0 -Z, y0 +X, z0 -Y: J_X,Y,Z = J2*, J3*, J1*; a = Z, s = -1, k_p = 3 ((Iw+Ip) - Iw) = 3 Ip:
//     K = diag(J1*-J3*, 4(J1*-J2*), 3(J3*-J2*), 3Ip, 3Ip), K(pitch, alpha_i) = -+3 Ip.
//     Positive definite <=> J1* > J3*, J1* > J2*, J3* - J2* > 2 Ip.
// (b), (d), (f): the plate normal z0 lies in the plane of the orbital axes other than a
// with the larger-weight axis swapped, so k_p = -Ip, -4 Ip, -3 Ip < 0: never stable.
Eigen::MatrixXd expectedK(const Config1& c, const Eigen::Matrix3d& A) {
  const double Ip = c.m * c.d * c.d / 3, Iw = c.m * c.l * c.l / 12, D = c.L + c.l / 2;
  const Eigen::Vector3d Jsys(c.J01 + 2 * Ip, c.J02 + 2 * (Iw + c.m * D * D),
                             c.J03 + 2 * (Iw + Ip + c.m * D * D));
  const Eigen::Vector3d Jplate(Ip, Iw, Iw + Ip);  // central moments about x0, y0, z0
  auto aboutOrbital = [&](const Eigen::Vector3d& Jb) {
    Eigen::Vector3d Jo = Eigen::Vector3d::Zero();
    for (int o = 0; o < 3; ++o)
      for (int i = 0; i < 3; ++i) Jo[o] += Jb[i] * A(i, o) * A(i, o);
    return Jo;
  };
  auto stiff = [](const Eigen::Vector3d& J) {
    return Eigen::Vector3d(J[2] - J[1], 4 * (J[2] - J[0]), 3 * (J[1] - J[0]));
  };
  const Eigen::Vector3d ks = stiff(aboutOrbital(Jsys)), kp3 = stiff(aboutOrbital(Jplate));
  int a = 0;
  A.row(0).cwiseAbs().maxCoeff(&a);
  const double s = A(0, a), kp = kp3[a];
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(5, 5);
  K.diagonal() << ks[0], ks[1], ks[2], kp, kp;
  K(a, 3) = K(3, a) = s * kp;
  K(a, 4) = K(4, a) = -s * kp;
  return K;
}

analysis::StabilityReport atOrientation(const model::SpacecraftDescription& d,
                                        const Eigen::Matrix3d& A, double* grad_norm) {
  const model::Spacecraft sc(analysis::withChart(d, A));
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  *grad_norm = analysis::potentialDerivatives(sc, q).gradient.norm();
  return analysis::analyseStability(sc, q);
}

TEST(AnalysisTestConfig1, RandomParametersAgreeWithHandDerivedConditions) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> J(100, 1500), m(1, 40), l(0.5, 4), dd(0.1, 2.5), L(0.3, 2);
  int stable_count[6] = {0}, tried = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const Config1 c{J(rng), J(rng), J(rng), m(rng), l(rng), dd(rng), L(rng)};
    if (c.J01 > c.J02 + c.J03 || c.J02 > c.J01 + c.J03 || c.J03 > c.J01 + c.J02)
      continue;  // not a body
    const model::SpacecraftDescription d =
        testing::testConfig1(c.J01, c.J02, c.J03, c.m, c.l, c.d, c.L);
    const double Ip = c.m * c.d * c.d / 3, Iw = c.m * c.l * c.l / 12, D = c.L + c.l / 2;
    const double J1 = c.J01 + 2 * Ip, J2 = c.J02 + 2 * (Iw + c.m * D * D),
                 J3 = c.J03 + 2 * (Iw + Ip + c.m * D * D);
    const bool conditions[6] = {J3 - J2 > 2 * Ip && J3 > J1 && J2 > J1, false,
                                J3 > J1 && J3 - J2 > 2 * Ip && J1 > J2, false,
                                J1 > J3 && J1 > J2 && J3 - J2 > 2 * Ip, false};
    ++tried;
    for (int k = 0; k < 6; ++k) {
      const Eigen::Matrix3d A = analysis::orientationFromName(kSix[k]);
      double gn = 0;
      const analysis::StabilityReport r = atOrientation(d, A, &gn);
      const double scale = J3;
      EXPECT_LT(gn, 1e-12 * scale) << kSix[k] << " is not stationary";
      // The AD Hessian against the hand-derived K (the plate inertia is integrated by
      // quadrature: exact for these polynomial moments up to round-off).
      const Eigen::MatrixXd Kx = expectedK(c, A);
      EXPECT_LT((r.lin.K - Kx).cwiseAbs().maxCoeff(), 1e-9 * scale) << kSix[k] << "\n"
                                                                    << r.lin.K << "\n\n"
                                                                    << Kx;
      const bool stable = r.k_verdict == analysis::KVerdict::Definite;
      EXPECT_EQ(stable, conditions[k]) << "(" << char('a' + k) << ") " << kSix[k];
      stable_count[k] += stable;
      if (k % 2 == 1) {  // (b), (d), (f): a plate coordinate is among the unstable ones
        bool plate = false;
        for (const std::string& s : r.k_negative_coordinates)
          plate |= s.find("alpha") != std::string::npos;
        EXPECT_TRUE(plate) << kSix[k];
      }
    }
  }
  // The random sets exercise both outcomes of (a), (c) and (e).
  for (int k : {0, 2, 4}) {
    EXPECT_GT(stable_count[k], 0) << char('a' + k);
    EXPECT_LT(stable_count[k], tried) << char('a' + k);
  }
}

TEST(AnalysisTestConfig1, SearchFindsTheSixOrientations) {
  analysis::SearchOptions opt;
  opt.starts = 250;
  opt.random_free_angles = false;  // plates start at alpha = 0, the thesis' six
  const Config1 c{500, 600, 700, 20, 3, 0.5, 1};
  const model::SpacecraftDescription d =
      testing::testConfig1(c.J01, c.J02, c.J03, c.m, c.l, c.d, c.L);
  const std::vector<analysis::Equilibrium> eq = analysis::findEquilibria(d, opt);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Matrix3d A = analysis::orientationFromName(kSix[k]);
    const analysis::Equilibrium* hit = nullptr;
    for (const analysis::Equilibrium& e : eq) {
      // plates at 0 or 180 deg (the same plate)
      const bool plates_nominal =
          std::abs(std::sin(e.q[3])) < 1e-9 && std::abs(std::sin(e.q[4])) < 1e-9;
      if ((e.orientation - A).norm() < 1e-9 && plates_nominal) hit = &e;
    }
    ASSERT_NE(hit, nullptr) << "(" << char('a' + k) << ") " << kSix[k] << " not found among "
                            << eq.size() << " equilibria";
    std::ostringstream found;
    found << "(" << char('a' + k) << ") " << kSix[k] << "  K verdict "
          << analysis::name(hit->stability.k_verdict) << ", linear "
          << analysis::name(hit->stability.linear_verdict) << ", K eigenvalues "
          << hit->stability.k_eigenvalues.transpose();
    SCOPED_TRACE(found.str());
    // The search's K (in its reporting chart) has the same inertia (signs) as the
    // hand-derived one (congruent matrices, Sylvester).
    const Eigen::VectorXd ev =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(expectedK(c, A)).eigenvalues();
    EXPECT_EQ(hit->stability.k_verdict, analysis::classifyStiffness(ev)) << kSix[k];
    int neg_found = 0, neg_expected = 0;
    for (int i = 0; i < 5; ++i) {
      neg_found += hit->stability.k_eigenvalues[i] < 0;
      neg_expected += ev[i] < 0;
    }
    EXPECT_EQ(neg_found, neg_expected) << kSix[k];
  }
}

// DeBra-Delp region: moments 0.505, 1, 0.5 (x 1000 kg m^2) about LV, LH, ON.
TEST(AnalysisDeBraDelp, GyroscopicallyStableWithIndefiniteK) {
  const model::SpacecraftDescription d = testing::rigidBody(505, 1000, 500);
  const std::optional<analysis::Equilibrium> e =
      analysis::refineEquilibrium(d, Eigen::VectorXd::Zero(3));
  ASSERT_TRUE(e.has_value());
  EXPECT_LT(e->q.norm(), 1e-12);
  EXPECT_EQ(e->stability.k_verdict, analysis::KVerdict::Indefinite);
  EXPECT_EQ(e->stability.linear_verdict, analysis::LinearVerdict::Stable);
  ASSERT_EQ(e->stability.k_negative_coordinates.size(), 2u);  // yaw and roll stiffness negative

  // Nonlinear check: 0.5 deg in each angle stays within 10 deg for 10 orbits.
  auto maxAngle = [](const model::SpacecraftDescription& desc, double orbits) {
    const model::Spacecraft sc(desc);
    model::State s0;
    s0.q = Eigen::VectorXd::Constant(3, 0.5 * kDeg);
    s0.qd = Eigen::VectorXd::Zero(3);
    std::vector<double> th;
    for (double t = 0; t <= orbits * 2 * M_PI; t += 0.05) th.push_back(t);
    dynamics::IntegratorOptions o;
    o.rtol = 1e-9;
    o.atol = 1e-11;
    o.angle_limit_rad = 60 * kDeg;
    const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, th, o);
    double worst = 0;
    for (const model::State& s : r.samples) worst = std::max(worst, s.q.cwiseAbs().maxCoeff());
    return r.stopped ? INFINITY : worst;
  };
  const double worst = maxAngle(d, 10);
  EXPECT_LT(worst, 10 * kDeg) << "DeBra-Delp: max angle over 10 orbits " << worst / kDeg << " deg";
  // The criterion discriminates: just outside the region (J_Z > J_X, so kr > 0 > ky and one
  // negative stiffness: kr = 0.02, ky = -0.96) the same start leaves 10 deg, and both verdicts say
  // unstable.
  const model::SpacecraftDescription out = testing::rigidBody(500, 1000, 520);
  const std::optional<analysis::Equilibrium> eo =
      analysis::refineEquilibrium(out, Eigen::VectorXd::Zero(3));
  ASSERT_TRUE(eo.has_value());
  EXPECT_EQ(eo->stability.linear_verdict, analysis::LinearVerdict::Unstable);
  const double worst_unstable = maxAngle(out, 10);
  EXPECT_GT(worst_unstable, 10 * kDeg)
      << "outside the region: max angle " << worst_unstable / kDeg << " deg";
}

}  // namespace
}  // namespace dsdsa
