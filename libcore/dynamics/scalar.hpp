#pragma once
// The scalar types the templated kinematics and energies are instantiated with:
// double (values, finite differences), and Dual<Jet<N>> for the equations of motion.
// Jet<N> is Eigen's AutoDiffScalar with a fixed-size derivative vector of N >= 2 dof
// entries (on the stack; constants get zero derivatives, never empty ones).
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "dynamics/dual.hpp"

namespace dsdsa::dynamics {

template <int N>
using Jet = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;
template <int N>
using DualJet = Dual<Jet<N>>;

/// The plain double value of any scalar.
inline double scalarValue(double x) { return x; }
template <class D>
double scalarValue(const Eigen::AutoDiffScalar<D>& x) {
  return x.value();
}
template <class T>
double scalarValue(const Dual<T>& x) {
  return scalarValue(x.a);
}

}  // namespace dsdsa::dynamics
