#include "dynamics/equations.hpp"

#include <string>

#include "dynamics/assembled.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/equations_ad.hpp"

namespace dsdsa::dynamics {
namespace {

using detail::AdState;
using detail::finishEquations;
using detail::rateGradient;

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

template <int N>
struct Assembled {
  static Equations run(const model::Spacecraft& sc, const State& s, model::Regime r) {
    return computeEquations<N>(sc, s, r);
  }
};
}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  return detail::dispatch<Assembled>(sc, s, regime);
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
