#pragma once
// What the two AD routes to the equations of motion share (equations.cpp: from the
// appendage moments by reverse-mode AD, tape.hpp; equations_pointwise.cpp: point by point
// with the forward Dual<Jet<N>>, the reference): the check of the state and the finish of M
// (the body's J0, the Koenig term, nu) and f (the generalized forces); for the reference
// route the AD variables, Lagrange's equations from L and the choice of the derivative size.
// Internal to libcore/dynamics.
#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/generalized_forces.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/scalar.hpp"

namespace dsdsa::dynamics::detail {

/// The AD variables: q with derivative slot i and dual part q', q' with slot n + i, and
/// theta with dual part 1. `set` reuses the storage (no allocation after the first state).
template <int N>
struct AdState {
  std::vector<Dual<Jet<N>>> q, qd;
  Dual<Jet<N>> theta;
  AdState() = default;
  AdState(const State& st, int n) { set(st, n); }
  void set(const State& st, int n) {
    using J = Jet<N>;
    using D = Dual<J>;
    q.resize(static_cast<size_t>(n));
    qd.resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      q[i] = D(J(st.q[i], N, i), J(st.qd[i]));
      qd[i] = D(J(st.qd[i], N, n + i), J(0.0));
    }
    theta = D(J(st.theta), J(1.0));
  }
};

/// d x / dq' (the Jet slots n .. 2n) of an AD scalar.
template <int N>
Eigen::VectorXd rateGradient(const Dual<Jet<N>>& x, int n) {
  return x.a.derivatives().segment(n, n);
}

/// The central body's part of M: sum_a J0_a g_a g_a^T, g_a = d omega_a / dq' (nonzero on
/// the libration angles 0..2 only).
inline void addBodyInertia(const model::Spacecraft& sc, const Eigen::Matrix3d& body_rate_jac,
                           Eigen::MatrixXd& M) {
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      double sum = 0.0;
      for (int a = 0; a < 3; ++a) sum += J0[a] * body_rate_jac(a, i) * body_rate_jac(a, j);
      M(i, j) += sum;
    }
}

/// The Koenig term and the scale of M (-M_tot^-1 Gsum^T Gsum, times nu), then the
/// generalized forces (the hook's and the hinge dampers') into f.
inline void finishMassMatrix(const model::Spacecraft& sc, const State& st, double nu,
                             const Eigen::MatrixXd& Gsum, Equations& eq) {
  // M = nu (M - Gsum^T Gsum / M_tot), entry by entry (the symmetric pair from one sum).
  const double inv_mass = 1.0 / sc.totalMass_kg();
  const int n = static_cast<int>(eq.M.rows());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i <= j; ++i) {
      const double koenig = inv_mass * (Gsum(0, i) * Gsum(0, j) + Gsum(1, i) * Gsum(1, j) +
                                        Gsum(2, i) * Gsum(2, j));
      eq.M(i, j) = nu * (eq.M(i, j) - koenig);
      if (i != j) eq.M(j, i) = nu * (eq.M(j, i) - koenig);
    }
  // Generalized forces (the hook, modal and hinge damping, control): Q_theta / n = Q / (n^2 nu).
  eq.control_torque_nm = addGeneralizedForces(sc, st, eq.M, nu, eq.f);
}

/// Lagrange's equations from L and the material part of M (sum over the material of
/// m G^T G and sum m G, G = d w / dq'): adds the central body's J0 terms and the centre-of-
/// mass (Koenig) term to M, scales by nu, and adds the generalized forces (the hook's and the
/// hinge dampers'). On entry eq.M
/// holds the material part; eq's storage is reused (no allocation at a repeated size).
template <int N>
void finishEquations(const model::Spacecraft& sc, const State& st,
                     const SystemSample<Dual<Jet<N>>>& s, const Dual<Jet<N>>& L,
                     const Eigen::MatrixXd& Gsum, Equations& eq) {
  const int n = sc.dof();
  eq.lagrangian = L.a.value();
  eq.momentum = L.a.derivatives().segment(n, n);
  eq.f = L.a.derivatives().head(n) - L.b.derivatives().segment(n, n);

  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  for (int a = 0; a < 3; ++a) {
    const auto g = s.omega[a].a.derivatives().segment(n, n);
    eq.M.noalias() += J0[a] * g * g.transpose();
  }
  finishMassMatrix(sc, st, s.nu.a.value(), Gsum, eq);
}

/// Throws EvaluationError unless the state has the spacecraft's size and is regular
/// (finite, away from the Bryant singularity).
inline void checkState(const model::Spacecraft& sc, const State& s) {
  const int n = sc.dof();
  if (s.q.size() != n || s.qd.size() != n)
    throw EvaluationError("state has " + std::to_string(s.q.size()) +
                          " coordinates, the spacecraft " + std::to_string(n));
  checkRegular(s.q[1], s.q.data(), s.qd.data(), n);
}

/// Checks the state and picks the derivative size N >= 2 dof of the AD route.
/// `max_size` bounds the sizes instantiated (the reference route needs fewer);
/// `exact_small` adds the sizes 10, 12 and 14 (every AD operation costs in proportion to
/// N: the SFU, 5 DOF, and the Shuttle beam, 7 DOF, need exactly 10 and 14).
template <template <int> class Route, int max_size = 96, bool exact_small = false>
decltype(auto) dispatch(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  checkState(sc, s);
  const int n = sc.dof();
  const int need = 2 * n;
  if (need > max_size)
    throw InputError("the spacecraft has " + std::to_string(n) + " degrees of freedom; at most " +
                     std::to_string(max_size / 2) + " are supported" +
                     (max_size < 96 ? " by the point-by-point reference route" : ""));
  if (need <= 8) return Route<8>::run(sc, s, regime);
  if constexpr (exact_small) {
    if (need <= 10) return Route<10>::run(sc, s, regime);
    if (need <= 12) return Route<12>::run(sc, s, regime);
    if (need <= 14) return Route<14>::run(sc, s, regime);
  }
  if (need <= 16) return Route<16>::run(sc, s, regime);
  if constexpr (max_size <= 32) {
    return Route<32>::run(sc, s, regime);
  } else {
    if (need <= 32) return Route<32>::run(sc, s, regime);
    if (need <= 64) return Route<64>::run(sc, s, regime);
    return Route<96>::run(sc, s, regime);
  }
}

}  // namespace dsdsa::dynamics::detail
