#pragma once
// The '#' lines every tool's table starts with: one writer, one format (docs/dsdsa-tools.md).
#include <string>
#include <string_view>
#include <vector>

#include "io/spacecraft_file.hpp"

namespace dsdsa::run {

/// "TOOL VERSION", "input: PATH fnv1a64:HASH" and, when the file has one, "title: TITLE". What
/// comes from the user (the path, the title) is escaped (io::escapeText): a newline or a NUL in
/// it cannot break the table.
std::vector<std::string> metadataHeader(std::string_view tool, const io::SpacecraftFile& f);

/// The input line alone: "input: PATH fnv1a64:HASH".
std::string inputLine(const std::string& path, const std::string& hash);

/// " --set S" for each override, escaped, for an "options:" line.
std::string setOptions(const std::vector<std::string>& sets);

}  // namespace dsdsa::run
