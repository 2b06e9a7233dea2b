#include "dynamics/equations.hpp"

#include <sstream>
#include <string>

#include "dynamics/assembled.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/equations_ad.hpp"

namespace dsdsa::dynamics {
namespace {

using detail::AdState;
using detail::finishEquations;

/// M from the appendage moments. The inertial velocity of a point, C (v0 + Omega x r + r'),
/// is linear in q', with Jacobian C (A + B x r + R_p): A = d v0/dq', B = d Omega/dq',
/// R_p the Jacobian of the rate coefficients. sum_p m_p G_p^T G_p is then a bilinear form
/// in (A, B, R) with the values of the moments, and sum_p m_p G_p = C (m A - [S1]x B + P1').
/// Every intermediate is a member, sized once: no allocation at a repeated size. Each
/// product is evaluated as Eigen evaluated it inside the expressions it came from, and the
/// sums in the same order, so that M is the same to the last bit.
template <int N>
struct MassMatrixFromMoments {
  using D = Dual<Jet<N>>;
  int n = 0;
  Eigen::MatrixXd M, Gsum;
  Eigen::Matrix3Xd A, B, P1, X, S1xB, W;
  Eigen::MatrixXd R[3], K, AB, BX, AtA, BtRot, BtRotB, RtG;
  Eigen::VectorXd r, Gr[3];
  Eigen::RowVectorXd row1, row2;

  /// Zero sums for a spacecraft of `dof` coordinates.
  void reset(int dof) {
    n = dof;
    M.setZero(dof, dof);
    Gsum.setZero(3, dof);
  }

