#pragma once
// Plausibility limits of the input (docs/spacecraft-file.md, "Limits"): values outside them
// are not physics the model can answer (a deployment from a micrometre, an angle of 1e308
// degrees) and are rejected at load as bad input rather than run into a hang or a NaN.
#include "model/units.hpp"

namespace dsdsa::model {

/// Shortest full length of an appendage [m]: below a millimetre the modal frequencies of a
/// flexible appendage overflow any step size.
inline constexpr double kMinAppendageLength_m = 1e-3;
/// Largest length, width or hinge distance [m] (100 km: the longest tethers flown).
inline constexpr double kMaxLength_m = 1e5;
/// Shortest deployed length as a fraction of the full length: the equations have terms in
/// 1/l^3 (strain energy) and the modal frequency grows as 1/l^2, so a deployment from a
/// micrometre is stiff beyond any integrator. The thesis' shortest is 1 m of 10 m (0.1).
inline constexpr double kMinDeployedFraction = 0.01;
/// Largest magnitude of an angle in the input (initial values, held angles, slew ends,
/// the true anomaly at the start) [rad]: ten turns.
inline constexpr double kMaxAngle_rad = 3600.0 * kDeg;
/// Largest magnitude of an initial torsion twist [rad]: one turn (docs/model.md section 2.5).
inline constexpr double kMaxTwist_rad = 2.0 * M_PI;
/// Largest mass of the central body or an appendage [kg] (the largest flown, the ISS, is
/// 4.2e5 kg): beyond it the mass matrix, products of masses and squared lengths, can overflow.
inline constexpr double kMaxMass_kg = 1e12;
/// Largest principal moment of the central body [kg m^2]: kMaxMass_kg at kMaxLength_m.
inline constexpr double kMaxInertia_kgm2 = 1e22;
/// Longest time of the input (a maneuver's start and duration, the orbital period) [min]:
/// about 1900 years, beyond any run (model times are in seconds: 1e308 min overflows).
inline constexpr double kMaxTime_min = 1e9;
/// Largest magnitude of an initial rate dq/dtheta [rad/rad or m/rad].
inline constexpr double kMaxInitialRate = 1e6;
// kBryantSingularCos, the band of the Bryant-angle singularity: model/bryant.hpp.

}  // namespace dsdsa::model
