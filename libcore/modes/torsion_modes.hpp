#pragma once
// Torsion of a beam (docs/model.md section 2.5): the clamped-free shaft modes
// phi_j(xi) = sin((2j - 1) pi xi / 2), xi = z_i / l over the deployed length, and their
// tables at the beam's deployed quadrature points (the same points as its bending modes).
#include <Eigen/Dense>
#include <vector>

#include "modes/mode_shapes.hpp"

namespace dsdsa::modes {

/// The clamped-free shaft mode j >= 1 at xi: value f and d/dxi d1 (d2 = -k^2 f, d3 = -k^2 d1).
ShapeValue shaftMode(int j, double xi);

/// The torsion modes of one beam at its deployed points. With the basis f_j = phi_j,
/// f_{n+j} = phi_j,xi (1 - xi) (the stretch of the shape as the beam deploys, as for the
/// bending modes), gram(a, b) = sum_p w_p f_a f_b and mean(a) = sum_p w_p f_a.
struct TorsionTables {
  int count = 0;
  std::vector<double> weight;  ///< per deployed point: its fraction of the deployed length
  Eigen::MatrixXd shape;       ///< points x modes: phi_j
  Eigen::MatrixXd stretch;     ///< points x modes: phi_j,xi (1 - xi)
  Eigen::MatrixXd gram;        ///< 2 count x 2 count
  Eigen::VectorXd mean;        ///< 2 count
  /// V = 1/2 t^T K_l1 t / l: K_l1(i, j) = GJ int_0^1 phi_i' phi_j' dxi, exact
  /// (GJ ((2j - 1) pi / 2)^2 / 2 on the diagonal, 0 off it).
  Eigen::MatrixXd K_l1;
};

/// The tables of `count` modes at the points xi with weights w (summing to 1).
TorsionTables torsionTables(int count, double gj_nm2, const std::vector<double>& xi,
                            const std::vector<double>& w);

}  // namespace dsdsa::modes
