// Stability chart (issue 5): orientation (c) of Test Config 1 swept over J01 and J02,
// against the conditions derived by hand in chapter4_test.cpp.
#include "analysis/chart.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis/equilibria.hpp"
#include "dsdsa_error.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

TEST(AnalysisChart, OrientationCAgainstHandDerivedConditions) {
  // Short, wide plates (the data/ch4 orientation-c-stable case): m = 5, l = 0.5, 2d = 3, L = 1.
  const double m = 5, l = 0.5, d = 1.5, L = 1, J03 = 700;
  const double Ip = m * d * d / 3, Iw = m * l * l / 12, D = L + l / 2;
  const analysis::ChartAxis a = analysis::parseChartAxis("central_body.j1_kgm2=300:900:7");
  const analysis::ChartAxis b = analysis::parseChartAxis("central_body.j2_kgm2=300:900:7");
  const Eigen::Matrix3d C = analysis::orientationFromName("x0=+Y y0=-X z0=+Z");
  auto problem = [&](double j1, double j2) {
    model::SpacecraftDescription s = testing::testConfig1(j1, j2, J03, m, l, d, L);
    s.body.reference_orientation = C;
    const model::Spacecraft check(s);  // InputError for a non-physical body: the point is invalid
    return std::make_pair(s, Eigen::VectorXd::Constant(5, 0.02));  // a few degrees off
  };
  const std::vector<analysis::ChartPoint> pts = analysis::stabilityChart(a, b, problem);
  ASSERT_EQ(pts.size(), 49u);
  int valid = 0, stable = 0;
  for (const analysis::ChartPoint& p : pts) {
    const bool body = p.a <= p.b + J03 && p.b <= p.a + J03 && J03 <= p.a + p.b;
    EXPECT_EQ(p.valid, body) << p.a << " " << p.b;
    if (!p.valid) continue;
    ++valid;
    ASSERT_TRUE(p.found);
    // (c) is the nearest equilibrium, except at J02 = J03: the body is then symmetric about
    // x0 and turning it about x0 with the plates counter-turned changes nothing, a line of
    // equilibria through (c) (K has a zero eigenvalue), along which the solve may slide.
    if (p.b != J03) {
      EXPECT_LT((p.equilibrium.orientation - C).norm(), 1e-9) << p.a << " " << p.b;
    }
    const double J1 = p.a + 2 * Ip, J2 = p.b + 2 * (Iw + m * D * D),
                 J3 = J03 + 2 * (Iw + Ip + m * D * D);
    const bool expected = J3 > J1 && J3 - J2 > 2 * Ip && J1 > J2;
    EXPECT_EQ(p.k_verdict == analysis::KVerdict::Definite, expected) << p.a << " " << p.b;
    EXPECT_EQ(p.min_k_eigenvalue > 0, expected);
    stable += expected;
  }
  EXPECT_GT(stable, 3);
  EXPECT_LT(stable, valid);
}

TEST(AnalysisChart, AxisSpecification) {
  const analysis::ChartAxis a = analysis::parseChartAxis("orbit.period_min=90:100:3");
  EXPECT_EQ(a.key, "orbit.period_min");
  EXPECT_EQ(a.values(), (std::vector<double>{90, 95, 100}));
  EXPECT_EQ(analysis::parseChartAxis("k=1:1:1").values(), std::vector<double>{1});
  for (const char* bad : {"k=1:2", "=1:2:3", "k=a:2:3", "k=1:2:0", "k=1:2:2.5", "k1:2:3"})
    EXPECT_THROW(analysis::parseChartAxis(bad), InputError) << bad;
}

}  // namespace
}  // namespace dsdsa

namespace dsdsa {
namespace {

TEST(AnalysisChart, ParallelForRunsEachIndexOnceAndRethrowsTheLowestFailure) {
  for (int jobs : {1, 2, 5}) {
    std::vector<int> calls(37, 0);
    analysis::parallelFor(37, jobs, [&](int i) { ++calls[static_cast<size_t>(i)]; });
    for (int c : calls) EXPECT_EQ(c, 1) << jobs << " jobs";
    try {
      analysis::parallelFor(20, jobs, [](int i) {
        if (i % 7 == 3) throw InputError("index " + std::to_string(i));
      });
      ADD_FAILURE() << "nothing thrown";
    } catch (const InputError& e) {
      EXPECT_STREQ(e.what(), "index 3") << jobs << " jobs";
    }
  }
  EXPECT_GE(analysis::resolveJobs(0), 1);
  EXPECT_EQ(analysis::resolveJobs(3), 3);
}

TEST(AnalysisChart, SameChartOnOneOrThreeThreads) {
  const analysis::ChartAxis a = analysis::parseChartAxis("j1=100:700:4");
  const analysis::ChartAxis b = analysis::parseChartAxis("j2=300:700:3");
  auto problem = [](double j1, double j2) {
    model::SpacecraftDescription s = testing::rigidBody(j1, j2, 600);
    const model::Spacecraft check(s);  // some points violate the triangle inequality
    return std::make_pair(s, Eigen::VectorXd::Constant(3, 0.05).eval());
  };
  const auto one = analysis::stabilityChart(a, b, problem, {}, 1);
  const auto three = analysis::stabilityChart(a, b, problem, {}, 3);
  ASSERT_EQ(one.size(), three.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].a, three[i].a);
    EXPECT_EQ(one[i].b, three[i].b);
    EXPECT_EQ(one[i].valid, three[i].valid);
    EXPECT_EQ(one[i].invalid_reason, three[i].invalid_reason);
    EXPECT_EQ(one[i].found, three[i].found);
    EXPECT_EQ(one[i].min_k_eigenvalue, three[i].min_k_eigenvalue);  // bit for bit
    EXPECT_EQ(one[i].k_verdict, three[i].k_verdict);
  }
}

}  // namespace
}  // namespace dsdsa
