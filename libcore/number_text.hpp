#pragma once
// The two ways dsdsa writes a number as text, below every layer (model/, io/ and run/ all use
// them): for people (the tables' cells, the '#' lines, every message; docs/dsdsa-tools.md) and
// for a reader that must get the very same double back (a TOML override, the linear model).
#include <string>

namespace dsdsa {

/// 12 significant digits (printf's %.12g); a zero is "0", never "-0"; "nan", "inf", "-inf".
std::string numberText(double value);

/// 17 significant digits (printf's %.17g): reads back as the same double, bit for bit.
std::string exactNumberText(double value);

}  // namespace dsdsa
