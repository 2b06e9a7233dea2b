#pragma once
#include <stdexcept>
#include <string>

namespace dsdsa {

/// A nonphysical or inconsistent input: the message names the quantity and the
/// allowed range. Tools report it and exit with status 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

/// The equations cannot be evaluated at this state (Bryant-angle singularity, a
/// non-finite value). Tools report it and stop the run (exit status 3).
class EvaluationError : public std::runtime_error {
 public:
  explicit EvaluationError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace dsdsa
