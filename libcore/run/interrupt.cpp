#include "run/interrupt.hpp"

#include <unistd.h>

#include <cstring>

#include "dsdsa_error.hpp"

namespace dsdsa::run {
namespace {

enum Mode : int { kNone = 0, kGraceful = 1, kImmediate = 2 };

volatile std::sig_atomic_t g_interrupted = 0;
volatile std::sig_atomic_t g_mode = kNone;
volatile std::sig_atomic_t g_tmp_active = 0;
char g_tmp_path[4096];
char g_message[256];  ///< "TOOL: interrupted (SIGINT)\n"
volatile std::size_t g_message_size = 0;

/// Async-signal-safe only: flag, unlink, _exit, signal, raise.
extern "C" void onSignal(int sig) {
  if (sig == SIGINT && g_mode == kGraceful && g_interrupted == 0) {
    g_interrupted = 1;
    return;
  }
  if (g_tmp_active != 0) ::unlink(g_tmp_path);
  if (sig == SIGINT && g_mode != kNone) {
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, g_message, g_message_size);
    ::_exit(130);
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

/// Installs onSignal for `sig` (SA_RESTART: a write in progress is not cut short) unless the
/// signal is ignored (nohup, a background job); `old` receives the previous action.
void install(int sig, struct sigaction& old) {
  ::sigaction(sig, nullptr, &old);
  if (old.sa_handler == SIG_IGN) return;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(sig, &sa, nullptr);
}

}  // namespace

InterruptScope::InterruptScope(bool graceful, std::string_view tool) : old_mode_(g_mode) {
  const std::string m = std::string(tool).substr(0, 200) + ": interrupted (SIGINT)\n";
  g_message_size = 0;
  std::memcpy(g_message, m.data(), m.size());
  g_message_size = m.size();
  g_mode = graceful ? kGraceful : kImmediate;
  install(SIGINT, old_int_);
}

InterruptScope::~InterruptScope() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  g_mode = old_mode_;
}

const volatile std::sig_atomic_t* interruptFlag() { return &g_interrupted; }

bool interruptRequested() { return g_interrupted != 0; }

TemporaryFileGuard::TemporaryFileGuard(const std::string& path) {
  if (path.size() >= sizeof g_tmp_path) throw InputError(path + ": path too long");
  g_tmp_active = 0;
  std::memcpy(g_tmp_path, path.c_str(), path.size() + 1);
  g_tmp_active = 1;
  install(SIGINT, old_int_);
  install(SIGTERM, old_term_);
}

TemporaryFileGuard::~TemporaryFileGuard() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
  g_tmp_active = 0;
}

}  // namespace dsdsa::run
