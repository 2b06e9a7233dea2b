#pragma once
// The spacecraft file (TOML, toml++): central body, orbit, appendages, maneuvers,
// initial conditions and run settings, with units in the key names (degrees and
// minutes at this edge only). Documented in docs/spacecraft-file.md.
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/spacecraft.hpp"
#include "model/state.hpp"

namespace dsdsa::io {

/// Run settings a file may carry; command-line options override them.
struct RunSettings {
  double theta_end_deg = 360.0;  ///< integrate to theta0 + this
  double step_deg = 1.0;         ///< output sample spacing
  /// A span in time instead (both > 0, or both 0: the span in true anomaly above): integrate
  /// `minutes` from the start, a row every `step_min` (docs/spacecraft-file.md, [run]).
  double minutes = 0.0;
  double step_min = 0.0;
  double rtol = 1e-10;
  double atol = 1e-12;
  std::string method = "auto";  ///< auto | bdf | adams | erk8 | dopri5 | rkf78 | rosenbrock4
  double atol_angle = 0.0;       ///< atol of angles [rad] for bdf, adams, erk8 (0: atol)
  double atol_modal_m = 0.0;     ///< atol of modal coordinates [m] for bdf, adams, erk8 (0: atol)
  double angle_limit_deg = 0.0;   ///< stop when a libration angle exceeds this (0: none)
  std::string fast_modes = "auto";  ///< auto | resolved | quasi-static (dynamics/fast_modes.hpp)
  double fast_mode_ratio = 100.0;  ///< quasi-static above this slowest frequency / orbital rate
};

struct SpacecraftFile {
  model::SpacecraftDescription description;  ///< not yet validated (model::Spacecraft does that)
  RunSettings run;
  /// Initial coordinates and rates by coordinate name of model::CoordinateLayout
  /// ("yaw", "roll", "pitch", "alpha1_z", "u1_x1"), SI: rad, m, and per rad of theta.
  std::map<std::string, double> initial_q;
  std::map<std::string, double> initial_qd;
  std::string source;        ///< path, or "-" for stdin
  std::string content_hash;  ///< FNV-1a 64 of the file text, hex
  std::string title;         ///< optional case title (thesis figure)
  /// The validated model::Spacecraft of `description` as read (with its quadrature tables),
  /// built once by the reader for every user of the file; stale if `description` is changed.
  std::shared_ptr<const model::Spacecraft> spacecraft;
};

/// Parses TOML text. `overrides` are "dotted.key=value" (TOML value syntax) applied to
/// the document before it is interpreted. Throws InputError: "source:line:column: ..."
/// for syntax errors; the key and what was expected for an unknown key (with the nearest
/// valid key suggested), a missing key, a wrong type or a nonphysical value.
SpacecraftFile parseSpacecraftFile(std::string_view text, const std::string& source,
                                   const std::vector<std::string>& overrides = {});
/// A spacecraft file's text parsed once (TOML syntax checked), to be interpreted with
/// different overrides (e.g. at every point of a stability chart) without reading or parsing
/// the text again. Cheap to copy; the parsed document is shared and never changed.
class SpacecraftDocument {
 public:
  /// InputError "source:line:column: ..." for a syntax error.
  SpacecraftDocument(std::string_view text, std::string source);
  /// The file with `overrides` ("dotted.key=value") applied to a copy of the document.
  SpacecraftFile interpret(const std::vector<std::string>& overrides = {}) const;

 private:
  struct Parsed;
  std::shared_ptr<const Parsed> parsed_;
  std::string source_, content_hash_;
};

/// The text of a spacecraft file ("-": stdin), at most io::kMaxSpacecraftFileBytes, read once
/// (io/input_file.hpp: a directory, a device or a larger input is InputError).
std::string readSpacecraftText(const std::string& path);

/// Reads a path ("-": stdin) and parses it.
SpacecraftFile loadSpacecraftFile(const std::string& path,
                                  const std::vector<std::string>& overrides = {});

/// FNV-1a 64 of the text as 16 lower-case hex digits (SpacecraftFile::content_hash).
std::string fnv1a64Hex(std::string_view text);

/// The initial state in the spacecraft's coordinates; InputError for a name the layout
/// does not have.
model::State initialState(const model::Spacecraft& sc, const SpacecraftFile& f);

}  // namespace dsdsa::io
