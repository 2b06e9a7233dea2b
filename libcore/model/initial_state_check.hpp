#pragma once
// Checks of a spacecraft with its initial state, at load (docs/spacecraft-file.md, "Limits"):
// finite values of plausible size, the Bryant angles away from their singularity, and every
// free slew about an axis along which the appendage has extent. A description that fails
// them is still one the equations can be evaluated for (tests do, at chosen states), but not
// one a run can start from: M would be singular at the start or whenever the modes pass 0.
#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::model {

/// Throws InputError naming the [initial] key ("initial.roll_deg") or the appendage's slew
/// key and what is expected.
void validateInitialState(const Spacecraft& sc, const State& s);

}  // namespace dsdsa::model
