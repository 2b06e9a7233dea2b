// The shortening integrals H_ab(xi) = int_0^xi phi_a' phi_b' of the geometric stiffening
// (docs/model.md section 2.3).
#include "modes/shortening.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "modes/modal_integrals.hpp"
#include "modes/mode_shapes.hpp"

namespace {

using namespace dsdsa::modes;

Eigen::VectorXd cantileverSlopes(int n, double x) {
  Eigen::VectorXd s(n);
  for (int j = 1; j <= n; ++j) s[j - 1] = cantilever(j, x).d1;
  return s;
}

TEST(ModesShortening, AtTheTipTheyAreTheSlopeGramMatrix) {
  const int n = 4;
  const QuadratureRule rule = gaussLegendre(quadratureOrderFor(2 * n));
  const Eigen::MatrixXd H =
      shorteningIntegrals([&](double x) { return cantileverSlopes(n, x); }, 1.0, rule);
  const CantileverIntegrals c = cantileverIntegrals(n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double scale = cantileverRoot(a + 1) * cantileverRoot(b + 1);
      EXPECT_NEAR(H(a, b), c.d1_d1(a, b), 1e-12 * scale) << a << " " << b;
      EXPECT_DOUBLE_EQ(H(a, b), H(b, a));  // symmetric to round-off
    }
}

TEST(ModesShortening, GrowFromZeroAtTheRootAsTheSquaredSlope) {
  // phi_j(xi) ~ k^2 xi^2 near the clamped root: H_jj(xi) ~ 4/3 k^4 xi^3.
  const QuadratureRule rule = gaussLegendre(20);
  const auto slopes = [](double x) { return cantileverSlopes(2, x); };
  EXPECT_EQ(shorteningIntegrals(slopes, 0.0, rule).cwiseAbs().maxCoeff(), 0.0);
  const double xi = 1e-3, k1 = cantileverRoot(1);
  EXPECT_NEAR(
      shorteningIntegrals(slopes, xi, rule)(0, 0) / (4.0 / 3.0 * std::pow(k1, 4) * xi * xi * xi),
      1.0, 1e-2);
  // Monotone: the integrand of H_jj is a square.
  double last = 0.0;
  for (double x = 0.1; x <= 1.0; x += 0.1) {
    const double h = shorteningIntegrals(slopes, x, rule)(1, 1);
    EXPECT_GT(h, last);
    last = h;
  }
  EXPECT_THROW(shorteningIntegrals(slopes, 1.5, rule), std::invalid_argument);
}

}  // namespace
