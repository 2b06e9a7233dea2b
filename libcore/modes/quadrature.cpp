// Gauss-Legendre rules on [0, 1] for the modal integrals (docs/model.md section 2).
// Nodes: Newton on the Legendre recurrence from the asymptotic (Tricomi) initial guess
// t_i ~ cos(pi (i - 1/4) / (n + 1/2)); weights 2 / ((1 - t^2) P_n'(t)^2). Only half the
// nodes are computed and mirrored, so the rule is exactly symmetric about 1/2.
#include "modes/quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dsdsa::modes {
namespace {

/// P_n(t) and P_n'(t) by the three-term recurrence (|t| < 1).
void legendre(int n, double t, double& p, double& dp) {
  double p0 = 1.0;
  double p1 = t;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  p = n == 0 ? p0 : p1;
  dp = n * (p0 - t * p1) / ((1.0 - t) * (1.0 + t));  // n (P_{n-1} - t P_n) / (1 - t^2)
}

}  // namespace

QuadratureRule gaussLegendre(int n) {
  if (n < 1)
    throw std::invalid_argument("gaussLegendre: order must be >= 1, got " + std::to_string(n));
  QuadratureRule rule;
  rule.nodes.assign(n, 0.0);
  rule.weights.assign(n, 0.0);
  for (int i = 1; i <= (n + 1) / 2; ++i) {
    double t = std::cos(std::numbers::pi * (i - 0.25) / (n + 0.5));  // i-th largest root
    double p = 0.0;
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      legendre(n, t, p, dp);
      const double dt = p / dp;
      t -= dt;
      if (std::abs(dt) <= 1e-15) break;  // converged to round-off (quadratic convergence)
    }
    legendre(n, t, p, dp);
    const double w = 1.0 / ((1.0 - t) * (1.0 + t) * dp * dp);  // 2/(...) mapped to [0, 1]
    // t_i decreasing in i; x = (1 - t) / 2 increasing from the left end.
    rule.nodes[i - 1] = 0.5 * (1.0 - t);
    rule.nodes[n - i] = 0.5 * (1.0 + t);
    rule.weights[i - 1] = w;
    rule.weights[n - i] = w;
  }
  if (n % 2 == 1) rule.nodes[n / 2] = 0.5;
  return rule;
}

// The integrands of modal_integrals oscillate and grow like e^{2 k x} with
// k ~ (2 max_mode - 1) pi / 2. Measured: the smallest order whose integrals agree with a
// 4 max_mode + 120 point rule to 1e-14 (relative to their k scales) is 9, 12, 20, 31, 51,
// 70, 105 for cantilever modes up to 1, 2, 5, 10, 20, 30, 50 (about 1.8 max_mode + 13);
// free-free index k has the wavenumber of cantilever mode k (m_{k-1} ~ (2k - 1) pi / 2), and
// free-free shapes 0..max_mode need at most one point more. 2 max_mode + 16 keeps 4 to 11
// points of margin, and past the threshold the error falls geometrically.
// ModesIntegrals.QuadratureOrderIsConverged checks that doubling the order changes nothing.
int quadratureOrderFor(int max_mode) {
  if (max_mode < 0) throw std::invalid_argument("quadratureOrderFor: max_mode must be >= 0");
  return std::max(16, 2 * max_mode + 16);
}

}  // namespace dsdsa::modes
