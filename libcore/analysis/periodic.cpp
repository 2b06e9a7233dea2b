#include "analysis/periodic.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "analysis/equivalent_potential.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/equations.hpp"
#include "model/bryant.hpp"

namespace dsdsa::analysis {

std::string name(FloquetVerdict v) { return v == FloquetVerdict::Stable ? "stable" : "unstable"; }

FloquetReport floquetReport(const Eigen::MatrixXd& monodromy, double multiplier_tol) {
  FloquetReport r;
  r.monodromy = monodromy;
  const Eigen::VectorXcd mu = Eigen::EigenSolver<Eigen::MatrixXd>(monodromy, false).eigenvalues();
  std::vector<std::complex<double>> v(mu.data(), mu.data() + mu.size());
  std::stable_sort(v.begin(), v.end(),
                   [](const std::complex<double>& a, const std::complex<double>& b) {
                     return std::abs(a) > std::abs(b);
                   });
  r.multipliers = Eigen::Map<Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
  r.max_abs_multiplier = v.empty() ? 0.0 : std::abs(v.front());
  r.multiplier_product = monodromy.determinant();
  r.verdict = r.max_abs_multiplier <= 1.0 + multiplier_tol ? FloquetVerdict::Stable
                                                           : FloquetVerdict::Unstable;
  return r;
}

namespace {

namespace odeint = boost::numeric::odeint;
using Buffer = std::vector<double>;

/// x' = F(theta, x) = [q'; M^-1 f] with the variational equations Phi' = J Phi, packed as
/// [x (2n) | Phi column-major (2n x 2n)].
class Variational {
 public:
  Variational(const model::Spacecraft& sc, double step) : sc_(sc), n_(sc.dof()), step_(step) {}

  Eigen::VectorXd accel(double theta, const Eigen::VectorXd& x) const {
    model::State s;
    s.theta = theta;
    s.q = x.head(n_);
    s.qd = x.tail(n_);
    return dynamics::accelerations(sc_, s);
  }

