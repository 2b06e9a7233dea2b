#pragma once
// The generalized forces Q of Lagrange's equations d/dtheta (dL/dq') - dL/dq = Q / (n^2 nu)
// (docs/model.md sections 3.4, 3.7 and 6.2), in one place: the description's hook
// (SpacecraftDescription::generalized_force), the modal viscous damping of the appendages
// and the attitude control torque on the central body. Q is physical here (N m for an angle,
// N for a modal coordinate); f of dynamics::Equations receives Q / (n^2 nu).
#include <Eigen/Dense>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::dynamics {

/// True when some generalized force acts: the hook, a damped mode or a control law.
bool hasGeneralizedForces(const model::Spacecraft& sc);

/// True when some appendage mode has a damping ratio > 0.
bool hasModalDamping(const model::Spacecraft& sc);

/// The modal damping force of docs/model.md section 3.7 at state s [N per modal coordinate,
/// 0 on the angles]: Q_j = -2 zeta_j omega_j m_j du_j/dt, with omega_j and m_j the clamped
/// cantilever frequency and modal mass of mode j at the current deployed length and
/// du_j/dt = n nu u_j'.
Eigen::VectorXd modalDampingForce(const model::Spacecraft& sc, const model::State& s);

/// Adds the spacecraft's Q at state s to f as Q / (n^2 nu): the hook, the modal damping,
/// then the control torque, whose law may use M and the f of the other forces
/// (computed-torque). M and f as in dynamics::Equations (normalised, M already times nu),
/// nu = theta_dot / n at s. Returns the control torque on the central body [N m, body axes],
/// zero without control. No heap allocation without a hook or control.
Eigen::Vector3d addGeneralizedForces(const model::Spacecraft& sc, const model::State& s,
                                     const Eigen::MatrixXd& M, double nu, Eigen::VectorXd& f);

}  // namespace dsdsa::dynamics
