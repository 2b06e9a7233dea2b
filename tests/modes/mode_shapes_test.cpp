// Assumed-mode shapes of docs/model.md section 2 (thesis eq. 3.9): boundary conditions, tip
// value, derivatives, plate products. Integrals are in modal_integrals_test.cpp.
#include "modes/mode_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace {

using namespace dsdsa::modes;

constexpr int kModes = 10;
// Boundary values, scaled by k^n for the n-th derivative, are sums of O(1) terms in the
// decaying-exponential form: round-off is ~ k eps (7e-15 at mode 10). 1e-12 is tighter
// than the 1e-10 of the issue and still 100x above what is measured.
constexpr double kBoundary = 1e-12;
// The tip value 2 (-1)^(j+1) carries the same k eps round-off, up to mode 20 (k = 61).
constexpr double kTip = 1e-12;
// Central differences with step h = kStepK / k: truncation (h k)^2 / 6 = 1.7e-9 relative to
// the k^n scale of the n-th derivative (|f^(n)| <~ 2 k^n), round-off ~ 1e-14 / (h k) = 1e-10.
constexpr double kStepK = 1e-4;
constexpr double kFiniteDiff = 1e-8;

TEST(ModesCantilever, ClampedFreeBoundaryConditions) {
  for (int j = 1; j <= kModes; ++j) {
    const double k = cantileverRoot(j);
    const ShapeValue root = cantilever(j, 0.0);
    const ShapeValue tip = cantilever(j, 1.0);
    EXPECT_NEAR(root.f, 0.0, kBoundary) << "j = " << j;
    EXPECT_NEAR(root.d1 / k, 0.0, kBoundary) << "j = " << j;
    EXPECT_NEAR(tip.d2 / (k * k), 0.0, kBoundary) << "j = " << j;
    EXPECT_NEAR(tip.d3 / (k * k * k), 0.0, kBoundary) << "j = " << j;
  }
}

TEST(ModesCantilever, TipValueIsTwiceAlternating) {  // docs/model.md section 2 sign convention
  for (int j = 1; j <= 20; ++j) {
    EXPECT_NEAR(cantilever(j, 1.0).f, j % 2 == 1 ? 2.0 : -2.0, kTip) << "j = " << j;
  }
}

TEST(ModesCantilever, RatioMatchesDefinitionForLowModes) {
  // s_j = (cosh k + cos k) / (sinh k + sin k) is still accurate directly for low modes.
  for (int j = 1; j <= 4; ++j) {
    const double k = cantileverRoot(j);
    EXPECT_NEAR(cantileverRatio(j), (std::cosh(k) + std::cos(k)) / (std::sinh(k) + std::sin(k)),
                1e-14)
        << "j = " << j;
  }
  EXPECT_NEAR(cantileverRatio(1), 0.734095514, 5e-10);  // the textbook value
}

TEST(ModesFreeFree, RigidShapes) {
  for (double eta : {0.0, 0.3, 1.0}) {
    const ShapeValue t = freeFree(0, eta);
    EXPECT_EQ(t.f, 1.0);
    EXPECT_EQ(t.d1, 0.0);
    const ShapeValue r = freeFree(1, eta);
    EXPECT_DOUBLE_EQ(r.f, std::sqrt(3.0) * (2.0 * eta - 1.0));
    EXPECT_DOUBLE_EQ(r.d1, 2.0 * std::sqrt(3.0));
    EXPECT_EQ(r.d2, 0.0);
    EXPECT_EQ(r.d3, 0.0);
  }
}

TEST(ModesFreeFree, FreeEndsForElasticModes) {
  for (int idx = 2; idx <= kModes + 1; ++idx) {
    const double m = freeFreeRoot(idx - 1);
    for (double eta : {0.0, 1.0}) {
      const ShapeValue v = freeFree(idx, eta);
      EXPECT_NEAR(v.d2 / (m * m), 0.0, kBoundary) << "index " << idx << " at " << eta;
      EXPECT_NEAR(v.d3 / (m * m * m), 0.0, kBoundary) << "index " << idx << " at " << eta;
      // Ends of the unit-normalised free-free shape: 2 and 2 (-1)^(mode + 1).
      const double end = (eta == 0.0 || idx % 2 == 0) ? 2.0 : -2.0;
      EXPECT_NEAR(v.f, end, kTip) << "index " << idx << " at " << eta;
    }
  }
}

/// Compares d1, d2, d3 with central differences of f, d1, d2.
void checkDerivatives(ShapeValue (*shape)(int, double), int index, double k) {
  const double h = kStepK / k;
  for (double x : {0.07, 0.25, 0.5, 0.77, 0.93}) {
    const ShapeValue c = shape(index, x);
    const ShapeValue p = shape(index, x + h);
    const ShapeValue m = shape(index, x - h);
    EXPECT_NEAR((p.f - m.f) / (2 * h) / k, c.d1 / k, kFiniteDiff) << index << " at " << x;
    EXPECT_NEAR((p.d1 - m.d1) / (2 * h) / (k * k), c.d2 / (k * k), kFiniteDiff)
        << index << " at " << x;
    EXPECT_NEAR((p.d2 - m.d2) / (2 * h) / (k * k * k), c.d3 / (k * k * k), kFiniteDiff)
        << index << " at " << x;
  }
}

TEST(ModesShapes, DerivativesMatchFiniteDifferences) {
  for (int j = 1; j <= kModes; ++j) checkDerivatives(cantilever, j, cantileverRoot(j));
  checkDerivatives(freeFree, 1, 1.0);
  for (int idx = 2; idx <= kModes + 1; ++idx)
    checkDerivatives(freeFree, idx, freeFreeRoot(idx - 1));
}

TEST(ModesPlate, ProductOfBeamShapes) {
  for (int j : {1, 3}) {
    for (int k : {0, 1, 4}) {
      const double xi = 0.37;
      const double eta = 0.81;
      const ShapeValue p = cantilever(j, xi);
      const ShapeValue q = freeFree(k, eta);
      const PlateShapeValue w = plate(j, k, xi, eta);
      EXPECT_DOUBLE_EQ(w.w, p.f * q.f);
      EXPECT_DOUBLE_EQ(w.w_xi, p.d1 * q.f);
      EXPECT_DOUBLE_EQ(w.w_eta, p.f * q.d1);
      EXPECT_DOUBLE_EQ(w.w_xixi, p.d2 * q.f);
      EXPECT_DOUBLE_EQ(w.w_etaeta, p.f * q.d2);
      EXPECT_DOUBLE_EQ(w.w_xieta, p.d1 * q.d1);
    }
  }
  // docs/model.md section 2: "uniform across the width" is phi_1 * 1.
  EXPECT_DOUBLE_EQ(plate(1, 0, 1.0, 0.2).w, cantilever(1, 1.0).f);
}

TEST(ModesShapes, RejectBadIndices) {
  EXPECT_THROW(cantilever(0, 0.5), std::invalid_argument);
  EXPECT_THROW(cantileverRatio(0), std::invalid_argument);
  EXPECT_THROW(freeFree(-1, 0.5), std::invalid_argument);
  EXPECT_THROW(plate(0, 0, 0.5, 0.5), std::invalid_argument);
  EXPECT_THROW(plate(1, -1, 0.5, 0.5), std::invalid_argument);
}

}  // namespace
