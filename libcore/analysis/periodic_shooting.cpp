#include "analysis/periodic_shooting.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"

namespace dsdsa::analysis::detail {

namespace {

namespace odeint = boost::numeric::odeint;
using Buffer = std::vector<double>;

/// x' = F(theta, x) = [q'; M^-1 f], with (`variational`) the variational equations
/// Phi' = J Phi, packed as [x (2n) | Phi column-major (2n x 2n)]. Counts the evaluations of
/// q'' into *rhs.
class FirstOrder {
 public:
  FirstOrder(const model::Spacecraft& sc, double step, bool variational, long* rhs)
      : sc_(sc), n_(sc.dof()), step_(step), variational_(variational), rhs_(rhs) {}

  Eigen::VectorXd accel(double theta, const Eigen::VectorXd& x) const {
    model::State s;
    s.theta = theta;
    s.q = x.head(n_);
    s.qd = x.tail(n_);
    ++*rhs_;
    return dynamics::accelerations(sc_, s);
  }

  void operator()(const Buffer& y, Buffer& dy, double theta) const {
    const int m = 2 * n_;
    const Eigen::Map<const Eigen::VectorXd> x(y.data(), m);
    Eigen::Map<Eigen::VectorXd> dx(dy.data(), m);
    dx.head(n_) = x.tail(n_);
    dx.tail(n_) = accel(theta, x);
    if (!variational_) return;
    const Eigen::Map<const Eigen::MatrixXd> Phi(y.data() + m, m, m);
    Eigen::Map<Eigen::MatrixXd> dPhi(dy.data() + m, m, m);
    // d q''/d x by central differences (second order).
    Eigen::MatrixXd A(n_, m);
    Eigen::VectorXd xp = x;
    for (int j = 0; j < m; ++j) {
      const double h = step_ * std::max(1.0, std::abs(x[j]));
      xp[j] = x[j] + h;
      const Eigen::VectorXd ap = accel(theta, xp);
      xp[j] = x[j] - h;
      const Eigen::VectorXd am = accel(theta, xp);
      xp[j] = x[j];
      A.col(j) = (ap - am) / (2.0 * h);
    }
    dPhi.topRows(n_) = Phi.bottomRows(n_);
    dPhi.bottomRows(n_) = A * Phi;
  }

 private:
  const model::Spacecraft& sc_;
  int n_;
  double step_;
  bool variational_;
  long* rhs_;
};

struct Runaway {};

}  // namespace

OneOrbitMap flow(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a, double b,
                 const PeriodicOptions& opt, bool variational, PeriodicWork& work) {
  const int m = 2 * sc.dof();
  if (variational && opt.interpolate_jacobian) {
    OneOrbitMap r = flowInterpolated(sc, x0, a, b, opt, work);
    if (!r.ok || r.monodromy.size() > 0) {
      ++work.variational_arcs;
      return r;
    }
  }
  Buffer y(static_cast<size_t>(variational ? m + m * m : m), 0.0);
  std::copy(x0.data(), x0.data() + m, y.begin());
  if (variational)
    for (int i = 0; i < m; ++i) y[static_cast<size_t>(m + i * m + i)] = 1.0;
  ++(variational ? work.variational_arcs : work.state_arcs);
  const FirstOrder sys(sc, opt.jacobian_step, variational, &work.rhs);
  auto stepper =
      odeint::make_controlled<odeint::runge_kutta_fehlberg78<Buffer>>(opt.atol, opt.rtol);
  long steps = 0;
  auto watch = [&](const Buffer& u, double) {
    if (++steps > opt.max_steps) throw Runaway{};
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(u[static_cast<size_t>(i)]) <= opt.max_angle_rad)) throw Runaway{};
  };
  OneOrbitMap out;
  try {
    odeint::integrate_adaptive(stepper, sys, y, a, b, 0.05, watch);
  } catch (const Runaway&) {
    work.steps += steps;
    return out;
  } catch (const EvaluationError&) {
    work.steps += steps;
    return out;
  }
  work.steps += steps;
  out.ok = true;
  out.x_end = Eigen::Map<const Eigen::VectorXd>(y.data(), m);
  if (variational) out.monodromy = Eigen::Map<const Eigen::MatrixXd>(y.data() + m, m, m);
  return out;
}

Eigen::MatrixXd ArcJacobians::monodromy() const {
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(arcs.front().rows(), arcs.front().cols());
  for (const Eigen::MatrixXd& J : arcs) P = J * P;
  return P;
}

