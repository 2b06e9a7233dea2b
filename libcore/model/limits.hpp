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
/// Largest eccentricity: the true anomaly from Kepler's equation (dynamics::trueAnomalyAt, for
/// the maneuver times and spans in minutes) is within 1e-10 rad of the time's over two turns
/// at 0.99; beyond, near perigee the anomaly grows (1 + e)^2 / (1 - e^2)^1.5 times faster than
/// the mean anomaly (1.4e3 at 0.99, 4.5e4 at 0.999, 2.8e12 at 1 - 1e-8) and so does the
/// round-off of the time in it.
inline constexpr double kMaxEccentricity = 0.99;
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
/// Largest rate of a prescribed slew or rotation [rad/s]: ten turns a second. The equations hold
/// for any rate, but a faster one is a spin (its centrifugal load breaks any appendage of the
/// linear modal model) and its steps take the integrator past any run time (1e12 deg/min ran
/// on and on).
inline constexpr double kMaxAngleRate_rad_s = 3600.0 * kDeg;
/// Largest rate of a prescribed deployment, retrieval or hinge translation [m/s] (a 100 km
/// travel in 1e-6 min bent a 3 m beam by 1.6e10 m).
inline constexpr double kMaxLengthRate_m_s = 100.0;
/// Largest designed closed-loop frequency of a pd or computed-torque law [Hz]: beyond the
/// bandwidth of any attitude actuator, and 1e8 cycles per orbit ran on and on.
inline constexpr double kMaxControlFrequency_hz = 10.0;
// kBryantSingularCos, the band of the Bryant-angle singularity: model/bryant.hpp.

}  // namespace dsdsa::model
