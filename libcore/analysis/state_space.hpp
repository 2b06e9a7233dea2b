#pragma once
// The linear state-space model x' = A x + B u of a spacecraft about a state (usually a relative
// equilibrium), over the true anomaly (primes d/dtheta; docs/model.md section 7):
//   x = [q; q'] (rad, m; rad and m per rad of true anomaly), named as dsdsa-sim's columns,
//   u = torques on the central body about x0, y0, z0 [N m] and, optionally, torques at the
//       free hinges about their slew axes [N m].
// A by central differences of the nonlinear accelerations q''(q, q') (the AD equations of
// motion); B exactly, since the generalized forces enter linearly:
//   M q'' = f + Q / (n^2 nu),  Q = S u,
// with S = W(q)^T for a body torque (W: body angular velocity per unit Bryant rate, so the
// torque's virtual work tau . W dq is Q . dq) and the unit vector of a free hinge's
// coordinate for a hinge torque.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::analysis {

enum class ControlInputs { BodyTorques, BodyAndHingeTorques };

struct StateSpace {
  Eigen::MatrixXd A;  ///< 2n x 2n, per rad of true anomaly
  Eigen::MatrixXd B;  ///< 2n x m, (rad or m) per rad^2 of true anomaly per N m
  std::vector<std::string> states;  ///< "yaw_deg"-style names: yaw_rad, ..., yaw_rate_rad_per_rad
  std::vector<std::string> inputs;  ///< torque_x_nm, torque_y_nm, torque_z_nm, hinge_alpha1_z_nm
};

/// The body torque's generalized force matrix S (n x 3) at coordinates q: Q = S tau.
Eigen::MatrixXd bodyTorqueInfluence(const model::Spacecraft& sc, const Eigen::VectorXd& q);

/// A and B at state `s` (central differences of step h, relative to 1 rad or 1 m).
StateSpace stateSpace(const model::Spacecraft& sc, const model::State& s,
                      ControlInputs inputs = ControlInputs::BodyTorques, double h = 1e-6);

}  // namespace dsdsa::analysis
