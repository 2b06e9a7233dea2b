#pragma once
// dsdsa-sim after its command line (tools/dsdsa-sim.cpp parses it): the run streamed to stdout
// or to -o OUT, progress and notes on stderr, and the exit status (docs/dsdsa-sim.md).
#include <string>
#include <vector>

#include "io/spacecraft_file.hpp"

namespace dsdsa::run {

/// What the command line asked for besides the run settings.
struct SimToolOptions {
  std::vector<std::string> sets;  ///< the --set overrides, as given (for the metadata)
  std::string out_path;           ///< -o OUT; empty: stdout
  bool quiet = false;             ///< -q: no progress, the aliasing notes in one line
};

/// Runs `f` with the checked settings `r`: the table (header with the first row, the rows as
/// they come, the trailing '#' lines), the notes, "stopped: ..." for a run that stopped. Returns
/// kExitOk or kExitStopped; throws Interrupted (Ctrl-C), OutputError (a failed write) and
/// InputError, for runGuarded.
int runSimTool(const io::SpacecraftFile& f, const io::RunSettings& r, const SimToolOptions& o);

}  // namespace dsdsa::run
