#pragma once
// Mass properties and momenta of the deformed spacecraft at a state.
#include <Eigen/Dense>

#include "dynamics/equations.hpp"

namespace dsdsa::dynamics {

/// System centre of mass from the body origin o0, body frame [m].
Eigen::Vector3d centerOfMass_body(const model::Spacecraft& sc, const State& s);
/// Inertia tensor of the whole deformed system about its centre of mass, body frame [kg m^2].
Eigen::Matrix3d systemInertia_body(const model::Spacecraft& sc, const State& s);
/// Angular momentum about the system centre of mass in inertial components (X toward
/// perigee, Z the orbit normal) [kg m^2 / s].
Eigen::Vector3d angularMomentum_inertial(const model::Spacecraft& sc, const State& s);
/// Tip deflection of appendage i (at the tip, mid-width), appendage frame [m].
Eigen::Vector3d tipDeflection_appendage(const model::Spacecraft& sc, const State& s, size_t i);
/// Natural frequency of each mode of appendage i alone, clamped at the hinge, at deployed
/// length l: sqrt(K_mm / M_mm) with M_mm = (m l / L) sum_p mass_frac shape_m^2 and K_mm the
/// strain-energy matrix at l [rad/s]. No coupling, no gravity gradient: an estimate of the
/// vibration time scale (for the output sampling), exact for a uniform cantilever beam.
Eigen::VectorXd clampedModalFrequencies(const model::Spacecraft& sc, size_t i, double length_m);
/// The clamped-free shaft frequencies of appendage i's torsion modes at deployed length l,
/// ((2j - 1) pi / (2 l)) sqrt(GJ / I_p) (docs/model.md section 2.5) [rad/s]; empty without
/// torsion modes.
Eigen::VectorXd clampedTwistFrequencies(const model::Spacecraft& sc, size_t i, double length_m);

/// Orbital -> body rotation matrix A = A_s A_B (eq. 2.1).
Eigen::Matrix3d orbitalToBody(const model::Spacecraft& sc, const Eigen::VectorXd& q);

}  // namespace dsdsa::dynamics
