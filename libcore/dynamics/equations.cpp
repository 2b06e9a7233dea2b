#include "dynamics/equations.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "dynamics/assembled.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/equations_ad.hpp"
#include "dynamics/mass_matrix.hpp"
#include "dynamics/tape.hpp"
#include "dynamics/tape_lagrangian.hpp"
#include "dynamics/tape_ops.hpp"
#include "number_text.hpp"

namespace dsdsa::dynamics {
namespace {

/// What one thread's right-hand sides reuse from call to call.
struct Workspace {
  Tape tape;
  std::vector<TapeScalar> q, qd;
  MassMatrixFromMoments mass;
  AppendageMoments<TapeScalar> moments;
  Equations eq;
};

Workspace& workspace() {
  thread_local Workspace ws;
  return ws;
}

/// The equations by forward-over-reverse AD (tape.hpp): L from the appendage moments
/// (assembled.hpp) with q = (q, dual part q') and q' = (q', dual part q'' = 0) recorded as
/// inputs, theta a constant with dual part 1; one reverse sweep gives dL/dq, the momenta
/// dL/dq' and their derivatives d/dtheta (dL/dq') along (q', 0, 1), so that
/// f = dL/dq - d/dtheta (dL/dq') (Lagrange's equations, docs/model.md section 3). M comes
/// from the moments in double precision (mass_matrix.hpp). The result lives in this
/// thread's workspace until the next call (accelerations overwrites its M with the factor).
Equations& computeEquations(const model::Spacecraft& sc, const State& st, model::Regime regime) {
  using D1 = Dual<double>;
  Workspace& ws = workspace();
  detail::checkState(sc, st);
  const int n = sc.dof();
  ws.tape.clear();
  ws.q.resize(static_cast<size_t>(n));
  ws.qd.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    ws.q[i] = TapeScalar(D1(st.q[i], st.qd[i]), ws.tape.input(), &ws.tape);
  for (int i = 0; i < n; ++i) ws.qd[i] = TapeScalar(D1(st.qd[i], 0.0), ws.tape.input(), &ws.tape);
  const TapeScalar theta(D1(st.theta, 1.0));
  EnergySums<TapeScalar> sums;
  ws.mass.reset(sc, st.q);
  const SystemSample<TapeScalar> s =
      assembleSystem(sc, ws.q, ws.qd, theta, regime, sums, ws.mass, ws.moments);
  const TapeScalar L = lagrangian(sc, ws.q, s, sums, theta);
  ws.tape.reverse(L.i);
  Equations& eq = ws.eq;
  eq.lagrangian = scalarValue(L);
  eq.momentum.resize(n);
  eq.f.resize(n);
  for (int i = 0; i < n; ++i) {
    const D1& dL_dq = ws.tape.adjoint(ws.q[i].i);  // inputs q: nodes 0 .. n-1, q': n .. 2n-1
    const D1& dL_dqd = ws.tape.adjoint(ws.qd[i].i);
    eq.momentum[i] = dL_dqd.a;
    eq.f[i] = dL_dq.a - dL_dqd.b;
  }
  // Swapped, not copied; both keep the size, so that the next call allocates nothing.
  eq.M.resize(n, n);
  eq.M.swap(ws.mass.M);
  detail::addBodyInertia(sc, ws.mass.body_rate_jac, eq.M);
  detail::finishMassMatrix(sc, st, scalarValue(s.nu), ws.mass.Gsum, eq);
  return eq;
}

/// The state in words for an error message: theta [deg] and each coordinate and rate.
std::string describeState(const model::Spacecraft& sc, const State& s) {
  std::string text = "theta = " + numberText(s.theta * 180.0 / M_PI) + " deg;";
  const model::CoordinateLayout& lay = sc.layout();
  for (int i = 0; i < sc.dof(); ++i)
    text += " " + lay.columnName(i) + " = " + numberText(lay.toColumnUnit(i, s.q[i])) + " (rate " +
            numberText(lay.toColumnUnit(i, s.qd[i])) + " per rad)";
  return text;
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

/// Up to this size the loops below beat Eigen's LLT and triangular solves (callgrind, Shuttle,
/// 7 DOF: about 1.4k instructions against 2.3k; at 47 DOF they cost 36k more than Eigen's
/// blocked, vectorised version).
constexpr int kSmallSystem = 16;

/// qdd = M^-1 qdd by the Cholesky factorisation M = L L^T in place (left-looking, as Eigen's
/// unblocked LLT, without its dynamic-size block expressions: the right-hand side's systems
/// are small), checked as factorize(): EvaluationError naming the state when M is not
/// positive definite. Only the lower triangle of M is read; M holds L afterwards.
void solveInPlace(const model::Spacecraft& sc, const State& s, Eigen::MatrixXd& M,
                  Eigen::VectorXd& qdd) {
  const int n = static_cast<int>(M.rows());
  if (n > kSmallSystem) {  // Eigen's blocked, vectorised factorisation and solves
    if (Eigen::internal::llt_inplace<double, Eigen::Lower>::blocked(M) != -1)
      throw EvaluationError("mass matrix not positive definite (Cholesky failed) at " +
                            describeState(sc, s));
    M.triangularView<Eigen::Lower>().solveInPlace(qdd);
    M.adjoint().triangularView<Eigen::Upper>().solveInPlace(qdd);
    return;
  }
  double* L = M.data();  // column-major: L(i, j) = L[i + n j]
  for (int k = 0; k < n; ++k) {
    double d = L[k + n * k];
    for (int j = 0; j < k; ++j) d -= L[k + n * j] * L[k + n * j];
    if (!(d > 0.0))
      throw EvaluationError("mass matrix not positive definite (Cholesky failed) at " +
                            describeState(sc, s));
    const double lkk = std::sqrt(d);
    L[k + n * k] = lkk;
    for (int i = k + 1; i < n; ++i) {
      double x = L[i + n * k];
      for (int j = 0; j < k; ++j) x -= L[i + n * j] * L[k + n * j];
      L[i + n * k] = x / lkk;
    }
  }
  double* y = qdd.data();
  for (int i = 0; i < n; ++i) {  // L y = f
    double x = y[i];
    for (int j = 0; j < i; ++j) x -= L[i + n * j] * y[j];
    y[i] = x / L[i + n * i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T qdd = y
    double x = y[i];
    for (int j = i + 1; j < n; ++j) x -= L[j + n * i] * y[j];
    y[i] = x / L[i + n * i];
  }
}

}  // namespace

Equations equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime) {
  return computeEquations(sc, s, regime);
}

void equationsOfMotion(const model::Spacecraft& sc, const State& s, model::Regime regime,
                       Equations& out) {
  const Equations& eq = computeEquations(sc, s, regime);
  out.M = eq.M;
  out.f = eq.f;
  out.momentum = eq.momentum;
  out.lagrangian = eq.lagrangian;
  out.control_torque_nm = eq.control_torque_nm;
}

void accelerations(const model::Spacecraft& sc, const State& s, model::Regime regime,
                   Eigen::VectorXd& qdd) {
  Equations& eq = computeEquations(sc, s, regime);
  qdd = eq.f;
  solveInPlace(sc, s, eq.M, qdd);  // eq.M is overwritten: nothing reads it after this call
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
