#include "dynamics/orbit_time.hpp"

namespace dsdsa::dynamics {

double trueAnomalyAt(double e, double n, double t_s) {
  const double M = n * t_s;
  const double k = std::round(M / (2.0 * M_PI));
  const double Mr = M - 2.0 * M_PI * k;
  double E = Mr + e * std::sin(Mr);
  for (int it = 0; it < 50; ++it) {
    const double dE = (E - e * std::sin(E) - Mr) / (1.0 - e * std::cos(E));
    E -= dE;
    if (std::abs(dE) < 1e-15) break;
  }
  const double th = 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(E / 2.0),
                                     std::sqrt(1.0 - e) * std::cos(E / 2.0));
  return th + 2.0 * M_PI * k;
}

}  // namespace dsdsa::dynamics
