#pragma once
// The one-orbit map and the multiple-shooting Newton behind analysis/periodic.hpp
// (internal to libcore/analysis).
#include <Eigen/Dense>
#include <vector>

#include "analysis/periodic.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis::detail {

/// Over [a, b] from x0: x(b) and, when `variational`, dx(b)/dx0 (else left empty); ok false
/// when the integration failed (the mass matrix singular, a libration angle beyond
/// opt.max_angle_rad, or opt.max_steps). Adds its cost to `work`.
OneOrbitMap flow(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a, double b,
                 const PeriodicOptions& opt, bool variational, PeriodicWork& work);

/// The same with the variational equations on an interpolated Jacobian
/// (periodic_variational.cpp): ok with an empty monodromy when the interpolation did not
/// reach its tolerance.
OneOrbitMap flowInterpolated(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a,
                             double b, const PeriodicOptions& opt, PeriodicWork& work);

/// The Jacobians of the shooting arcs Newton works with (chord: possibly from an earlier
/// iterate or e).
struct ArcJacobians {
  std::vector<Eigen::MatrixXd> arcs;  ///< dx_k(theta_{k+1}) / dX_k; empty until computed
  bool at_solution = false;           ///< computed at the X shoot returned (its monodromy)
  Eigen::MatrixXd monodromy() const;  ///< their product, the one-orbit map's Jacobian
};

/// Multiple shooting (X.size() arcs of the orbit from theta0) with Newton on the matching
/// conditions x_k(theta_{k+1}) = X_{k+1}, X_N = X_0, from X (updated in place). Returns
/// the closure reached (max mismatch; INFINITY when an arc failed). With
/// `need_monodromy`, convergence needs `jac` computed at the returned X (then
/// jac.at_solution).
double shoot(const model::Spacecraft& sc, std::vector<Eigen::VectorXd>& X, double theta0,
             const PeriodicOptions& opt, bool need_monodromy, ArcJacobians& jac,
             PeriodicWork& work);

}  // namespace dsdsa::analysis::detail
