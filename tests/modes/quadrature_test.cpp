// Gauss-Legendre rules on [0, 1] used for the modal integrals (docs/model.md section 2).
#include "modes/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using dsdsa::modes::gaussLegendre;
using dsdsa::modes::quadratureOrderFor;
using dsdsa::modes::QuadratureRule;

// Sum of n positive weights: round-off of order eps per weight, n eps = 4e-14 at worst for
// n = 200; measured below 4e-16, so 1e-14.
constexpr double kSum = 1e-14;
// Nodes from Newton to round-off: a few eps (the rule is mirrored, so symmetric exactly).
constexpr double kNode = 1e-15;

double integrate(const QuadratureRule& r, int degree) {  // sum w x^degree
  double s = 0.0;
  for (std::size_t q = 0; q < r.nodes.size(); ++q) s += r.weights[q] * std::pow(r.nodes[q], degree);
  return s;
}

TEST(ModesQuadrature, NodesIncreasingWeightsPositiveSumToOne) {
  for (int n = 1; n <= 200; ++n) {
    const QuadratureRule r = gaussLegendre(n);
    ASSERT_EQ(r.nodes.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(r.weights.size(), static_cast<std::size_t>(n));
    double sum = 0.0;
    for (int q = 0; q < n; ++q) {
      EXPECT_GT(r.nodes[q], 0.0);
      EXPECT_LT(r.nodes[q], 1.0);
      EXPECT_GT(r.weights[q], 0.0);
      if (q > 0) {
        EXPECT_GT(r.nodes[q], r.nodes[q - 1]) << "n = " << n;
      }
      EXPECT_EQ(r.nodes[q] + r.nodes[n - 1 - q], 1.0) << "n = " << n;
      EXPECT_EQ(r.weights[q], r.weights[n - 1 - q]) << "n = " << n;
      sum += r.weights[q];
    }
    EXPECT_NEAR(sum, 1.0, kSum) << "n = " << n;
  }
}

TEST(ModesQuadrature, KnownLowOrderRules) {
  const QuadratureRule r2 = gaussLegendre(2);
  EXPECT_NEAR(r2.nodes[0], 0.5 - 0.5 / std::sqrt(3.0), kNode);
  EXPECT_NEAR(r2.weights[0], 0.5, kNode);
  const QuadratureRule r3 = gaussLegendre(3);
  EXPECT_NEAR(r3.nodes[0], 0.5 - 0.5 * std::sqrt(0.6), kNode);
  EXPECT_EQ(r3.nodes[1], 0.5);
  EXPECT_NEAR(r3.weights[0], 5.0 / 18.0, kNode);
  EXPECT_NEAR(r3.weights[1], 8.0 / 18.0, kNode);
}

// Exact up to degree 2n - 1; at degree 2n the error is the Gauss remainder
// (n!)^4 / ((2n + 1) ((2n)!)^2), which also shows the nodes are the Gauss ones.
TEST(ModesQuadrature, DegreeOfExactness) {
  for (int n : {1, 2, 3, 5, 8, 12}) {
    const QuadratureRule r = gaussLegendre(n);
    for (int d = 0; d <= 2 * n - 1; ++d) {
      EXPECT_NEAR(integrate(r, d), 1.0 / (d + 1), 1e-15) << "n = " << n << ", degree " << d;
    }
    const double fact = std::tgamma(n + 1.0);
    const double fact2 = std::tgamma(2.0 * n + 1.0);
    const double remainder = std::pow(fact, 4) / ((2 * n + 1) * fact2 * fact2);
    EXPECT_NEAR(1.0 / (2 * n + 1) - integrate(r, 2 * n), remainder, 1e-15 + 1e-10 * remainder)
        << "n = " << n;
  }
}

TEST(ModesQuadrature, OrderForModes) {
  EXPECT_GE(quadratureOrderFor(0), 16);
  for (int m = 1; m <= 50; ++m) EXPECT_GT(quadratureOrderFor(m), quadratureOrderFor(m - 1));
  EXPECT_EQ(quadratureOrderFor(10), 36);  // 2 max_mode + 16, as documented
}

TEST(ModesQuadrature, RejectBadOrders) {
  EXPECT_THROW(gaussLegendre(0), std::invalid_argument);
  EXPECT_THROW(quadratureOrderFor(-1), std::invalid_argument);
}

}  // namespace
