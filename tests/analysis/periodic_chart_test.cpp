// Floquet charts in (e, key) and periodic solutions with appendages (issue 17).
#include "analysis/periodic_chart.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/equivalent_potential.hpp"
#include "dynamics/integrate.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

TEST(AnalysisPeriodicChart, CircularRowMatchesTheLinearVerdictsAndGrowthRates) {
  // Key: the moment about x0 (along the local vertical) with J2 = 500, J3 = 580 about y0, z0.
  // J1 = 100: the Lagrange configuration (stable); J1 = 550 > J2: pitch unstable.
  const analysis::ChartAxis e = analysis::parseChartAxis("eccentricity=0:0.04:2");
  const analysis::ChartAxis key = analysis::parseChartAxis("j1_kgm2=100:550:2");
  auto problem = [](double j1) {
    return std::make_pair(testing::rigidBody(j1, 500, 580), Eigen::VectorXd::Zero(3).eval());
  };
  const std::vector<analysis::PeriodicChartPoint> pts = analysis::periodicChart(e, key, problem);
  ASSERT_EQ(pts.size(), 4u);
  for (const analysis::PeriodicChartPoint& p : pts) {
    SCOPED_TRACE("e = " + std::to_string(p.eccentricity) + ", J1 = " + std::to_string(p.key));
    EXPECT_TRUE(p.valid && p.found && p.converged);
    EXPECT_NEAR(p.solution.floquet.multiplier_product, 1.0, 1e-8);
    const analysis::StabilityReport& lin = p.solution.origin.stability;
    if (p.eccentricity == 0.0) {
      // The equilibrium's monodromy is exp(2 pi A): |mu|max = exp(2 pi max Re s).
      EXPECT_NEAR(std::log(p.max_abs_multiplier), 2 * M_PI * std::max(0.0, lin.max_real_part),
                  1e-6);
      EXPECT_EQ(p.verdict == analysis::FloquetVerdict::Stable,
                lin.linear_verdict == analysis::LinearVerdict::Stable);
    }
    // The chart's rows are the continuation's: the same as a direct call at that e.
    model::SpacecraftDescription d = testing::rigidBody(p.key, 500, 580, p.eccentricity);
    const analysis::PeriodicSolution direct =
        analysis::continuePeriodicSolution(d, p.solution.origin);
    EXPECT_LT((direct.qd0 - p.solution.qd0).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_EQ(direct.floquet.verdict, p.verdict);
  }
  EXPECT_EQ(pts[0].verdict, analysis::FloquetVerdict::Stable);    // e = 0, J1 = 100
  EXPECT_EQ(pts[1].verdict, analysis::FloquetVerdict::Unstable);  // e = 0, J1 = 550
  EXPECT_EQ(pts[3].verdict, analysis::FloquetVerdict::Unstable);  // e = 0.04, J1 = 550
}

TEST(AnalysisPeriodicChart, NonPhysicalKeyValuesAreInvalid) {
  const analysis::ChartAxis e = analysis::parseChartAxis("eccentricity=0.01:0.01:1");
  const analysis::ChartAxis key = analysis::parseChartAxis("j1_kgm2=100:2000:2");
  auto problem = [](double j1) {
    model::SpacecraftDescription d = testing::rigidBody(j1, 500, 580);
    const model::Spacecraft sc(d);  // validates: 2000 > 500 + 580 is not a body
    return std::make_pair(d, Eigen::VectorXd::Zero(3).eval());
  };
  const std::vector<analysis::PeriodicChartPoint> pts = analysis::periodicChart(e, key, problem);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_TRUE(pts[0].valid);
  EXPECT_FALSE(pts[1].valid);
  EXPECT_FALSE(pts[1].invalid_reason.empty());
}

TEST(AnalysisPeriodic, TestConfig1WithFreePlatesInAnEllipticOrbit) {
  // Orientation (a) with both plates free (data/ch4/orientation-a-stable's parameters).
  model::SpacecraftDescription d = testing::testConfig1();
  d.orbit.eccentricity = 0.01;  // small: each Newton iteration costs ~1 s of CPU here
  const std::optional<analysis::Equilibrium> eq =
      analysis::refineEquilibrium(analysis::circularDescription(d), Eigen::VectorXd::Zero(5));
  ASSERT_TRUE(eq.has_value());
  const analysis::PeriodicSolution p = analysis::continuePeriodicSolution(d, *eq);
  ASSERT_TRUE(p.converged) << p.eccentricity;
  EXPECT_LT(p.closure, 1e-11);
  // For a conservative system the multipliers' product is 1.
  EXPECT_NEAR(p.floquet.multiplier_product, 1.0, 1e-8);
  // The project's integrator returns to the initial state after one orbit.
  const model::Spacecraft sc(analysis::withChart(d, p.chart));
  model::State s0;
  s0.q = p.q0;
  s0.qd = p.qd0;
  dynamics::IntegratorOptions o;
  o.rtol = 1e-13;
  o.atol = 1e-14;
  o.method = dynamics::Method::Rkf78;
  const dynamics::IntegrationResult r = dynamics::integrate(sc, s0, {0.0, 2 * M_PI}, o);
  ASSERT_FALSE(r.stopped) << r.stop_reason;
  EXPECT_LT((r.samples.back().q - s0.q).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((r.samples.back().qd - s0.qd).cwiseAbs().maxCoeff(), 1e-9);
  // Planar: yaw and roll stay zero by the symmetry of orientation (a) (the plates turn
  // about x0, in the orbit plane's normal plane only through roll, which is not excited).
  EXPECT_LT(p.q0.head(2).cwiseAbs().maxCoeff(), 1e-10);
  // The eccentricity forcing drives pitch: at perigee pitch = 0 with rate near the linear
  // forced response 2 e / (3 K - 1), K = (J2* - J1*) / J3* of the system moments (plates
  // included; chapter4_test's J*): 3 K - 1 = 0.15, pitch near resonance, so only 20%.
  const double Ip = 20 * 0.25 / 3, Iw = 20 * 9 / 12.0, D = 1 + 1.5;
  const double J1 = 500 + 2 * Ip, J2 = 600 + 2 * (Iw + 20 * D * D),
               J3 = 700 + 2 * (Iw + Ip + 20 * D * D), K = (J2 - J1) / J3;
  EXPECT_LT(std::abs(p.q0[2]), 1e-10);
  EXPECT_NEAR(p.qd0[2], 2 * 0.01 / (3 * K - 1), 0.2 * 2 * 0.01 / (3 * K - 1));
}

}  // namespace
}  // namespace dsdsa
