#pragma once
// The maneuvers of an appendage in the spacecraft file: [appendage.slew_x|y|z] and
// [appendage.deployment] as model::Profile, [appendage.translation] as model::HingeTranslation
// (docs/spacecraft-file.md, docs/model.md sections 1.9 and 4).
#include "io/toml_section.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::io {

/// One [appendage.slew_<axis>] table: held, free (with its hinge spring and damper, if any) or
/// prescribed, with its profile.
model::SlewAxis readSlew(const Section& s);
/// The [appendage.deployment] table: a constant-rate deployment or retrieval [m].
model::Profile readDeployment(const Section& d);
/// The [appendage.translation] table of appendage `a` (read up to its hinge_m, at `path`,
/// "appendage[1]"): the hinge moves along a body axis with a deployment's profile. Checked
/// here (model::validateTranslation), every error with the file, the line and the key.
model::HingeTranslation readTranslation(const Section& t, const model::Appendage& a,
                                        const std::string& path);

}  // namespace dsdsa::io
