#pragma once
// Writing a table to -o OUT whole or not at all: a temporary file beside OUT, renamed over it
// when complete. OUT must be a regular file or not exist (a FIFO or a device is refused,
// untouched), and not be an input of the run; a symlink is written through to its target; an
// existing file keeps its mode, a new one gets 0666 less the umask; SIGINT or SIGTERM while
// writing removes the temporary file. The temporary file is made new (O_EXCL, mkstemp): a
// symlink planted at its name is never followed.
#include <sys/types.h>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace dsdsa::run {

/// InputError for a target that cannot be written this way (no directory, not a regular file),
/// before any work is done.
void checkOutputTarget(const std::string& path);

/// InputError "OPTION OUT: is the input IN ..." when `out` is the same file (device and inode,
/// through symlinks and hard links) as one of `inputs` ("-": what standard input is).
void checkNotAnInput(const std::string& option, const std::string& out,
                     const std::vector<std::string>& inputs);

/// Writes `write` into a temporary file and renames it to `path` (its symlink target). An
/// exception from `write` removes the temporary file and propagates; a failed write, flush,
/// close or rename is OutputError.
void writeOutputFile(const std::string& path, const std::function<void(std::ostream&)>& write);

/// A new empty file beside `target`, "TARGET.tmpXXXXXX" (TARGET's name shortened to fit
/// NAME_MAX), mode 0600, its descriptor open; OutputError if it cannot be made.
struct TemporaryFile {
  int fd = -1;
  std::string path;
};
TemporaryFile createTemporaryBeside(const std::string& target);

/// The mode of the file that replaces `target`: target's own, or 0666 less the umask.
mode_t replacementMode(const std::string& target);

/// Writes all of data[0, size) to fd (retrying short writes); 0, or the errno of the failure.
int writeFully(int fd, const char* data, std::size_t size);

}  // namespace dsdsa::run
