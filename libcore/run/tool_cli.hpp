#pragma once
// The tools' command lines (CLI11, header-only: only the tools include this): --version on
// every tool and a parse error as one line "dsdsa-X: ...", exit 2.
#include <CLI/CLI.hpp>
#include <string>

#include "dsdsa/version.hpp"
#include "run/tool_main.hpp"

namespace dsdsa::run {

/// Parses the command line into `app` and runs `body` under runGuarded: --help and --version
/// print to stdout and exit 0; a parse error is one line on stderr naming the option, exit 2.
template <class Body>
int runTool(const std::string& name, CLI::App& app, int argc, char** argv, Body&& body) {
  app.set_version_flag("--version", std::string(dsdsa::kVersion));
  return finishStdout(name, runGuarded(name, [&]() -> int {
                        try {
                          app.parse(argc, argv);
                        } catch (const CLI::Success& e) {  // --help, --version
                          return app.exit(e);
                        } catch (const CLI::ParseError& e) {
                          printError(name, std::string(e.what()) + " (see --help)");
                          return kExitBadInput;
                        }
                        return body();
                      }));
}

}  // namespace dsdsa::run
