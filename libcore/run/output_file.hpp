#pragma once
// Writing a table to -o OUT whole or not at all: a temporary file beside OUT, renamed over it
// when complete. OUT must be a regular file or not exist (a FIFO or a device is refused,
// untouched); a symlink is written through to its target; an existing file keeps its mode;
// SIGINT or SIGTERM while writing removes the temporary file.
#include <functional>
#include <iosfwd>
#include <string>

namespace dsdsa::run {

/// InputError for a target that cannot be written this way (no directory, not a regular file),
/// before any work is done.
void checkOutputTarget(const std::string& path);

/// Writes `write` into a temporary file and renames it to `path` (its symlink target). An
/// exception from `write` removes the temporary file and propagates; a failed write, flush,
/// close or rename is OutputError.
void writeOutputFile(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace dsdsa::run
