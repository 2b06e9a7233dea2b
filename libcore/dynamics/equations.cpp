#include "dynamics/equations.hpp"

#include <sstream>
#include <string>

#include "dynamics/assembled.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/equations_ad.hpp"
#include "dynamics/mass_matrix.hpp"

namespace dsdsa::dynamics {
namespace {

using detail::AdState;
using detail::finishEquations;

/// What one thread's right-hand sides reuse from call to call.
template <int N>
struct Workspace {
  AdState<N> ad;
  MassMatrixFromMoments mass;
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
  ws.mass.reset(sc, st.q);
  const SystemSample<D> s =
      assembleSystem(sc, ws.ad.q, ws.ad.qd, ws.ad.theta, regime, sums, ws.mass, ws.moments);
  const D L = lagrangian(sc, ws.ad.q, s, sums, ws.ad.theta);
  // Swapped, not copied; both keep the size, so that the next call allocates nothing.
  ws.eq.M.resize(n, n);
  ws.eq.M.swap(ws.mass.M);
  finishEquations<N>(sc, st, s, L, ws.mass.body_rate_jac, ws.mass.Gsum, ws.eq);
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
