#include "run/sim_tool.hpp"

#include <unistd.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "io/table.hpp"
#include "run/interrupt.hpp"
#include "run/output_file.hpp"
#include "run/sim_run.hpp"
#include "run/tool_main.hpp"

namespace dsdsa::run {
namespace {

/// Progress on stderr: a bar on a terminal, a line every 10% otherwise.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  ~Progress() { done(); }
  void operator()(double f) {
    if (quiet_) return;
    const int pct = static_cast<int>(std::floor(f * 100.0 + 1e-9));
    if (tty_) {
      if (pct == last_) return;
      last_ = pct;
      const int w = 40, fill = pct * w / 100;
      std::cerr << "\rdsdsa-sim [" << std::string(static_cast<size_t>(fill), '#')
                << std::string(static_cast<size_t>(w - fill), ' ') << "] " << pct << "%"
                << std::flush;
    } else {
      const int tenth = pct / 10;
      if (tenth == last_) return;
      last_ = tenth;
      std::cerr << "dsdsa-sim: " << tenth * 10 << "%\n";
    }
  }
  void done() {
    if (!quiet_ && tty_ && last_ >= 0) std::cerr << '\n';
    last_ = -1;
  }

 private:
  bool quiet_, tty_;
  int last_ = -1;
};

}  // namespace

int runSimTool(const io::SpacecraftFile& f, const io::RunSettings& r, const SimToolOptions& o) {
  const bool to_file = !o.out_path.empty();
  const model::Spacecraft& sc = *f.spacecraft;  // built once, by the reader
  const std::vector<std::string> meta = simMetadata(f, r, o.sets, jacobiConserved(sc));
  // Rows are written as they come (docs/dsdsa-sim.md): the header first, the end-of-run
  // lines after the rows. The first Ctrl-C ends the run after the current step.
  const InterruptScope interrupt_scope(/*graceful=*/true, "dsdsa-sim");
  Progress progress(o.quiet);
  SimResult res;
  auto write = [&](std::ostream& os) {
    // The header with the first row: a run refused at its start (InputError) prints nothing.
    std::optional<io::TableWriter> w;
    auto writer = [&]() -> io::TableWriter& {
      if (!w) w.emplace(os, meta, simColumns(sc));
      return *w;
    };
    SimStreaming stream;
    stream.row = [&](const std::vector<double>& row) {
      writer().row(row);
      if (!os)
        throw OutputError(to_file ? "cannot write " + o.out_path
                                  : "cannot write the output to stdout");
    };
    stream.progress = [&](double frac) { progress(frac); };
    stream.interrupt = interruptFlag();
    res = simulateStreaming(sc, io::initialState(sc, f), r, stream);
    progress.done();
    for (const std::string& line : simTrailer(res)) writer().comment(line);
    if (res.interrupted)  // -o: the temporary file is removed, OUT untouched
      throw Interrupted(res.stop_reason + " (SIGINT): " + std::to_string(res.row_count) + " rows " +
                        (to_file ? "discarded, " + o.out_path + " untouched" : "written"));
  };
  if (to_file)
    writeOutputFile(o.out_path, write);
  else
    write(std::cout);
  if (o.quiet) {
    const std::string summary = samplingSummary(sc, r, res);
    if (!summary.empty()) std::cerr << "dsdsa-sim: note: " << summary << '\n';
  } else {
    for (const std::string& note : samplingNotes(sc, r, res))
      std::cerr << "dsdsa-sim: note: " << note << '\n';
  }
  if (!res.fast_modes_report.empty())
    std::cerr << "dsdsa-sim: note: " << res.fast_modes_report << '\n';
  if (!res.warning.empty()) std::cerr << "dsdsa-sim: warning: " << res.warning << '\n';
  if (res.stopped) {
    printError("dsdsa-sim", "stopped: " + res.stop_reason);
    return kExitStopped;
  }
  return kExitOk;
}

}  // namespace dsdsa::run
