#pragma once
// The attitude control laws of the [control] table (docs/model.md section 3.7): the torque
// on the central body [N m, body axes x0 y0 z0] at a state, from the law's data
// (model::ControlSpec) and the equations of motion at that state. The torque enters the
// equations as the generalized force Q = W^T tau on the libration angles
// (dynamics::addGeneralizedForces).
#include <Eigen/Dense>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::analysis {

/// W (3 x 3): the central body's angular velocity relative to the orbital frame, in body
/// components, per unit rate of (yaw, roll, pitch): omega_rel = W q_b' (docs/model.md
/// section 1.2, omega = A_s omega_rel + A e_Z). A torque tau does the virtual work
/// tau . W dq_b, so its generalized force is W^T tau.
Eigen::Matrix3d bryantRateMatrix_body(const model::Spacecraft& sc, const Eigen::VectorXd& q);

/// The law's torque at state s, saturated per axis at max_torque_nm. M and f are the
/// equations of motion at s (normalised as in dynamics::Equations, f with every generalized
/// force but the control), nu = theta_dot / n.
///   pd:              tau = W^-T Q_b, Q_b = -J (w^2 e + 2 zeta w de/dt), e the Bryant-angle
///                    error, J the diagonal of the angle block of the physical mass matrix M / nu;
///   computed-torque: the torque for which the angles' accelerations are those of
///                    e'' + 2 zeta w e' + w^2 e = 0 (time derivatives), the other coordinates
///                    following from the full M q'' = f + Q / (n^2 nu);
///   lqr:             tau = -K (x - x_ref), x = [q; q'].
Eigen::Vector3d controlTorque_body(const model::Spacecraft& sc, const model::ControlSpec& c,
                                   const model::State& s, const Eigen::MatrixXd& M,
                                   const Eigen::VectorXd& f, double nu);

/// The designed closed-loop natural frequency w [rad/s].
double controlFrequency_rad_per_s(const model::Spacecraft& sc, const model::ControlSpec& c);

}  // namespace dsdsa::analysis
