#include "dynamics/orbit_time.hpp"

#include <algorithm>

namespace dsdsa::dynamics {

double trueAnomalyAt(double e, double n, double t_s) {
  const double M = n * t_s;
  const double k = std::round(M / (2.0 * M_PI));
  const double Mr = M - 2.0 * M_PI * k;  // in [-pi, pi]
  // Kepler's equation f(E) = E - e sin E - Mr = 0 has one root in [-pi, pi], f increasing:
  // Newton's method from Danby's start Mr + 0.85 e sign(Mr), kept inside the bracket that
  // holds the root (a step that leaves it bisects), converges for any e < 1 (near e = 1 the
  // derivative 1 - e cos E vanishes at perigee and plain Newton from Mr + e sin Mr diverged).
  double lo = -M_PI, hi = M_PI;
  double E = std::clamp(Mr + 0.85 * e * (Mr < 0 ? -1.0 : 1.0), lo, hi);
  for (int it = 0; it < 100; ++it) {
    const double f = E - e * std::sin(E) - Mr;
    if (f == 0.0) break;
    (f > 0 ? hi : lo) = E;
    const double fp = 1.0 - e * std::cos(E);
    double next = fp > 0 ? E - f / fp : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - E) < 1e-15 * std::max(1.0, std::abs(E));
    E = next;
    if (done || hi - lo < 1e-15) break;
  }
  const double th = 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(E / 2.0),
                                     std::sqrt(1.0 - e) * std::cos(E / 2.0));
  return th + 2.0 * M_PI * k;
}

}  // namespace dsdsa::dynamics
