#include "dynamics/equations.hpp"

#include <string>

#include "dynamics/assembled.hpp"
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

/// The AD variables: q with derivative slot i and dual part q', q' with slot n + i, and
/// theta with dual part 1.
template <int N>
struct AdState {
  std::vector<Dual<Jet<N>>> q, qd;
  Dual<Jet<N>> theta;
  AdState(const State& st, int n) : q(n), qd(n) {
    using J = Jet<N>;
    using D = Dual<J>;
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

/// M from the appendage moments. The inertial velocity of a point, C (v0 + Omega x r + r'),
/// is linear in q', with Jacobian C (A + B x r + R_p): A = d v0/dq', B = d Omega/dq',
/// R_p the Jacobian of the rate coefficients. sum_p m_p G_p^T G_p is then a bilinear form
/// in (A, B, R) with the values of the moments, and sum_p m_p G_p = C (m A - [S1]x B + P1').
template <int N>
struct MassMatrixFromMoments {
  using D = Dual<Jet<N>>;
  int n;
  Eigen::MatrixXd M, Gsum;
  explicit MassMatrixFromMoments(int dof)
      : n(dof), M(Eigen::MatrixXd::Zero(dof, dof)), Gsum(Eigen::MatrixXd::Zero(3, dof)) {}

  void operator()(const AppendageMoments<D>& am) {
    const Eigen::MatrixXd& G = *am.gram;
    const int nb = static_cast<int>(G.rows());
    Eigen::Matrix3Xd A(3, n), B(3, n);
    Eigen::Vector3d S1;
    Eigen::Matrix3d S2, C;
    for (int c = 0; c < 3; ++c) {
      A.row(c) = rateGradient(am.v0[c], n).transpose();
      B.row(c) = rateGradient(am.Omega[c], n).transpose();
      S1[c] = scalarValue(am.S1[c]);
      for (int d = 0; d < 3; ++d) {
        S2(c, d) = scalarValue(am.S2(c, d));
        C(c, d) = scalarValue(am.frame.C(c, d));
      }
    }
    // Per component: the Jacobian of the rate coefficients (nb x n) and the Gram image of
    // the position coefficients' values.
    Eigen::MatrixXd R[3];
    Eigen::VectorXd Gr[3];
    for (int c = 0; c < 3; ++c) {
      R[c].setZero(nb, n);
      for (const BasisTerm<D>& t : am.rate[c]) R[c].row(t.basis) += rateGradient(t.coeff, n);
      Eigen::VectorXd r = Eigen::VectorXd::Zero(nb);
      for (const BasisTerm<D>& t : am.r[c]) r[t.basis] += scalarValue(t.coeff);
      Gr[c] = G * r;
    }
    const double md = scalarValue(am.deployed_mass), m = scalarValue(am.mass);
    Eigen::Matrix3Xd P1(3, n), X(3, n);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      P1.row(c) = md * G.row(model::kBasisOne) * R[c];
      X.row(c) = md * (Gr[c1].transpose() * R[c2] - Gr[c2].transpose() * R[c1]);
      K.noalias() += md * R[c].transpose() * G * R[c];
    }
    Eigen::Matrix3d S1x;
    S1x << 0.0, -S1.z(), S1.y(), S1.z(), 0.0, -S1.x(), -S1.y(), S1.x(), 0.0;
    const Eigen::Matrix3d rot = S2.trace() * Eigen::Matrix3d::Identity() - S2;
    const Eigen::MatrixXd AB = A.transpose() * (P1 - S1x * B);
    const Eigen::MatrixXd BX = B.transpose() * X;
    M.noalias() += m * A.transpose() * A + AB + AB.transpose() + B.transpose() * rot * B + BX +
                   BX.transpose() + K;
    Gsum.noalias() += C * (m * A - S1x * B + P1);
  }
};

/// Lagrange's equations from L and the material part of M (sum over the material of
/// m G^T G and sum m G, G = d w / dq'): adds the central body's J0 terms and the centre-of-
/// mass (Koenig) term to M, scales by nu, and adds the generalized forces.
template <int N>
Equations finishEquations(const model::Spacecraft& sc, const State& st,
                          const SystemSample<Dual<Jet<N>>>& s, const Dual<Jet<N>>& L,
                          Eigen::MatrixXd M, const Eigen::MatrixXd& Gsum) {
  const int n = sc.dof();
  Equations eq;
  eq.lagrangian = L.a.value();
  eq.momentum = L.a.derivatives().segment(n, n);
  eq.f = L.a.derivatives().head(n) - L.b.derivatives().segment(n, n);

  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  eq.M = std::move(M);
  for (int a = 0; a < 3; ++a) {
    const Eigen::VectorXd g = rateGradient(s.omega[a], n);
    eq.M.noalias() += J0[a] * g * g.transpose();
  }
  eq.M.noalias() -= (1.0 / sc.totalMass_kg()) * Gsum.transpose() * Gsum;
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

/// The AD route with Jet<N>: gradient over (q, q') of L, with a dual direction
/// (q', 0, theta = 1) on top; the energies from the appendage moments (assembled.hpp).
template <int N>
Equations computeEquations(const model::Spacecraft& sc, const State& st, model::Regime regime) {
  using D = Dual<Jet<N>>;
  const int n = sc.dof();
  const AdState<N> ad(st, n);
  EnergySums<D> sums;
  MassMatrixFromMoments<N> mass(n);
  const SystemSample<D> s = assembleSystem(sc, ad.q, ad.qd, ad.theta, regime, sums, mass);
  const D L = lagrangian(sc, s, sums, ad.theta);
  return finishEquations<N>(sc, st, s, L, std::move(mass.M), mass.Gsum);
}

/// The same equations point by point (kinematics.hpp), the reference route.
template <int N>
Equations computeEquationsPointwise(const model::Spacecraft& sc, const State& st,
                                    model::Regime regime) {
  using D = Dual<Jet<N>>;
  const int n = sc.dof();
  const AdState<N> ad(st, n);
  EquationsVisitor<N> visit(n);
  const SystemSample<D> s = sampleSystem(sc, ad.q, ad.qd, ad.theta, regime, visit);
  const D L = lagrangian(sc, s, visit.sums, ad.theta);
  return finishEquations<N>(sc, st, s, L, std::move(visit.M), visit.Gsum);
}

}  // namespace

namespace {

/// Checks the state and picks the derivative size N >= 2 dof of the AD route.
template <template <int> class Route>
Equations dispatch(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  const int n = sc.dof();
  if (s.q.size() != n || s.qd.size() != n)
    throw EvaluationError("state has " + std::to_string(s.q.size()) +
                          " coordinates, the spacecraft " + std::to_string(n));
  checkRegular(s.q[1], s.q.data(), s.qd.data(), n);
  const int need = 2 * n;
  if (need <= 8) return Route<8>::run(sc, s, regime);
  if (need <= 16) return Route<16>::run(sc, s, regime);
  if (need <= 32) return Route<32>::run(sc, s, regime);
  if (need <= 64) return Route<64>::run(sc, s, regime);
  if (need <= 96) return Route<96>::run(sc, s, regime);
  throw InputError("the spacecraft has " + std::to_string(n) +
                   " degrees of freedom; at most 48 are supported");
}

template <int N>
struct Assembled {
  static Equations run(const model::Spacecraft& sc, const State& s, model::Regime r) {
    return computeEquations<N>(sc, s, r);
  }
};
template <int N>
struct Pointwise {
  static Equations run(const model::Spacecraft& sc, const State& s, model::Regime r) {
    return computeEquationsPointwise<N>(sc, s, r);
  }
};

}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  return dispatch<Assembled>(sc, s, regime);
}

Equations equationsOfMotionPointwise(const model::Spacecraft& sc, const State& s,
                                     model::Regime regime) {
  return dispatch<Pointwise>(sc, s, regime);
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
