#include "run/tool_main.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "dsdsa_error.hpp"
#include "io/table.hpp"
#include "run/interrupt.hpp"

namespace dsdsa::run {

void printError(std::string_view name, std::string_view message) {
  std::cerr << name << ": " << io::escapeText(message) << '\n';
}

namespace {

/// Flushes and closes stdout; the error text if that fails.
std::string closeStdout() {
  std::cout.flush();
  const bool stream_failed = !std::cout;
  errno = 0;
  const bool flush_failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  const int flush_errno = errno;
  const bool close_failed = std::fclose(stdout) != 0;
  const int close_errno = errno;
  if (!stream_failed && !flush_failed && !close_failed) return {};
  const int e = flush_failed ? flush_errno : close_errno;
  return std::string("cannot write the output to stdout") +
         (e != 0 ? std::string(": ") + std::strerror(e) : std::string());
}

}  // namespace

int runGuarded(std::string_view name, const std::function<int()>& body) {
  int rc = kExitOk;
  try {
    rc = body();
  } catch (const InputError& e) {
    printError(name, e.what());
    rc = kExitBadInput;
  } catch (const EvaluationError& e) {
    printError(name, std::string("stopped: ") + e.what());
    rc = kExitStopped;
  } catch (const OutputError& e) {
    printError(name, e.what());
    rc = kExitIoError;
  } catch (const Interrupted& e) {
    printError(name, e.what());
    rc = kExitInterrupted;
  } catch (const std::exception& e) {
    printError(name, std::string("internal error (a bug, please report it): ") + e.what());
    rc = kExitSoftware;
  } catch (...) {
    printError(name, "internal error (a bug, please report it): an unknown exception");
    rc = kExitSoftware;
  }
  return rc;
}

int finishStdout(std::string_view name, int rc) {
  const std::string failed = closeStdout();
  if (failed.empty()) return rc;
  if (rc == kExitIoError) return rc;  // the failed write has been reported: once is enough
  printError(name, failed);
  return rc == kExitBadInput || rc == kExitSoftware || rc == kExitInterrupted ? rc : kExitIoError;
}

void checkInputPath(const std::string& path) {
  if (path == "-") return;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path + ": is a directory, not a spacecraft file");
}

void checkOutputPath(const std::string& option, const std::string& value) {
  if (value.empty()) throw InputError(option + ": an empty file name");
  if (value.front() == '-')
    throw InputError(option + " " + value + ": looks like an option, not a file name (write ./" +
                     value + " for a file of that name)");
}

}  // namespace dsdsa::run
