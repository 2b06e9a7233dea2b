#pragma once
// The scalar types the templated kinematics and energies are instantiated with:
// double (values, finite differences), and Dual<Jet<N>> for the equations of motion.
// Jet<N> is Eigen's AutoDiffScalar with a fixed-size derivative vector of N >= 2 dof
// entries (on the stack; constants get zero derivatives, never empty ones).
#include <Eigen/Dense>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

namespace dsdsa::dynamics {
template <int N>
using Jet = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// Eigen's atan2 of AutoDiffScalars with the derivative on the stack: the same arithmetic
/// (unsupported/Eigen/src/AutoDiff/AutoDiffScalar.h), without the dynamic-size result.
template <int N>
Jet<N> atan2Value(const Jet<N>& a, const Jet<N>& b) {
  const double squared_hypot = a.value() * a.value() + b.value() * b.value();
  return Jet<N>(std::atan2(a.value(), b.value()),
                (a.derivatives() * b.value() - a.value() * b.derivatives()) / squared_hypot);
}
}  // namespace dsdsa::dynamics

#include "dynamics/dual.hpp"

namespace dsdsa::dynamics {

template <int N>
using DualJet = Dual<Jet<N>>;

/// The scalar of what depends on theta alone (the orbit, the prescribed profiles, the
/// deployed length): for the AD scalar Dual<Jet<N>> a Dual over double, since its
/// derivatives over (q, q') vanish; any other scalar is its own. `part` takes the value and
/// the dual part (exact: the derivative vectors are zero), `lift` puts them back with zero
/// derivative vectors. The same arithmetic on fewer numbers: the values agree to the bit.
template <class S>
struct ThetaScalarOf {
  using type = S;
  static const S& part(const S& x) { return x; }
  static const S& lift(const S& x) { return x; }
};
template <int N>
struct ThetaScalarOf<Dual<Jet<N>>> {
  using type = Dual<double>;
  static Dual<double> part(const Dual<Jet<N>>& x) { return Dual<double>(x.a.value(), x.b.value()); }
  static Dual<Jet<N>> lift(const Dual<double>& x) { return Dual<Jet<N>>(Jet<N>(x.a), Jet<N>(x.b)); }
};
template <class S>
using ThetaScalar = typename ThetaScalarOf<S>::type;

/// x * y for x depending on theta alone: Dual<Jet<N>>'s product without the terms that
/// vanish with x's derivative vectors (the same sums otherwise).
template <class S>
S thetaTimes(const ThetaScalar<S>& x, const S& y) {
  if constexpr (std::is_same_v<ThetaScalar<S>, S>) {
    return x * y;
  } else if constexpr (!requires { y.a.derivatives(); }) {
    return ThetaScalarOf<S>::lift(x) * y;  // the tape scalar (tape.hpp): one recorded product
  } else {
    using J = decltype(y.a);
    return S(J(x.a * y.a.value(), y.a.derivatives() * x.a),
             J(x.a * y.b.value() + x.b * y.a.value(),
               y.b.derivatives() * x.a + y.a.derivatives() * x.b));
  }
}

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
