#pragma once
// dsdsa-compare --plot: the comparison drawn by gnuplot into a PNG (io::gnuplotScript).
#include <stdexcept>
#include <string>

#include "io/compare.hpp"

namespace dsdsa::run {

/// gnuplot is missing or failed, or there is nothing to plot: dsdsa-compare exits 4.
class PlotError : public std::runtime_error {
 public:
  explicit PlotError(const std::string& what) : std::runtime_error(what) {}
};

/// InputError for a --plot target that is not a file name one may write: a control character
/// in it (it would reach gnuplot's code), no such directory, or an existing non-regular file.
void checkPlotTarget(const std::string& out_png);

/// Renders the comparison into out_png: gnuplot, run on a temporary script, writes a new
/// temporary file beside out_png (run::createTemporaryBeside, never through a planted link),
/// renamed to out_png with its mode (run::replacementMode); neither temporary is left behind.
/// PlotError when there is nothing to plot or gnuplot fails.
void plotComparison(const io::Comparison& c, const io::Table& a, const io::Table& b,
                    const std::string& out_png);

}  // namespace dsdsa::run
