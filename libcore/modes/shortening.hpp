#pragma once
// The axial shortening of a deflected appendage (docs/model.md section 2.3): a material
// point at arc length s = l xi from the root, on a line along the length, moves toward the
// root by 1/2 int_0^s (w_z)^2 dz = 1/(2 l) sum_ab u_a u_b H_ab(xi), with
//   H_ab(xi) = int_0^xi w_a,xi w_b,xi dxi'
// the integral of the products of the mode slopes (with respect to xi) along that line.
#include <Eigen/Dense>
#include <functional>

#include "modes/quadrature.hpp"

namespace dsdsa::modes {

/// H(xi) (n x n, symmetric) from the slopes of n mode shapes along a line, `slopes(x)`
/// giving w_a,xi at x for a = 0..n-1, by `rule` (a rule on [0, 1]) mapped onto [0, xi].
Eigen::MatrixXd shorteningIntegrals(const std::function<Eigen::VectorXd(double)>& slopes, double xi,
                                    const QuadratureRule& rule);

}  // namespace dsdsa::modes
