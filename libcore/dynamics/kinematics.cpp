#include "dynamics/kinematics.hpp"

namespace dsdsa::dynamics {

void checkRegular(double roll_rad, const double* q, const double* qd, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(q[i]) || !std::isfinite(qd[i])) {
      std::ostringstream os;
      os << "non-finite coordinate or rate at index " << i << " (q = " << q[i] << ", q' = " << qd[i]
         << ")";
      throw EvaluationError(os.str());
    }
  if (std::abs(std::cos(roll_rad)) < kBryantSingularCos) {
    std::ostringstream os;
    os << "Bryant-angle singularity: roll = " << roll_rad * 180.0 / M_PI
       << " deg (|cos roll| < 1e-6); measure the angles from a reference orientation "
          "(central_body.reference) that keeps roll away from +-90 deg";
    throw EvaluationError(os.str());
  }
}

}  // namespace dsdsa::dynamics
