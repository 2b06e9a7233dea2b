#pragma once
// SUNDIALS' integrators over one stretch of true anomaly between break points, behind a
// plain interface (nothing of SUNDIALS crosses this header): CVODE's BDF with a dense
// difference-quotient Jacobian for stiff runs, CVODE's Adams methods and ARKODE's explicit Fehlberg
// 7(8) with its Hermite dense output for smooth runs at tight tolerances. Both take one absolute
// tolerance per state component (error weights per kind of coordinate, docs/model.md section 1).
#include <functional>
#include <vector>

#include "dynamics/sample_times.hpp"

namespace dsdsa::dynamics {

struct SegmentProblem {
  /// dx/dtheta at (theta, x); x and dxdt have size x.size(). Exceptions propagate.
  std::function<void(double theta, const double* x, double* dxdt)> rhs;
  double rtol = 1e-10;
  std::vector<double> atol;  ///< one per component of x
};

/// Integrates x through the increasing anomalies `times` (times[0] is the start, not a step),
/// calling observe(x, theta) at each of them (times[0] included), with CVODE BDF (orders 1-5).
/// Throws std::runtime_error when CVODE gives up; exceptions of the callbacks propagate.
void integrateBdfCvode(const SegmentProblem& p, std::vector<double>& x,
                       const SampleTimes& times,
                       const std::function<void(const std::vector<double>&, double)>& observe);

/// The same with CVODE's Adams-Moulton methods (orders 1-12, fixed-point iteration): the
/// non-stiff runs; samples interpolated.
void integrateAdamsCvode(const SegmentProblem& p, std::vector<double>& x,
                         const SampleTimes& times,
                         const std::function<void(const std::vector<double>&, double)>& observe);

/// The same with ARKODE's explicit Fehlberg 7(8) (13 stages, 8th-order solution) and its
/// Hermite interpolant at the samples (steps do not end on them).
void integrateErk8Arkode(const SegmentProblem& p, std::vector<double>& x,
                         const SampleTimes& times,
                         const std::function<void(const std::vector<double>&, double)>& observe);

}  // namespace dsdsa::dynamics
