#pragma once
// Joint flexibility at the hinges of free slews (docs/model.md section 4): the springs are a
// potential in the Lagrangian (energy.hpp, hingeSpringEnergy); the dampers a generalized force,
// added here to f of M q'' = f.
#include <Eigen/Dense>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::dynamics {

/// True when some free slew has a hinge spring (stiffness > 0).
bool hasHingeSprings(const model::Spacecraft& sc);
/// True when some free slew has a hinge damper (damping > 0).
bool hasHingeDampers(const model::Spacecraft& sc);

/// Adds the hinge dampers' generalized forces to f (normalised like f, [kg m^2]). The torque
/// -c d alpha/dt = -c n nu alpha' [N m] enters f as Q / (n^2 nu) (equations_ad.hpp), so each
/// damped free slew adds -(c / n) alpha', whatever the orbital rate ratio nu.
void addHingeDamping(const model::Spacecraft& sc, const model::State& s, Eigen::VectorXd& f);

}  // namespace dsdsa::dynamics
