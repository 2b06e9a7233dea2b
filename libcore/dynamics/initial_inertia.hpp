#pragma once
// Every generalized coordinate must carry inertia: the mass matrix M (equations.hpp) positive
// definite at the initial state (docs/model.md section 3). The structural checks at load
// (model/initial_state_check.hpp) catch the known cases without the equations; this is the
// complete check, for a load path that already depends on dynamics/.
#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::dynamics {

/// Throws InputError naming the first coordinate (in the order of the layout) at which the
/// Cholesky factorisation of M(q0, q0', theta0) breaks down: its pivot is not above
/// kInertiaPivotFraction of its own diagonal entry (no inertia independent of the earlier
/// coordinates).
void checkInitialInertia(const model::Spacecraft& sc, const model::State& s);

/// Smallest Cholesky pivot, as a fraction of the coordinate's own diagonal entry of M, that
/// counts as inertia (M's entries are accurate to ~1e-15 relative).
inline constexpr double kInertiaPivotFraction = 1e-12;

}  // namespace dsdsa::dynamics
