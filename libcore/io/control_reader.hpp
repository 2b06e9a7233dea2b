#pragma once
// The [control] table of the spacecraft file (docs/spacecraft-file.md, "[control]"): the
// attitude control law of the central body and its parameters (model::ControlSpec).
#include "io/toml_section.hpp"
#include "model/control.hpp"

namespace dsdsa::io {

/// The control spec of a [control] table (not yet validated: model::Spacecraft does that;
/// an lqr gain is designed later, by analysis::designLqr).
model::ControlSpec readControl(const Section& s);

}  // namespace dsdsa::io
