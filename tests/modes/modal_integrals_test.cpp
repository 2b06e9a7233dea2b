// Modal integrals over [0, 1] (docs/model.md section 2; thesis eq. 3.9).
#include "modes/modal_integrals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "modes/mode_shapes.hpp"
#include "modes/quadrature.hpp"

namespace {

using namespace dsdsa::modes;

constexpr int kModes = 10;
// The thesis prints 4 decimals: half a unit in the last one.
constexpr double kPrinted = 5e-5;
// A quadrature sum of ~40 O(1) terms is exact to round-off, a few 1e-16 (measured below
// 2e-15 up to mode 12); integrals of derivatives are compared relative to their k scales.
constexpr double kIntegral = 1e-12;
// Doubling the quadrature order must not change any (scaled) integral by more than this.
constexpr double kConverged = 1e-13;

double kron(int i, int j) { return i == j ? 1.0 : 0.0; }
double k(int j) { return cantileverRoot(j); }                        // cantilever mode j
double m(int idx) { return idx < 2 ? 1.0 : freeFreeRoot(idx - 1); }  // free-free index scale

TEST(ModesIntegrals, ThesisValuesOfEquation39) {
  const CantileverIntegrals c = cantileverIntegrals(1);
  EXPECT_NEAR(c.phi(0), 0.7830, kPrinted);
  EXPECT_NEAR(c.xi_phi(0), 0.5688, kPrinted);
}

TEST(ModesIntegrals, MeanOfCantileverModesInClosedForm) {  // int phi_j = 2 s_j / k_j
  const CantileverIntegrals c = cantileverIntegrals(kModes);
  for (int j = 1; j <= kModes; ++j) {
    EXPECT_NEAR(c.phi(j - 1), 2.0 * cantileverRatio(j) / k(j), kIntegral) << "j = " << j;
  }
}

TEST(ModesIntegrals, CantileverOrthonormality) {
  const CantileverIntegrals c = cantileverIntegrals(kModes);
  for (int i = 1; i <= kModes; ++i) {
    for (int j = 1; j <= kModes; ++j) {
      EXPECT_NEAR(c.phi_phi(i - 1, j - 1), kron(i, j), kIntegral) << i << ", " << j;
      // int phi_i'' phi_j'' = k_i^4 delta_ij, relative to k_i^2 k_j^2.
      EXPECT_NEAR(c.d2_d2(i - 1, j - 1) / (k(i) * k(i) * k(j) * k(j)), kron(i, j), kIntegral)
          << i << ", " << j;
    }
  }
}

// By parts, int xi (phi_i phi_j)' = phi_i(1) phi_j(1) - int phi_i phi_j = 4 (-1)^(i+j) - delta.
TEST(ModesIntegrals, DeploymentIntegralByParts) {
  const CantileverIntegrals c = cantileverIntegrals(kModes);
  for (int i = 1; i <= kModes; ++i) {
    for (int j = 1; j <= kModes; ++j) {
      const double sum = c.xi_d1_phi(i - 1, j - 1) + c.xi_d1_phi(j - 1, i - 1);
      const double expected = ((i + j) % 2 == 0 ? 4.0 : -4.0) - kron(i, j);
      EXPECT_NEAR(sum, expected, kIntegral * std::max(k(i), k(j))) << i << ", " << j;
    }
  }
  // Orientation: entry (i, j) is int xi phi_i' phi_j.
  const QuadratureRule r = gaussLegendre(quadratureOrderFor(kModes));
  double direct = 0.0;
  for (std::size_t q = 0; q < r.nodes.size(); ++q) {
    const double x = r.nodes[q];
    direct += r.weights[q] * x * cantilever(1, x).d1 * cantilever(3, x).f;
  }
  EXPECT_NEAR(c.xi_d1_phi(0, 2), direct, kIntegral * k(3));
  EXPECT_GT(std::abs(c.xi_d1_phi(0, 2) - c.xi_d1_phi(2, 0)), 0.1);  // not symmetric
}

TEST(ModesIntegrals, FreeFreeOrthonormality) {
  const int n = kModes + 1;  // indices 0..10: the two rigid shapes and elastic modes 1..9
  const FreeFreeIntegrals f = freeFreeIntegrals(n);
  for (int a = 0; a < n; ++a) {
    EXPECT_NEAR(f.psi(a), kron(a, 0), kIntegral) << "index " << a;
    for (int b = 0; b < n; ++b) {
      EXPECT_NEAR(f.psi_psi(a, b), kron(a, b), kIntegral) << a << ", " << b;
      const double stiff = a < 2 ? 0.0 : kron(a, b);  // m^4 delta, rigid shapes 0
      EXPECT_NEAR(f.d2_d2(a, b) / (m(a) * m(a) * m(b) * m(b)), stiff, kIntegral) << a << ", " << b;
    }
  }
  EXPECT_NEAR(f.d1_d1(1, 1), 12.0, kIntegral);  // (2 sqrt 3)^2
}

/// The textbook cosh - cos - s (sinh - sin), for contrast.
double textbook(int j, double x) {
  const double kj = k(j);
  const double s = (std::cosh(kj) + std::cos(kj)) / (std::sinh(kj) + std::sin(kj));
  return std::cosh(kj * x) - std::cos(kj * x) - s * (std::sinh(kj * x) - std::sin(kj * x));
}

// Mode 12 (k = 36.9, cosh k = 5e15): the textbook form cancels every digit away.
TEST(ModesIntegrals, HighModeOrthonormality) {
  constexpr int kHigh = 12;
  const CantileverIntegrals c = cantileverIntegrals(kHigh);
  for (int i = 1; i <= kHigh; ++i) {
    EXPECT_NEAR(c.phi_phi(i - 1, kHigh - 1), kron(i, kHigh), kIntegral) << "i = " << i;
    EXPECT_NEAR(c.d2_d2(i - 1, kHigh - 1) / (k(i) * k(i) * k(kHigh) * k(kHigh)), kron(i, kHigh),
                kIntegral)
        << "i = " << i;
  }
  const FreeFreeIntegrals f = freeFreeIntegrals(kHigh + 2);  // elastic free-free mode 12
  EXPECT_NEAR(f.psi_psi(kHigh + 1, kHigh + 1), 1.0, kIntegral);
  EXPECT_NEAR(f.psi_psi(kHigh + 1, kHigh), 0.0, kIntegral);

  const QuadratureRule r = gaussLegendre(quadratureOrderFor(kHigh));
  double norm = 0.0;
  for (std::size_t q = 0; q < r.nodes.size(); ++q) {
    norm += r.weights[q] * std::pow(textbook(kHigh, r.nodes[q]), 2);
  }
  EXPECT_GT(std::abs(norm - 1.0), 1e3 * kIntegral) << "the textbook form should fail here";
}

TEST(ModesIntegrals, QuadratureOrderIsConverged) {
  for (int n : {1, 2, 5, 10, 12, 20}) {
    const int order = quadratureOrderFor(n);
    const CantileverIntegrals a = cantileverIntegrals(n);
    const CantileverIntegrals b = cantileverIntegrals(n, 2 * order);
    for (int i = 1; i <= n; ++i) {
      EXPECT_NEAR(a.phi(i - 1), b.phi(i - 1), kConverged);
      EXPECT_NEAR(a.xi_phi(i - 1), b.xi_phi(i - 1), kConverged);
      for (int j = 1; j <= n; ++j) {
        const int p = i - 1;
        const int q = j - 1;
        EXPECT_NEAR(a.phi_phi(p, q), b.phi_phi(p, q), kConverged) << n << ": " << i << ", " << j;
        EXPECT_NEAR(a.d1_d1(p, q), b.d1_d1(p, q), kConverged * k(i) * k(j));
        EXPECT_NEAR(a.d2_d2(p, q), b.d2_d2(p, q), kConverged * k(i) * k(i) * k(j) * k(j));
        EXPECT_NEAR(a.xi_d1_phi(p, q), b.xi_d1_phi(p, q), kConverged * k(i));
      }
    }
    const FreeFreeIntegrals fa = freeFreeIntegrals(n + 1);  // indices 0..n
    const FreeFreeIntegrals fb = freeFreeIntegrals(n + 1, 2 * order);
    for (int a = 0; a <= n; ++a) {
      EXPECT_NEAR(fa.psi(a), fb.psi(a), kConverged);
      for (int b = 0; b <= n; ++b) {
        EXPECT_NEAR(fa.psi_psi(a, b), fb.psi_psi(a, b), kConverged) << n << ": " << a << ", " << b;
        EXPECT_NEAR(fa.d1_d1(a, b), fb.d1_d1(a, b), kConverged * m(a) * m(b));
        EXPECT_NEAR(fa.d2_d2(a, b), fb.d2_d2(a, b), kConverged * m(a) * m(a) * m(b) * m(b));
      }
    }
  }
}

TEST(ModesIntegrals, EmptyAndInvalidCounts) {
  EXPECT_EQ(cantileverIntegrals(0).phi_phi.size(), 0);
  EXPECT_EQ(freeFreeIntegrals(0).psi.size(), 0);
  EXPECT_THROW(cantileverIntegrals(-1), std::invalid_argument);
  EXPECT_THROW(freeFreeIntegrals(-1), std::invalid_argument);
  EXPECT_THROW(cantileverIntegrals(2, 0), std::invalid_argument);
}

}  // namespace
