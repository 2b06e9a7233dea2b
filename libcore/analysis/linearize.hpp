#pragma once
// Linearized dynamics M q'' + G q' + K q = 0 about a state (usually a relative
// equilibrium, q' = 0), from the general equations of motion (thesis Chapter 4).
#include <Eigen/Dense>

#include "dynamics/equations.hpp"

namespace dsdsa::analysis {

struct Linearization {
  Eigen::MatrixXd M;  ///< mass matrix at the state
  Eigen::MatrixXd G;  ///< -df/dq' (gyroscopic and damping)
  Eigen::MatrixXd K;  ///< -df/dq (stiffness)
};

/// Central differences of f of the equations of motion in q and q' (step h, relative
/// to 1 rad or 1 m), at the state's true anomaly.
Linearization linearize(const model::Spacecraft& sc, const model::State& s, double h = 1e-6);

/// Eigenvalues of the first-order form [[0, I], [-M^-1 K, -M^-1 G]].
Eigen::VectorXcd linearEigenvalues(const Linearization& lin);

}  // namespace dsdsa::analysis