  void operator()(const Buffer& y, Buffer& dy, double theta) const {
    const int m = 2 * n_;
    const Eigen::Map<const Eigen::VectorXd> x(y.data(), m);
    const Eigen::Map<const Eigen::MatrixXd> Phi(y.data() + m, m, m);
    Eigen::Map<Eigen::VectorXd> dx(dy.data(), m);
    Eigen::Map<Eigen::MatrixXd> dPhi(dy.data() + m, m, m);
    dx.head(n_) = x.tail(n_);
    dx.tail(n_) = accel(theta, x);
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
};

struct Runaway {};

/// Over [a, b] from x0: x(b) and dx(b)/dx0; ok false when the integration failed (the
/// mass matrix singular, a libration angle beyond opt.max_angle_rad, or opt.max_steps).
OneOrbitMap flow(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double a, double b,
                 const PeriodicOptions& opt) {
  const int m = 2 * sc.dof();
  Buffer y(static_cast<size_t>(m + m * m), 0.0);
  std::copy(x0.data(), x0.data() + m, y.begin());
  for (int i = 0; i < m; ++i) y[static_cast<size_t>(m + i * m + i)] = 1.0;
  const Variational sys(sc, opt.jacobian_step);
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
    return out;
  } catch (const EvaluationError&) {
    return out;
  }
  out.ok = true;
  out.x_end = Eigen::Map<const Eigen::VectorXd>(y.data(), m);
  out.monodromy = Eigen::Map<const Eigen::MatrixXd>(y.data() + m, m, m);
  return out;
}

/// Multiple shooting (opt.segments arcs of the orbit) with Newton on the matching
/// conditions x_k(theta_{k+1}) = X_{k+1}, X_N = X_0, from X (updated in place). Returns
/// the closure reached (max mismatch); the monodromy (the product of the arcs' Jacobians)
/// at the returned X.
double shoot(const model::Spacecraft& sc, std::vector<Eigen::VectorXd>& X, double theta0,
             const PeriodicOptions& opt, Eigen::MatrixXd& monodromy) {
  const int N = static_cast<int>(X.size()), m = static_cast<int>(X[0].size());
  double closure = INFINITY;
  std::vector<OneOrbitMap> arcs(static_cast<size_t>(N));
  for (int it = 0; it <= opt.newton_iterations; ++it) {
    Eigen::VectorXd R(N * m);
    for (int k = 0; k < N; ++k) {
      const double a = theta0 + 2.0 * M_PI * k / N, b = theta0 + 2.0 * M_PI * (k + 1) / N;
      arcs[k] = flow(sc, X[k], a, b, opt);
      if (!arcs[k].ok) return INFINITY;
      R.segment(k * m, m) = arcs[k].x_end - X[(k + 1) % N];
    }
    closure = R.cwiseAbs().maxCoeff();
    if (!std::isfinite(closure)) return INFINITY;
    if (closure < opt.closure_tol) break;
    if (it == opt.newton_iterations) return closure;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N * m, N * m);
    for (int k = 0; k < N; ++k) {
      J.block(k * m, k * m, m, m) += arcs[k].monodromy;
      J.block(k * m, ((k + 1) % N) * m, m, m) -= Eigen::MatrixXd::Identity(m, m);
    }
    // Minimum-norm step (a multiplier at 1 leaves a direction undetermined), limited to
    // opt.max_newton_step so a poor prediction cannot throw the iterate far off.
    Eigen::VectorXd dX = -J.completeOrthogonalDecomposition().solve(R);
    const double big = dX.cwiseAbs().maxCoeff();
    if (big > opt.max_newton_step) dX *= opt.max_newton_step / big;
    for (int k = 0; k < N; ++k) X[k] += dX.segment(k * m, m);
  }
  monodromy = Eigen::MatrixXd::Identity(m, m);
  for (int k = 0; k < N; ++k) monodromy = arcs[k].monodromy * monodromy;
  return closure;
}

/// The chart centred on the equilibrium's orientation A = A_s A_B(q): the signed permutation
/// of the axes nearest to A when A is one (within 1e-9; the angles then its tiny remainder),
/// else A itself (angles zero). The libration angles of the periodic solution start near
/// zero, away from PeriodicOptions::max_angle_rad (an equilibrium at pitch 180 deg in the
/// file's chart would otherwise stop every arc at once).
void centreChart(const Equilibrium& e, Eigen::Matrix3d& chart, Eigen::VectorXd& q) {
  q = e.q;
  const Eigen::Matrix3d A = e.chart * model::bryantMatrix(e.q[0], e.q[1], e.q[2]);
  const Eigen::Matrix3d P = A.array().round().matrix();
  if ((A - P).cwiseAbs().maxCoeff() < 1e-9 && (P * P.transpose()).isIdentity(0.0)) {
    chart = P;
    q.head(3) = model::bryantAngles(P.transpose() * A);
  } else {
    chart = A;
    q.head(3).setZero();
  }
}

}  // namespace

OneOrbitMap oneOrbitMap(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double theta0,
                        const PeriodicOptions& opt) {
  const int m = 2 * sc.dof();
  if (x0.size() != m)
    throw InputError("periodic: state has " + std::to_string(x0.size()) + " entries, need " +
                     std::to_string(m));
  return flow(sc, x0, theta0, theta0 + 2.0 * M_PI, opt);
}

model::SpacecraftDescription circularDescription(const model::SpacecraftDescription& d) {
  model::SpacecraftDescription c = d;
  c.orbit.eccentricity = 0.0;
  return c;
}

