// Characteristic roots of docs/model.md section 2: 1 + cosh k cos k = 0 (cantilever) and
// 1 - cosh m cos m = 0 (free-free).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "modes/mode_shapes.hpp"

namespace {

using dsdsa::modes::cantileverRoot;
using dsdsa::modes::freeFreeRoot;

constexpr double kPi = std::numbers::pi;
constexpr int kMaxMode = 50;
// The published roots are printed to 10 significant digits: half a unit in the last one.
constexpr double kPrinted = 5e-10;
// A root is a double: the best one leaves |k - k*| <= ulp(k) / 2, and the equations below
// have slope ~1, so residuals and the identities are met to a couple of ulp(k)
// (3e-14 at j = 50, where ulp(155) = 2.8e-14), plus a few eps for evaluating them.
double ulpTol(double k) { return 2.0 * (std::nextafter(k, 2.0 * k) - k) + 4e-16; }

double sech(double x) { return 1.0 / std::cosh(x); }

TEST(ModesRoots, PublishedValues) {
  EXPECT_NEAR(cantileverRoot(1), 1.875104069, kPrinted);
  EXPECT_NEAR(cantileverRoot(2), 4.694091133, kPrinted);
  EXPECT_NEAR(freeFreeRoot(1), 4.730040745, kPrinted);
}

TEST(ModesRoots, SatisfyStableEquations) {
  for (int j = 1; j <= kMaxMode; ++j) {
    const double k = cantileverRoot(j);
    const double m = freeFreeRoot(j);
    EXPECT_LE(std::abs(std::cos(k) + sech(k)), ulpTol(k)) << "cantilever j = " << j;
    EXPECT_LE(std::abs(std::cos(m) - sech(m)), ulpTol(m)) << "free-free j = " << j;
  }
}

// cos k = -sech k near a = (2j - 1) pi / 2 gives sin|k - a| = sech k exactly, so
// |k - a| = arcsin(sech k) < 2 e^{-k} (verified: arcsin(sech k_1) = 0.3043 < 0.3067), with
// sign (-1)^(j+1). Free-free (cos m = sech m, a = (2j + 1) pi / 2): the same.
// Below 1e-12 from j = 10 on (2 e^{-k_10} = 2.2e-13).
TEST(ModesRoots, ApproachAsymptotesExponentially) {
  for (int j = 1; j <= kMaxMode; ++j) {
    const double k = cantileverRoot(j);
    const double dk = k - (2 * j - 1) * kPi / 2;
    const double m = freeFreeRoot(j);
    const double dm = m - (2 * j + 1) * kPi / 2;
    EXPECT_NEAR(std::abs(dk), std::asin(sech(k)), ulpTol(k)) << "j = " << j;
    EXPECT_NEAR(std::abs(dm), std::asin(sech(m)), ulpTol(m)) << "j = " << j;
    EXPECT_LT(std::abs(dk), 2.0 * std::exp(-k) + ulpTol(k)) << "j = " << j;
    EXPECT_LT(std::abs(dm), 2.0 * std::exp(-m) + ulpTol(m)) << "j = " << j;
    if (std::exp(-k) > 1e-12) {  // offset resolvable in double: check its sign
      EXPECT_EQ(dk > 0, j % 2 == 1) << "j = " << j;
      EXPECT_EQ(dm > 0, j % 2 == 1) << "j = " << j;
    }
    if (j >= 10) {
      EXPECT_LT(std::abs(dk), 1e-12) << "j = " << j;
      EXPECT_LT(std::abs(dm), 1e-12) << "j = " << j;
    }
  }
}

TEST(ModesRoots, OnePerHalfPeriodInOrder) {
  EXPECT_GT(cantileverRoot(1), 0.0);
  for (int j = 1; j < kMaxMode; ++j) {
    EXPECT_NEAR(cantileverRoot(j + 1) - cantileverRoot(j), kPi, 0.35) << "j = " << j;
    EXPECT_NEAR(freeFreeRoot(j + 1) - freeFreeRoot(j), kPi, 0.35) << "j = " << j;
  }
}

TEST(ModesRoots, BeyondTheCacheToo) {  // j > 64 is solved on demand
  for (int j : {64, 65, 100, 1000}) {
    const double k = cantileverRoot(j);
    EXPECT_NEAR(k, (2 * j - 1) * kPi / 2, ulpTol(k)) << "j = " << j;
    EXPECT_LE(std::abs(std::cos(k) + sech(k)), ulpTol(k)) << "j = " << j;
    const double m = freeFreeRoot(j);
    EXPECT_LE(std::abs(std::cos(m) - sech(m)), ulpTol(m)) << "j = " << j;
  }
}

TEST(ModesRoots, RejectModeNumbersBelowOne) {
  EXPECT_THROW(cantileverRoot(0), std::invalid_argument);
  EXPECT_THROW(cantileverRoot(-3), std::invalid_argument);
  EXPECT_THROW(freeFreeRoot(0), std::invalid_argument);
}

}  // namespace
