#pragma once
// The one contract of the four tools (docs/dsdsa-tools.md): exit statuses, the one-line
// "dsdsa-X: ..." messages on stderr, a checked stdout, and what an exception means.
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dsdsa::run {

/// Exit statuses of every tool.
enum ExitStatus : int {
  kExitOk = 0,
  kExitBadInput = 2,       ///< bad file or option: one line on stderr, nothing on stdout
  kExitStopped = 3,        ///< the run stopped (divergence, the method does not apply)
  kExitSoftware = 70,      ///< EX_SOFTWARE: an unexpected exception, a bug
  kExitIoError = 74,       ///< EX_IOERR: the output could not be written
  kExitInterrupted = 130,  ///< 128 + SIGINT: Ctrl-C (run/interrupt.hpp)
};

/// The output (stdout, -o) could not be written: exit kExitIoError.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& what) : std::runtime_error(what) {}
};

/// Runs `body` and maps what it throws to the contract: InputError -> "NAME: what", exit 2;
/// EvaluationError -> "NAME: stopped: what", exit 3; OutputError -> "NAME: what", exit 74;
/// run::Interrupted -> "NAME: what", exit 130;
/// any other exception -> "NAME: internal error (a bug, please report it): what", exit 70.
/// Messages are one line (control characters escaped).
int runGuarded(std::string_view name, const std::function<int()>& body);

/// Flushes and closes stdout at the end of a tool: if that fails, "NAME: cannot write the
/// output to stdout: ..." and kExitIoError (unless rc already says bad input, a bug or an
/// interrupt); otherwise `rc`.
int finishStdout(std::string_view name, int rc);

/// Prints "NAME: message" as one line on stderr.
void printError(std::string_view name, std::string_view message);

/// InputError "PATH: is a directory" (and the like) unless PATH is "-" or can be read as a file.
void checkInputPath(const std::string& path);

/// InputError unless `value` (of option `option`) is a path and not an option: "-q" after -o
/// is a forgotten argument, not a file name.
void checkOutputPath(const std::string& option, const std::string& value);

}  // namespace dsdsa::run
