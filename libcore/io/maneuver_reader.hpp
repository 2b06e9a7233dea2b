#pragma once
// The maneuvers of an appendage in the spacecraft file: [appendage.slew_x|y|z] and
// [appendage.deployment] as model::Profile (docs/spacecraft-file.md, docs/model.md section 4).
#include "io/toml_section.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::io {

/// One [appendage.slew_<axis>] table: held, free (with its hinge spring and damper, if any) or
/// prescribed, with its profile.
model::SlewAxis readSlew(const Section& s);
/// The [appendage.deployment] table: a constant-rate deployment or retrieval [m].
model::Profile readDeployment(const Section& d);

}  // namespace dsdsa::io