std::vector<PeriodicSolution> continuePeriodicSolutions(const model::SpacecraftDescription& d,
                                                        const Equilibrium& origin,
                                                        const std::vector<double>& eccentricities,
                                                        const PeriodicOptions& opt) {
  requireEquilibriumProblem(model::Spacecraft(circularDescription(d)));  // nothing prescribed
  for (size_t i = 0; i < eccentricities.size(); ++i)
    if (!(eccentricities[i] >= 0.0 && eccentricities[i] < 1.0) ||
        (i > 0 && eccentricities[i] < eccentricities[i - 1]))
      throw InputError("periodic: eccentricities must be ascending in [0, 1)");
  if (opt.segments < 1) throw InputError("periodic: segments must be at least 1");
  PeriodicSolution p;
  p.origin = origin;
  p.theta0 = d.orbit.initial_true_anomaly_rad;
  const int n = static_cast<int>(origin.q.size());
  Eigen::VectorXd x_eq = Eigen::VectorXd::Zero(2 * n), q_eq;
  centreChart(origin, p.chart, q_eq);
  x_eq.head(n) = q_eq;
  // The arcs' initial states X_k at theta0 + 2 pi k / N, now and at the previous e.
  std::vector<Eigen::VectorXd> X(static_cast<size_t>(opt.segments), x_eq), X_prev = X;
  double e = 0.0, e_prev = 0.0, step = opt.e_step;
  int halvings = 0;
  Eigen::MatrixXd monodromy;
  auto solveAt = [&](double ecc, std::vector<Eigen::VectorXd>& Xs) {
    model::SpacecraftDescription de = withChart(d, p.chart);
    de.orbit.eccentricity = ecc;
    return shoot(model::Spacecraft(de), Xs, p.theta0, opt, monodromy);
  };
  auto record = [&](bool converged) {
    p.eccentricity = e;
    p.converged = converged;
    p.q0 = X[0].head(n);
    p.qd0 = X[0].tail(n);
    p.floquet = floquetReport(monodromy, opt.multiplier_tol);
    return p;
  };
  std::vector<PeriodicSolution> out;
  // e = 0 first: the equilibrium is the periodic solution (polished, and its monodromy).
  p.closure = solveAt(0.0, X);
  bool alive = p.closure < opt.closure_tol;
  for (double target : eccentricities) {
    while (alive && e < target) {
      const double e_next = std::min(target, e + step);
      // Secant predictor along the branch (X linear in e between the last two solutions).
      std::vector<Eigen::VectorXd> Xs = X;
      if (e > e_prev)
        for (size_t k = 0; k < X.size(); ++k)
          Xs[k] = X[k] + (X[k] - X_prev[k]) * ((e_next - e) / (e - e_prev));
      const std::vector<Eigen::VectorXd> predicted = Xs;
      const Eigen::MatrixXd kept = monodromy;
      const double c = solveAt(e_next, Xs);
      // A correction far beyond the predictor's error (O(step^2)) means Newton left for
      // another branch (near a resonance several periodic solutions coexist): refused.
      double correction = 0.0;
      for (size_t k = 0; k < Xs.size(); ++k)
        correction = std::max(correction, (Xs[k] - predicted[k]).cwiseAbs().maxCoeff());
      if (c < opt.closure_tol && correction <= opt.max_correction) {
        X_prev = X;
        e_prev = e;
        X = Xs;
        e = e_next;
        p.closure = c;
        ++p.continuation_steps;
        halvings = std::max(0, halvings - 1);
        step = std::min(opt.e_step, 1.5 * step);
        continue;
      }
      monodromy = kept;  // of the last solution
      if (++halvings > opt.max_step_halvings) alive = false;
      step *= 0.5;
    }
    if (alive || monodromy.size() > 0)
      out.push_back(record(alive));
    else
      out.push_back(p);  // not even e = 0 converged
  }
  return out;
}

PeriodicSolution continuePeriodicSolution(const model::SpacecraftDescription& d,
                                          const Equilibrium& origin, const PeriodicOptions& opt) {
  return continuePeriodicSolutions(d, origin, {d.orbit.eccentricity}, opt).front();
}

std::vector<PeriodicSolution> findPeriodicSolutions(const model::SpacecraftDescription& d,
                                                    const PeriodicOptions& opt,
                                                    const SearchOptions& search) {
  const std::vector<Equilibrium> eq = findEquilibria(circularDescription(d), search);
  std::vector<PeriodicSolution> out;
  out.reserve(eq.size());
  for (const Equilibrium& e : eq) out.push_back(continuePeriodicSolution(d, e, opt));
  return out;
}

}  // namespace dsdsa::analysis
