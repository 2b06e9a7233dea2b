#pragma once
// The equations of motion M(q, theta) q'' = f(q, q', theta) from Lagrange's equations
// d/dtheta (dL/dq') - dL/dq = Q by automatic differentiation of the Lagrangian of
// energy.hpp (docs/model.md section 3). Primes are d/dtheta.
#include <Eigen/Dense>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::dynamics {

using model::State;

struct Equations {
  Eigen::MatrixXd M;         ///< d2L/dq'2, symmetric positive definite
  Eigen::VectorXd f;         ///< dL/dq - d/dtheta(dL/dq')|_{q''=0} + Q
  Eigen::VectorXd momentum;  ///< generalized momenta dL/dq'
  double lagrangian = 0.0;   ///< normalised L [kg m^2]
  /// The control torque on the central body at the state [N m, body axes]; zero without a
  /// [control] table (dynamics/generalized_forces.hpp).
  Eigen::Vector3d control_torque_nm = Eigen::Vector3d::Zero();
};

/// M, f, the momenta and L at a state. `regime` picks the piece of piecewise prescribed
/// profiles (default: the piece containing the state's time; see model::Regime). Throws
/// EvaluationError at the Bryant singularity.
Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime = {});

/// The same into `out`, whose storage is reused: no heap allocation per call once `out`
/// has the spacecraft's size (for callers that evaluate many right-hand sides).
void equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime,
                       Equations& out);

/// The same, point by point over the material (kinematics.hpp) rather than from the
/// appendage moments (assembled.hpp): the reference route, slower, for tests and benchmarks.
Equations equationsOfMotionPointwise(const model::Spacecraft& sc, const State& s,
                                     model::Regime regime = {});

/// q'' = M^-1 f. Throws EvaluationError naming the state (theta in deg, the coordinates
/// and rates) when the Cholesky factorisation of M fails or q'' is not finite.
Eigen::VectorXd accelerations(const model::Spacecraft& sc, const State& s,
                              model::Regime regime = {});
/// The same into `qdd`: no heap allocation per call once `qdd` has the spacecraft's size.
void accelerations(const model::Spacecraft& sc, const State& s, model::Regime regime,
                   Eigen::VectorXd& qdd);

/// The Lagrangian in double precision (the second route for tests).
double lagrangianValue(const model::Spacecraft& sc, const State& s, model::Regime regime = {});

/// Jacobi integral H = q' . dL/dq' - L = T2 - T0 + V (normalised; constant in a circular
/// orbit with nothing prescribed and Q = 0).
double jacobiIntegral(const model::Spacecraft& sc, const State& s);

/// Rates just after a break point at which a prescribed rate jumps: the generalized
/// momenta of the free coordinates are continuous (docs/model.md section 1). `before` and
/// `after` name the regimes (times [s] inside the segments) on either side.
Eigen::VectorXd ratesAfterJump(const model::Spacecraft& sc, const State& at_break,
                               model::Regime before, model::Regime after);

/// Time since the start of the run [s] at true anomaly theta.
double runTime_s(const model::Spacecraft& sc, double theta);

}  // namespace dsdsa::dynamics
