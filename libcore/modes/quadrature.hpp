#pragma once
#include <vector>

namespace dsdsa::modes {

/// Gauss-Legendre rule on [0, 1]: nodes increasing, weights summing to 1.
struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

/// n-point Gauss-Legendre rule on [0, 1] (exact for polynomials of degree 2n - 1).
QuadratureRule gaussLegendre(int n);

/// The rule order that integrates products of two cantilever (or free-free) shapes up
/// to mode `max_mode` (and their derivatives) exactly to round-off.
int quadratureOrderFor(int max_mode);

}  // namespace dsdsa::modes
