#pragma once
// The equivalent potential V_e = V - T0 of a spacecraft at rest in the orbital frame
// (thesis Section 4.1, eq. 4.1; docs/model.md section 3), with its gradient and Hessian by
// automatic differentiation of the one Lagrangian of dynamics/energy.hpp.
//
// In a circular orbit with q' = 0 the normalised Lagrangian is L = T0~ - V/(n^2), so
// V_e / n^2 = -L(q, 0, theta) [kg m^2]: the same normalisation as the stiffness matrix K
// of analysis::linearize (per rad^2 of true anomaly), so that thesis eq. 4.7, [D] = [K],
// holds entry by entry.
#include <Eigen/Dense>

#include "analysis/linearize.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::analysis {

/// A copy of `d` with every prescribed quantity frozen at time t_s [s from the start of
/// the run]: each prescribed slew becomes Held at its value at t_s, each length profile
/// Profile::constant(l(t_s)), each hinge translation its offset at t_s; free axes keep
/// their mode. The generalized-force hook is dropped (V_e is the potential of the
/// conservative system). So the equilibrium after (or during) any maneuver can be asked for.
model::SpacecraftDescription frozenDescription(const model::SpacecraftDescription& d, double t_s);

/// The same description with the central body's reference orientation (the chart the
/// libration angles are measured in, A = A_s A_B) set to `chart`.
model::SpacecraftDescription withChart(const model::SpacecraftDescription& d,
                                       const Eigen::Matrix3d& chart);

/// Throws InputError unless the orbit is circular and nothing is prescribed to move
/// (relative equilibria exist only then; freeze the description first).
void requireEquilibriumProblem(const model::Spacecraft& sc);

/// V_e / n^2 [kg m^2] at q (all q' = 0).
double equivalentPotential(const model::Spacecraft& sc, const Eigen::VectorXd& q);

/// dV_e/dq by n dual-number passes (the cheapest derivative).
Eigen::VectorXd potentialGradient(const model::Spacecraft& sc, const Eigen::VectorXd& q);

struct PotentialDerivatives {
  double value = 0.0;        ///< V_e / n^2 [kg m^2]
  Eigen::VectorXd gradient;  ///< dV_e/dq
  Eigen::MatrixXd hessian;   ///< d2V_e/dq2 (symmetrised; the stiffness matrix K)
};

/// Value, gradient and the Hessian-vector product H v (n hyper-dual passes).
struct GradientAndCurvature {
  double value = 0.0;
  Eigen::VectorXd gradient;
  Eigen::VectorXd hessian_times_v;
};
GradientAndCurvature gradientAndCurvature(const model::Spacecraft& sc, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v);

/// Value, gradient and Hessian by forward-mode hyper-dual numbers (Dual<Dual<double>>
/// over the Lagrangian template of dynamics/energy.hpp): n (n + 1) / 2 passes, exact.
PotentialDerivatives potentialDerivatives(const model::Spacecraft& sc, const Eigen::VectorXd& q);

/// M q'' + G q' + K q = 0 about q at rest by the same AD: M = d2L/dq'2, G = C - C^T with
/// C = d2L/dq'dq, K = Hessian of V_e. Needs a circular orbit with nothing prescribed.
Linearization linearizeAtRest(const model::Spacecraft& sc, const Eigen::VectorXd& q);

}  // namespace dsdsa::analysis