  void operator()(const AppendageMoments<D>& am) {
    const Eigen::MatrixXd& G = *am.gram;
    const int nb = static_cast<int>(G.rows());
    A.resize(3, n);
    B.resize(3, n);
    Eigen::Vector3d S1;
    Eigen::Matrix3d S2, C;
    for (int c = 0; c < 3; ++c) {
      A.row(c) = am.v0[c].a.derivatives().segment(n, n).transpose();
      B.row(c) = am.Omega[c].a.derivatives().segment(n, n).transpose();
      S1[c] = scalarValue(am.S1[c]);
      for (int d = 0; d < 3; ++d) {
        S2(c, d) = scalarValue(am.S2(c, d));
        C(c, d) = scalarValue(am.frame.C(c, d));
      }
    }
    // Per component: the Jacobian of the rate coefficients (nb x n) and the Gram image of
    // the position coefficients' values.
    for (int c = 0; c < 3; ++c) {
      R[c].setZero(nb, n);
      for (const BasisTerm<D>& t : am.rate[c])
        R[c].row(t.basis) += t.coeff.a.derivatives().segment(n, n).transpose();
      r.setZero(nb);
      for (const BasisTerm<D>& t : am.r[c]) r[t.basis] += scalarValue(t.coeff);
      Gr[c].noalias() = G * r;
    }
    const double md = scalarValue(am.deployed_mass), m = scalarValue(am.mass);
    P1.resize(3, n);
    X.resize(3, n);
    K.setZero(n, n);
    for (int c = 0; c < 3; ++c) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
      row1.noalias() = md * G.row(model::kBasisOne) * R[c];
      P1.row(c) = row1;
      row1.noalias() = Gr[c1].transpose() * R[c2];
      row2.noalias() = Gr[c2].transpose() * R[c1];
      X.row(c) = md * (row1 - row2);
      RtG.noalias() = md * R[c].transpose() * G;
      K.noalias() += RtG * R[c];
    }
    Eigen::Matrix3d S1x;
    S1x << 0.0, -S1.z(), S1.y(), S1.z(), 0.0, -S1.x(), -S1.y(), S1.x(), 0.0;
    const Eigen::Matrix3d rot = S2.trace() * Eigen::Matrix3d::Identity() - S2;
    S1xB.noalias() = S1x * B;
    W = P1 - S1xB;
    AB.noalias() = A.transpose() * W;
    BX.noalias() = B.transpose() * X;
    AtA.noalias() = m * A.transpose() * A;
    BtRot.noalias() = B.transpose() * rot;
    BtRotB.noalias() = BtRot * B;
    M.noalias() += AtA + AB + AB.transpose() + BtRotB + BX + BX.transpose() + K;
    addSectionRotationMass(am.section, B, M);  // the sections' rotary inertia
    W = m * A - S1xB + P1;
    Gsum.noalias() += C * W;
  }
};

/// What one thread's right-hand sides reuse from call to call.
template <int N>
struct Workspace {
  AdState<N> ad;
  MassMatrixFromMoments<N> mass;
  AppendageMoments<Dual<Jet<N>>> moments;
  Equations eq;
};

template <int N>
Workspace<N>& workspace() {
  thread_local Workspace<N> ws;
  return ws;
}

/// The AD route with Jet<N>: gradient over (q, q') of L, with a dual direction
/// (q', 0, theta = 1) on top; the energies from the appendage moments (assembled.hpp).
/// The result lives in this thread's workspace until the next call.
template <int N>
const Equations& computeEquations(const model::Spacecraft& sc, const State& st,
                                  model::Regime regime) {
  using D = Dual<Jet<N>>;
  Workspace<N>& ws = workspace<N>();
  const int n = sc.dof();
  ws.ad.set(st, n);
  EnergySums<D> sums;
  ws.mass.reset(n);
  const SystemSample<D> s =
      assembleSystem(sc, ws.ad.q, ws.ad.qd, ws.ad.theta, regime, sums, ws.mass, ws.moments);
  const D L = lagrangian(sc, ws.ad.q, s, sums, ws.ad.theta);
  // Swapped, not copied; both keep the size, so that the next call allocates nothing.
  ws.eq.M.resize(n, n);
  ws.eq.M.swap(ws.mass.M);
  finishEquations<N>(sc, st, s, L, ws.mass.Gsum, ws.eq);
  return ws.eq;
}

template <int N>
struct Assembled {
  static const Equations& run(const model::Spacecraft& sc, const State& s, model::Regime r) {
    return computeEquations<N>(sc, s, r);
  }
};

/// The state in words for an error message: theta [deg] and each coordinate and rate.
std::string describeState(const model::Spacecraft& sc, const State& s) {
  std::ostringstream os;
  os.precision(10);
  os << "theta = " << s.theta * 180.0 / M_PI << " deg;";
  const model::CoordinateLayout& lay = sc.layout();
  for (int i = 0; i < sc.dof(); ++i)
    os << " " << lay.columnName(i) << " = " << lay.toColumnUnit(i, s.q[i]) << " (rate "
       << lay.toColumnUnit(i, s.qd[i]) << " per rad)";
  return os.str();
}

/// Cholesky factorisation of M, checked: EvaluationError naming the state when M is not
/// positive definite.
const Eigen::LLT<Eigen::MatrixXd>& factorize(const model::Spacecraft& sc, const State& s,
                                             const Eigen::MatrixXd& M) {
  thread_local Eigen::LLT<Eigen::MatrixXd> llt;
  llt.compute(M);
  if (llt.info() != Eigen::Success)
    throw EvaluationError("mass matrix not positive definite (Cholesky failed) at " +
                          describeState(sc, s));
  return llt;
}

}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  return detail::dispatch<Assembled, 96, true>(sc, s, regime);
}

void equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime,
                       Equations& out) {
  const Equations& eq = detail::dispatch<Assembled, 96, true>(sc, s, regime);
  out.M = eq.M;
  out.f = eq.f;
  out.momentum = eq.momentum;
  out.lagrangian = eq.lagrangian;
  out.control_torque_nm = eq.control_torque_nm;
}

void accelerations(const model::Spacecraft& sc, const State& s, model::Regime regime,
                   Eigen::VectorXd& qdd) {
  const Equations& eq = detail::dispatch<Assembled, 96, true>(sc, s, regime);
  qdd = eq.f;
  factorize(sc, s, eq.M).solveInPlace(qdd);
  if (!qdd.allFinite())
    throw EvaluationError("non-finite acceleration (mass matrix singular?) at " +
                          describeState(sc, s));
}

Eigen::VectorXd accelerations(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  Eigen::VectorXd qdd;
  accelerations(sc, s, regime, qdd);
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
  return factorize(sc, at_break, eq_after.M).solve(p_before - eq_after.momentum);
}

double runTime_s(const model::Spacecraft& sc, double theta) { return runTime(sc, theta); }

}  // namespace dsdsa::dynamics
