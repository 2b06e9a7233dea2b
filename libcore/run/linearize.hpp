#pragma once
// dsdsa-linearize's run (and dsdsa.linearize in Python): a spacecraft file -> the linear
// state-space model about one of its relative equilibria (analysis/state_space.hpp).
#include <cstdint>
#include <string>

#include "analysis/state_space.hpp"
#include "io/spacecraft_file.hpp"

namespace dsdsa::run {

struct LinearizeSettings {
  double at_minute = 0.0;  ///< every prescribed quantity frozen at this time
  /// 0: the equilibrium nearest the file's initial state (its own orientation); k >= 1: the
  /// k-th of dsdsa-equilibria's list with the same starts and seed.
  int equilibrium = 0;
  int starts = 200;
  std::uint64_t seed = 1;
  analysis::ControlInputs inputs = analysis::ControlInputs::BodyTorques;
};

struct LinearModel {
  analysis::StateSpace model;
  std::string about;  ///< "equilibrium x0=+X y0=+Y z0=+Z (chart ...)"
};

/// InputError for bad settings or a problem without equilibria (elliptic orbit, prescribed
/// motion left unfrozen); EvaluationError when no equilibrium is found near the initial state.
LinearModel linearizeFile(const io::SpacecraftFile& f, const LinearizeSettings& s);

}  // namespace dsdsa::run
