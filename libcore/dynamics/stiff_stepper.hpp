#pragma once
// Boost.Odeint's Rosenbrock 4 (dense output) over one stretch of true anomaly, behind a
// plain interface: its translation unit is compiled as C++17, since Boost 1.74's uBLAS
// (the stepper's required vector and matrix types) calls std::allocator::construct,
// which C++20 removed. Nothing of uBLAS crosses this header.
#include <functional>
#include <vector>

#include "dynamics/sample_times.hpp"

namespace dsdsa::dynamics {

struct StiffSystem {
  /// dx/dtheta at (x, theta).
  std::function<void(const std::vector<double>& x, std::vector<double>& dxdt, double theta)> rhs;
  /// The Jacobian d(dx/dtheta)/dx, row-major (size x size), and d(dx/dtheta)/dtheta.
  std::function<void(const std::vector<double>& x, std::vector<double>& jac, double theta,
                     std::vector<double>& dfdtheta)>
      jacobian;
};

/// Integrates x through the increasing anomalies `times` (times[0] is the start), calling
/// observe(x, theta) at each of them. Exceptions of the callbacks propagate.
void integrateStiff(const StiffSystem& sys, std::vector<double>& x,
                    const SampleTimes& times, double dt0, double atol, double rtol,
                    const std::function<void(const std::vector<double>&, double)>& observe);

}  // namespace dsdsa::dynamics
