// The clamped modal frequency estimate against the closed form of a uniform cantilever,
// w_j = (k_j l)^2 sqrt(EI / (rho l^4)) with k_1 l = 1.8751041, k_2 l = 4.6940911.
#include <gtest/gtest.h>

#include <cmath>

#include "dynamics/system_properties.hpp"
#include "support/fixtures.hpp"

namespace dsdsa {
namespace {

double cantilever(double kl, double ei, double rho, double l) {
  return kl * kl * std::sqrt(ei / (rho * std::pow(l, 4)));
}

TEST(ModalFrequency, ShuttleBeamMatchesTheCantileverAtAnyDeployedLength) {
  const model::Spacecraft sc(testing::shuttle());
  const double rho = 129.0 / 33.0, ei = 436.0;
  for (double l : {33.0, 10.0, 2.5}) {
    const Eigen::VectorXd w = dynamics::clampedModalFrequencies(sc, 0, l);
    ASSERT_EQ(w.size(), 4);  // x1 x2 y1 y2
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_NEAR(w[2 * axis], cantilever(1.8751041, ei, rho, l), 1e-6 * w[2 * axis]) << l;
      EXPECT_NEAR(w[2 * axis + 1], cantilever(4.6940911, ei, rho, l), 1e-6 * w[2 * axis + 1]);
    }
  }
}

// A plate uniform across the width bends like a beam of EI = D b.
TEST(ModalFrequency, SfuPaddleIsABeamOfStiffnessDTimesWidth) {
  const model::Spacecraft sc(testing::sfu('B'));
  const double rho = 60.0 / 10.0, ei = 6572.0;
  for (double l : {10.0, 1.0}) {
    const Eigen::VectorXd w = dynamics::clampedModalFrequencies(sc, 1, l);
    ASSERT_EQ(w.size(), 1);
    EXPECT_NEAR(w[0], cantilever(1.8751041, ei, rho, l), 1e-6 * w[0]) << l;
  }
  // 116 rad/s at 1 m: 1e5 times the orbital rate of a 90 min orbit.
  EXPECT_NEAR(dynamics::clampedModalFrequencies(sc, 0, 1.0)[0] / sc.meanMotion(), 1.0e5, 0.01e5);
}

}  // namespace
}  // namespace dsdsa
