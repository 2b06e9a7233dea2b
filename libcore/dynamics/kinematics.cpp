#include "dynamics/kinematics.hpp"

#include "number_text.hpp"

namespace dsdsa::dynamics {

void checkRegular(double roll_rad, const double* q, const double* qd, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(q[i]) || !std::isfinite(qd[i])) {
      throw EvaluationError("non-finite coordinate or rate at index " + std::to_string(i) +
                            " (q = " + numberText(q[i]) + ", q' = " + numberText(qd[i]) + ")");
    }
  if (std::abs(std::cos(roll_rad)) < kBryantSingularCos) {
    throw EvaluationError(
        "Bryant-angle singularity: roll = " + numberText(roll_rad * 180.0 / M_PI) +
        " deg (|cos roll| < " + numberText(kBryantSingularCos) +
        "); measure the angles from a reference orientation "
        "(central_body.reference) that keeps roll away from +-90 deg");
  }
}

}  // namespace dsdsa::dynamics
