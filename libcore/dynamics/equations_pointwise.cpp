#include <string>

#include "dynamics/energy.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/equations_ad.hpp"

namespace dsdsa::dynamics {
namespace {

using detail::AdState;
using detail::finishEquations;

/// The AD route with Jet<N>: gradient over (q, q') of L, with a dual direction
/// (q', 0, theta = 1) on top. M comes from the velocity Jacobians: L is quadratic in q'
/// through Ttilde = sum of weighted squares of velocity components, each linear in q'.
/// Visits the points once: the energy sums, and M = nu [sum_a J0_a g_a g_a^T +
/// sum_p m_p G_p^T G_p - M_tot G_cm^T G_cm] with G_p = d w_p / dq' (3 x n).
template <int N>
struct EquationsVisitor {
  using D = Dual<Jet<N>>;
  EnergySums<D> sums;
  int n;
  Eigen::MatrixXd M, Gsum, G;
  explicit EquationsVisitor(int dof)
      : n(dof),
        M(Eigen::MatrixXd::Zero(dof, dof)),
        Gsum(Eigen::MatrixXd::Zero(3, dof)),
        G(3, dof) {}
  void frame(const SystemSample<D>& s) { sums.frame(s); }
  void point(const D& m, const V3<D>& pos, const V3<D>& vel) {
    sums.point(m, pos, vel);
    for (int c = 0; c < 3; ++c) G.row(c) = vel[c].a.derivatives().segment(n, n).transpose();
    const double mass = m.a.value();
    M.noalias() += mass * G.transpose() * G;
    Gsum += mass * G;
  }
};

/// The same equations point by point (kinematics.hpp), the reference route.
template <int N>
Equations computeEquationsPointwise(const model::Spacecraft& sc, const State& st,
                                    model::Regime regime) {
  using D = Dual<Jet<N>>;
  const int n = sc.dof();
  const AdState<N> ad(st, n);
  EquationsVisitor<N> visit(n);
  const SystemSample<D> s = sampleSystem(sc, ad.q, ad.qd, ad.theta, regime, visit);
  const D L = lagrangian(sc, ad.q, s, visit.sums, ad.theta);
  Equations eq;
  eq.M = std::move(visit.M);
  finishEquations<N>(sc, st, s, L, visit.Gsum, eq);
  return eq;
}

template <int N>
struct Pointwise {
  static Equations run(const model::Spacecraft& sc, const State& s, model::Regime r) {
    return computeEquationsPointwise<N>(sc, s, r);
  }
};

}  // namespace

Equations equationsOfMotionPointwise(const model::Spacecraft& sc, const State& s,
                                     model::Regime regime) {
  return detail::dispatch<Pointwise, 32>(sc, s, regime);
}

}  // namespace dsdsa::dynamics
