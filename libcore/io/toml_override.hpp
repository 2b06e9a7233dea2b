#pragma once
// `--set key.path=value` overrides of the spacecraft file, applied to the TOML document
// before it is interpreted (docs/spacecraft-file.md, "Overrides").
#include <toml++/toml.h>

#include <string>

namespace dsdsa::io {

/// Applies "key.path=value" (value in TOML syntax; appendages by 1-based index,
/// appendage[2].slew_y.failed=true) to the document; InputError naming the override.
void applyOverride(toml::table& doc, const std::string& text);

}  // namespace dsdsa::io
