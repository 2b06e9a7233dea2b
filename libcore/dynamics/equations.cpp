#include "dynamics/equations.hpp"

#include <string>

#include "dynamics/energy.hpp"

namespace dsdsa::dynamics {
namespace {

/// The AD route with Jet<N>: gradient over (q, q') of L, with a dual direction
/// (q', 0, theta = 1) on top. M comes from the velocity Jacobians: L is quadratic in q'
/// through Ttilde = sum of weighted squares of velocity components, each linear in q'.
template <int N>
Equations computeEquations(const model::Spacecraft& sc, const State& st, model::Side side) {
  using J = Jet<N>;
  using D = Dual<J>;
  const int n = sc.dof();
  std::vector<D> q(n), qd(n);
  for (int i = 0; i < n; ++i) {
    q[i] = D(J(st.q[i], N, i), J(st.qd[i]));
    qd[i] = D(J(st.qd[i], N, n + i), J(0.0));
  }
  const D theta(J(st.theta), J(1.0));
  const SystemSample<D> s = sampleSystem(sc, q, qd, theta, side);
  const D L = lagrangian(sc, s, theta);

  Equations eq;
  eq.lagrangian = L.a.value();
  eq.momentum = L.a.derivatives().segment(n, n);
  eq.f = L.a.derivatives().head(n) - L.b.derivatives().segment(n, n);

  // M = nu [sum_a J0_a g_a g_a^T + sum_p m_p G_p^T G_p - M_tot G_cm^T G_cm].
  const double nu = s.nu.a.value();
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  eq.M.setZero(n, n);
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd g = s.omega[a].a.derivatives().segment(n, n);
    eq.M.noalias() += J0[a] * g * g.transpose();
  }
  Eigen::MatrixXd G(3, n), Gcm = Eigen::MatrixXd::Zero(3, n);
  for (const MassPoint<D>& p : s.points) {
    for (int c = 0; c < 3; ++c) G.row(c) = p.vel[c].a.derivatives().segment(n, n).transpose();
    const double m = p.mass.a.value();
    eq.M.noalias() += m * G.transpose() * G;
    Gcm += m * G;
  }
  const double Mtot = sc.totalMass_kg();
  eq.M.noalias() -= (1.0 / Mtot) * Gcm.transpose() * Gcm;
  eq.M *= nu;

  // Generalized forces: Q_theta / n = Q / (n^2 nu).
  if (sc.description().generalized_force) {
    const Eigen::VectorXd Q = sc.description().generalized_force(st.theta, st.q, st.qd);
    if (Q.size() != n)
      throw EvaluationError("generalized force hook returned " + std::to_string(Q.size()) +
                            " components, expected " + std::to_string(n));
    const double mm = sc.meanMotion();
    eq.f += Q / (mm * mm * nu);
  }
  return eq;
}

}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Side side) {
  const int n = sc.dof();
  if (s.q.size() != n || s.qd.size() != n)
    throw EvaluationError("state has " + std::to_string(s.q.size()) + " coordinates, the spacecraft " +
                          std::to_string(n));
  checkRegular(s.q[1], s.q.data(), s.qd.data(), n);
  const int need = 2 * n;
  if (need <= 8) return computeEquations<8>(sc, s, side);
  if (need <= 16) return computeEquations<16>(sc, s, side);
  if (need <= 32) return computeEquations<32>(sc, s, side);
  if (need <= 64) return computeEquations<64>(sc, s, side);
  if (need <= 96) return computeEquations<96>(sc, s, side);
  throw InputError("the spacecraft has " + std::to_string(n) +
                   " degrees of freedom; at most 48 are supported");
}

Eigen::VectorXd accelerations(const model::Spacecraft& sc, const State& s, model::Side side) {
  const Equations eq = equationsOfMotion(sc, s, side);
  Eigen::VectorXd qdd = eq.M.llt().solve(eq.f);
  if (!qdd.allFinite()) throw EvaluationError("non-finite acceleration (mass matrix singular?)");
  return qdd;
}

double lagrangianValue(const model::Spacecraft& sc, const State& s, model::Side side) {
  checkRegular(s.q[1], s.q.data(), s.qd.data(), sc.dof());
  std::vector<double> q(s.q.data(), s.q.data() + s.q.size());
  std::vector<double> qd(s.qd.data(), s.qd.data() + s.qd.size());
  return lagrangian(sc, q, qd, s.theta, side);
}

double jacobiIntegral(const model::Spacecraft& sc, const State& s) {
  const Equations eq = equationsOfMotion(sc, s);
  return s.qd.dot(eq.momentum) - eq.lagrangian;
}

Eigen::VectorXd ratesAfterJump(const model::Spacecraft& sc, const State& before) {
  const Eigen::VectorXd p_before = equationsOfMotion(sc, before, model::Side::Before).momentum;
  State rest = before;
  rest.qd.setZero();
  const Equations after = equationsOfMotion(sc, rest, model::Side::After);  // p = M q' + N
  return after.M.llt().solve(p_before - after.momentum);
}

}  // namespace dsdsa::dynamics
