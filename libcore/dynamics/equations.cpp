#include "dynamics/equations.hpp"

#include <string>

#include "dynamics/energy.hpp"

namespace dsdsa::dynamics {
namespace {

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

/// The AD route with Jet<N>: gradient over (q, q') of L, with a dual direction
/// (q', 0, theta = 1) on top. M comes from the velocity Jacobians: L is quadratic in q'
/// through Ttilde = sum of weighted squares of velocity components, each linear in q'.
template <int N>
Equations computeEquations(const model::Spacecraft& sc, const State& st, model::Regime regime) {
  using J = Jet<N>;
  using D = Dual<J>;
  const int n = sc.dof();
  std::vector<D> q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = D(J(st.q[i], N, i), J(st.qd[i]));
    qd[i] = D(J(st.qd[i], N, n + i), J(0.0));
  }
  const D theta(J(st.theta), J(1.0));
  EquationsVisitor<N> visit(n);
  const SystemSample<D> s = sampleSystem(sc, q, qd, theta, regime, visit);
  const D L = lagrangian(sc, s, visit.sums, theta);

  Equations eq;
  eq.lagrangian = L.a.value();
  eq.momentum = L.a.derivatives().segment(n, n);
  eq.f = L.a.derivatives().head(n) - L.b.derivatives().segment(n, n);

  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  eq.M = std::move(visit.M);
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd g = s.omega[a].a.derivatives().segment(n, n);
    eq.M.noalias() += J0[a] * g * g.transpose();
  }
  eq.M.noalias() -= (1.0 / sc.totalMass_kg()) * visit.Gsum.transpose() * visit.Gsum;
  eq.M *= s.nu.a.value();

  // Generalized forces: Q_theta / n = Q / (n^2 nu).
  if (sc.description().generalized_force) {
    const Eigen::VectorXd Q = sc.description().generalized_force(st.theta, st.q, st.qd);
    if (Q.size() != n)
      throw EvaluationError("generalized force hook returned " + std::to_string(Q.size()) +
                            " components, expected " + std::to_string(n));
    const double mm = sc.meanMotion();
    eq.f += Q / (mm * mm * s.nu.a.value());
  }
  return eq;
}

}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  const int n = sc.dof();
  if (s.q.size() != n || s.qd.size() != n)
    throw EvaluationError("state has " + std::to_string(s.q.size()) +
                          " coordinates, the spacecraft " + std::to_string(n));
  checkRegular(s.q[1], s.q.data(), s.qd.data(), n);
  const int need = 2 * n;
  if (need <= 8) return computeEquations<8>(sc, s, regime);
  if (need <= 16) return computeEquations<16>(sc, s, regime);
  if (need <= 32) return computeEquations<32>(sc, s, regime);
  if (need <= 64) return computeEquations<64>(sc, s, regime);
  if (need <= 96) return computeEquations<96>(sc, s, regime);
  throw InputError("the spacecraft has " + std::to_string(n) +
                   " degrees of freedom; at most 48 are supported");
}

Eigen::VectorXd accelerations(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  const Equations eq = equationsOfMotion(sc, s, regime);
  Eigen::VectorXd qdd = eq.M.llt().solve(eq.f);
  if (!qdd.allFinite()) throw EvaluationError("non-finite acceleration (mass matrix singular?)");
  return qdd;
}

double lagrangianValue(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  checkRegular(s.q[1], s.q.data(), s.qd.data(), sc.dof());
  std::vector<double> q(s.q.data(), s.q.data() + s.q.size());
  std::vector<double> qd(s.qd.data(), s.qd.data() + s.qd.size());
  return lagrangian(sc, q, qd, s.theta, regime);
}

double jacobiIntegral(const model::Spacecraft& sc, const State& s) {
  const Equations eq = equationsOfMotion(sc, s);
  return s.qd.dot(eq.momentum) - eq.lagrangian;
}

Eigen::VectorXd ratesAfterJump(const model::Spacecraft& sc, const State& at_break,
                               model::Regime before, model::Regime after) {
  const Eigen::VectorXd p_before = equationsOfMotion(sc, at_break, before).momentum;
  State rest = at_break;
  rest.qd.setZero();
  const Equations eq_after = equationsOfMotion(sc, rest, after);  // p = M q' + N
  return eq_after.M.llt().solve(p_before - eq_after.momentum);
}

double runTime_s(const model::Spacecraft& sc, double theta) { return runTime(sc, theta); }

}  // namespace dsdsa::dynamics
