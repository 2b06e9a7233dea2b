#pragma once
// One [[appendage]] table of the spacecraft file: the keys every appendage has (mass,
// length, hinge, frame, maneuvers) and the keys of its kind, read generically from the
// kind's ParameterKey list (model/appendage_kind.hpp), so a new kind needs no reader code.
#include "io/toml_section.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::io {

/// The appendage of one [[appendage]] table (not yet validated: model::Spacecraft does that).
model::Appendage readAppendage(const Section& s);

}  // namespace dsdsa::io