namespace {

/// The residual R_k = x_k(theta_{k+1}) - X_{k+1} of every arc (and, when `variational`,
/// the arcs' Jacobians into jac); false when an arc failed.
bool residual(const model::Spacecraft& sc, const std::vector<Eigen::VectorXd>& X, double theta0,
              const PeriodicOptions& opt, bool variational, ArcJacobians& jac, PeriodicWork& work,
              Eigen::VectorXd& R) {
  const int N = static_cast<int>(X.size()), m = static_cast<int>(X[0].size());
  R.resize(N * m);
  if (variational) jac.arcs.assign(static_cast<size_t>(N), Eigen::MatrixXd());
  ++work.newton_iterations;
  for (int k = 0; k < N; ++k) {
    const double a = theta0 + 2.0 * M_PI * k / N, b = theta0 + 2.0 * M_PI * (k + 1) / N;
    OneOrbitMap arc = flow(sc, X[static_cast<size_t>(k)], a, b, opt, variational, work);
    if (!arc.ok) {
      if (variational) jac.arcs.clear();
      return false;
    }
    R.segment(k * m, m) = arc.x_end - X[static_cast<size_t>((k + 1) % N)];
    if (variational) jac.arcs[static_cast<size_t>(k)] = std::move(arc.monodromy);
  }
  return std::isfinite(R.cwiseAbs().maxCoeff());
}

/// The Newton (or chord) correction of X from R with the arcs' Jacobians: minimum norm (a
/// multiplier at 1 leaves a direction undetermined), limited to opt.max_newton_step so a
/// poor prediction cannot throw the iterate far off.
void correct(const ArcJacobians& jac, const Eigen::VectorXd& R, const PeriodicOptions& opt,
             std::vector<Eigen::VectorXd>& X) {
  const int N = static_cast<int>(X.size()), m = static_cast<int>(X[0].size());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N * m, N * m);
  for (int k = 0; k < N; ++k) {
    J.block(k * m, k * m, m, m) += jac.arcs[static_cast<size_t>(k)];
    J.block(k * m, ((k + 1) % N) * m, m, m) -= Eigen::MatrixXd::Identity(m, m);
  }
  Eigen::VectorXd dX = -J.completeOrthogonalDecomposition().solve(R);
  const double big = dX.cwiseAbs().maxCoeff();
  if (big > opt.max_newton_step) dX *= opt.max_newton_step / big;
  for (int k = 0; k < N; ++k) X[static_cast<size_t>(k)] += dX.segment(k * m, m);
}

}  // namespace

double shoot(const model::Spacecraft& sc, std::vector<Eigen::VectorXd>& X, double theta0,
             const PeriodicOptions& opt, bool need_monodromy, ArcJacobians& jac,
             PeriodicWork& work) {
  const bool chord = opt.reuse_jacobian;
  jac.at_solution = false;
  bool fresh = !chord || jac.arcs.size() != X.size();  // this pass with the variational eqs.
  int updates = 0;  // variational passes (full Newton iterations)
  double previous = INFINITY;
  std::vector<Eigen::VectorXd> X_last = X;  // the last iterate with a finite closure
  // X_last -> X was a Newton step with a Jacobian fresh at X_last: when it fails or makes the
  // closure worse, going back would only repeat it (it looped to the pass limit, 33 passes at
  // one e on Test Config 1), so shoot() gives up and the caller halves its step in e.
  bool newton_step = false;
  Eigen::VectorXd R;
  for (int pass = 0; pass <= 3 * opt.newton_iterations; ++pass) {
    if (!residual(sc, X, theta0, opt, fresh, jac, work, R)) {
      if (fresh || !chord || newton_step) return INFINITY;
      X = X_last;  // the chord step failed: back, and a fresh Jacobian there
      fresh = true;
      continue;
    }
    const double closure = R.cwiseAbs().maxCoeff();
    if (!fresh && closure > previous && closure >= opt.closure_tol) {
      if (newton_step) return previous;  // outside Newton's basin
      X = X_last;  // a chord step made it worse: back, and a fresh Jacobian there
      fresh = true;
      continue;
    }
    updates += fresh;
    if (closure < opt.closure_tol && (fresh || !need_monodromy)) {
      jac.at_solution = fresh;
      return closure;
    }
    if (fresh && updates > opt.newton_iterations) return closure;
    newton_step = fresh;
    // The next pass: fresh when the chord converges slowly, and for the monodromy at the
    // solution once the closure is reached.
    fresh = !chord || closure < opt.closure_tol || (!fresh && closure > opt.chord_rate * previous);
    previous = closure;
    X_last = X;
    correct(jac, R, opt, X);
  }
  return previous;
}

}  // namespace dsdsa::analysis::detail
