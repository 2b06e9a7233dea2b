#pragma once
// Ctrl-C and the temporary output file (docs/dsdsa-tools.md, "Interrupts"). The signal handler
// does only async-signal-safe work: it sets a std::sig_atomic_t flag, unlink()s the temporary
// file, _exit()s or re-raises. The tools check the flag between steps and end cleanly.
#include <csignal>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dsdsa::run {

/// A run ended by SIGINT: the tools exit kExitInterrupted (130, 128 + SIGINT).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& what) : std::runtime_error(what) {}
};

/// While one exists, SIGINT is the tool's to handle. Graceful: the first SIGINT sets the flag
/// (interruptFlag) that the run checks between steps; a second one removes the temporary file
/// and ends the process at once: "TOOL: interrupted (SIGINT)" on stderr, _exit(130). Not
/// graceful (a tool that cannot stop halfway): the first SIGINT does that. The previous
/// handler is restored on destruction.
class InterruptScope {
 public:
  InterruptScope(bool graceful, std::string_view tool);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction old_int_ {};
  int old_mode_ = 0;
};

/// The flag the first SIGINT sets under a graceful InterruptScope (never reset).
const volatile std::sig_atomic_t* interruptFlag();

/// Whether SIGINT arrived under a graceful InterruptScope.
bool interruptRequested();

/// While one exists, SIGINT and SIGTERM remove `path` (a temporary output file) before the
/// process ends; SIGTERM (and SIGINT outside an InterruptScope) then re-raises the signal with
/// its default action. One at a time; the previous handlers are restored on destruction.
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(const std::string& path);  ///< InputError if the path is too long
  ~TemporaryFileGuard();
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace dsdsa::run
