// The equivalent potential and its AD derivatives (issue 5): Hessian against central
// differences, and thesis eq. 4.7, [D] = [K], against the linearized equations of motion.
#include <gtest/gtest.h>

#include <random>

#include "analysis/equilibria.hpp"
#include "analysis/equivalent_potential.hpp"
#include "analysis/linearize.hpp"
#include "model/bryant.hpp"
#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

using testing::kDeg;

// A spacecraft with every kind of coordinate: Test Config 1's free plates plus a flexible
// beam with modes both ways at an oblique hinge.
model::SpacecraftDescription mixed() {
  model::SpacecraftDescription d = testing::testConfig1();
  model::Appendage b;
  b.name = "beam";
  b.mass_kg = 5;
  b.length_m = 4;
  b.ei_x_nm2 = 2.0;
  b.ei_y_nm2 = 3.0;
  b.modes_x = 1;
  b.modes_y = 1;
  b.hinge_body_m = {0.2, 0.5, 0.3};
  b.nominal_orientation = testing::rotY(0.4) * testing::rotX(-0.7);
  b.length = model::Profile::constant(4);
  d.appendages.push_back(b);
  return d;
}

TEST(AnalysisPotential, HessianMatchesCentralDifferences) {
  const model::Spacecraft sc(mixed());
  const int n = sc.dof();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = i < 5 ? u(rng) : 0.05 * u(rng);
    const analysis::PotentialDerivatives D = analysis::potentialDerivatives(sc, q);
    EXPECT_NEAR(D.value, analysis::equivalentPotential(sc, q), 1e-12 * std::abs(D.value));
    // Central differences of V_e (double route): error O(h^2 V''''), round-off O(eps V / h^2).
    const double h = 1e-4;
    const double tol =
        1e-5 * D.hessian.cwiseAbs().maxCoeff();  // h^2 = 1e-8 times O(1e3) derivatives
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const double gi =
          (analysis::equivalentPotential(sc, qp) - analysis::equivalentPotential(sc, qm)) / (2 * h);
      EXPECT_NEAR(D.gradient[i], gi, tol) << "gradient " << sc.layout().names[i];
      for (int j = 0; j < n; ++j) {
        auto V = [&](double di, double dj) {
          Eigen::VectorXd x = q;
          x[i] += di;
          x[j] += dj;
          return analysis::equivalentPotential(sc, x);
        };
        const double hij = (V(h, h) - V(h, -h) - V(-h, h) + V(-h, -h)) / (4 * h * h);
        EXPECT_NEAR(D.hessian(i, j), hij, tol)
            << sc.layout().names[i] << "," << sc.layout().names[j];
      }
    }
  }
}

// Thesis eq. 4.7: the stiffness of the linearized equations of motion (central differences
// of f, an independent AD route) equals the Hessian of V_e at a relative equilibrium.
TEST(AnalysisPotential, StiffnessOfLinearizedEquationsIsHessian) {
  const model::SpacecraftDescription d = mixed();
  const std::optional<analysis::Equilibrium> e =
      analysis::refineEquilibrium(d, Eigen::VectorXd::Zero(model::Spacecraft(d).dof()));
  ASSERT_TRUE(e.has_value());
  const model::Spacecraft sc(analysis::withChart(d, e->chart));
  model::State s;
  s.q = e->q;
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  const analysis::Linearization lin = analysis::linearize(sc, s, 1e-5);
  // f at the equilibrium vanishes: the static equations agree with grad V_e = 0.
  EXPECT_LT(dynamics::equationsOfMotion(sc, s).f.norm(), 1e-9 * lin.K.cwiseAbs().maxCoeff());
  const Eigen::MatrixXd& K = e->stability.lin.K;
  // Central differences with h = 1e-5: truncation h^2 f''' ~ 1e-10, round-off eps f / h ~ 1e-11
  // (relative).
  EXPECT_LT((lin.K - K).cwiseAbs().maxCoeff(), 1e-7 * K.cwiseAbs().maxCoeff()) << lin.K << "\n\n"
                                                                               << K;
  EXPECT_LT((lin.G - e->stability.lin.G).cwiseAbs().maxCoeff(), 1e-7 * lin.G.cwiseAbs().maxCoeff());
}

TEST(AnalysisPotential, FreezingAndCircularOrbitOnly) {
  model::SpacecraftDescription d = testing::rigidBody(300, 500, 700, 0.1);
  EXPECT_THROW(analysis::findEquilibria(d), InputError);
  model::SpacecraftDescription p = testing::sfu('A', 10);
  p.appendages[0].length = model::Profile::constantRate(1, 10, 60, 900);
  EXPECT_THROW(analysis::findEquilibria(p), InputError);  // prescribed motion not frozen
  const model::Spacecraft frozen(analysis::frozenDescription(p, 600));
  EXPECT_FALSE(frozen.hasPrescribedMotion());
  EXPECT_NEAR(frozen.appendages()[0].length.value(0.0), 1 + 9 * 540.0 / 900, 1e-12);
}

TEST(AnalysisPotential, BryantAnglesRoundTripAndMatchTheKinematics) {
  const model::Spacecraft sc(testing::rigidBody(300, 500, 700));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int t = 0; t < 20; ++t) {
    Eigen::VectorXd q(3);
    q << u(rng), u(rng) / 2.2, u(rng);
    const Eigen::Matrix3d A = model::bryantMatrix(q[0], q[1], q[2]);
    EXPECT_LT((A - dynamics::orbitalToBody(sc, q)).norm(), 1e-14);
    EXPECT_LT((q - model::bryantAngles(A)).norm(), 1e-12);
  }
  EXPECT_EQ(analysis::orientationName(analysis::orientationFromName("x0=+X y0=+Z z0=-Y")),
            "x0=+X y0=+Z z0=-Y");
  EXPECT_THROW(analysis::orientationFromName("x0=+X y0=+X z0=-Y"), InputError);
}

}  // namespace
}  // namespace dsdsa
