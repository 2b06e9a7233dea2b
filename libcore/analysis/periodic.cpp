#include "analysis/periodic.hpp"

#include <algorithm>
#include <cmath>

#include "analysis/equivalent_potential.hpp"
#include "analysis/periodic_shooting.hpp"
#include "dsdsa_error.hpp"
#include "model/bryant.hpp"
#include "model/checks.hpp"
#include "model/limits.hpp"

namespace dsdsa::analysis {

PeriodicWork& PeriodicWork::operator+=(const PeriodicWork& o) {
  state_arcs += o.state_arcs;
  variational_arcs += o.variational_arcs;
  steps += o.steps;
  rhs += o.rhs;
  newton_iterations += o.newton_iterations;
  refused_steps += o.refused_steps;
  return *this;
}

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

/// Nothing prescribed, eccentricities ascending in [0, model::kMaxEccentricity], at least one
/// arc.
void checkContinuation(const model::SpacecraftDescription& d, const std::vector<double>& es,
                       const PeriodicOptions& opt) {
  requireEquilibriumProblem(model::Spacecraft(circularDescription(d)));  // nothing prescribed
  for (size_t i = 0; i < es.size(); ++i)
    if (!(es[i] >= 0.0 && es[i] <= model::kMaxEccentricity) || (i > 0 && es[i] < es[i - 1]))
      throw InputError("periodic: eccentricities must be ascending in [0, " +
                       model::num(model::kMaxEccentricity) + "]");
  if (opt.segments < 1) throw InputError("periodic: segments must be at least 1");
}

/// The secant predictor at e_next: X linear in e through (e_prev, X_prev) and (e, X).
std::vector<Eigen::VectorXd> secant(const std::vector<Eigen::VectorXd>& X,
                                    const std::vector<Eigen::VectorXd>& X_prev, double e,
                                    double e_prev, double e_next) {
  std::vector<Eigen::VectorXd> Xs = X;
  if (e > e_prev)
    for (size_t k = 0; k < X.size(); ++k)
      Xs[k] = X[k] + (X[k] - X_prev[k]) * ((e_next - e) / (e - e_prev));
  return Xs;
}

}  // namespace

OneOrbitMap oneOrbitMap(const model::Spacecraft& sc, const Eigen::VectorXd& x0, double theta0,
                        const PeriodicOptions& opt) {
  const int m = 2 * sc.dof();
  if (x0.size() != m)
    throw InputError("periodic: state has " + std::to_string(x0.size()) + " entries, need " +
                     std::to_string(m));
  PeriodicWork work;
  return detail::flow(sc, x0, theta0, theta0 + 2.0 * M_PI, opt, true, work);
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
  checkContinuation(d, eccentricities, opt);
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
  detail::ArcJacobians jac;   // Newton's, kept across the steps (chord)
  Eigen::MatrixXd monodromy;  // at (e, X) when monodromy_current
  bool monodromy_current = false;
  auto solveAt = [&](double ecc, std::vector<Eigen::VectorXd>& Xs, bool need_monodromy) {
    model::SpacecraftDescription de = withChart(d, p.chart);
    de.orbit.eccentricity = ecc;
    return detail::shoot(model::Spacecraft(de), Xs, p.theta0, opt, need_monodromy, jac, p.work);
  };
  auto record = [&](bool converged) {
    if (!monodromy_current) {  // a continuation that stopped: the last solution's monodromy
      std::vector<Eigen::VectorXd> Xm = X;
      solveAt(e, Xm, true);
      if (jac.at_solution) monodromy = jac.monodromy();
      monodromy_current = true;
    }
    p.eccentricity = e;
    p.converged = converged;
    p.q0 = X[0].head(n);
    p.qd0 = X[0].tail(n);
    p.floquet = floquetReport(monodromy, opt.multiplier_tol);
    return p;
  };
  std::vector<PeriodicSolution> out;
  // e = 0 first: the equilibrium is the periodic solution (polished, and its monodromy).
  p.closure = solveAt(0.0, X, true);
  bool alive = p.closure < opt.closure_tol;
  if (alive) monodromy = jac.monodromy();
  monodromy_current = alive;
  const bool solved = alive;
  for (double target : eccentricities) {
    while (alive && e < target) {
      const double e_next = std::min(target, e + step);
      // Secant predictor along the branch (X linear in e between the last two solutions).
      std::vector<Eigen::VectorXd> Xs = secant(X, X_prev, e, e_prev, e_next);
      const std::vector<Eigen::VectorXd> predicted = Xs;
      const double c = solveAt(e_next, Xs, e_next == target);
      // A correction far beyond the predictor's error (O(step^2)) means Newton left for
      // another branch (near a resonance several periodic solutions coexist): refused.
      double correction = 0.0;
      for (size_t k = 0; k < Xs.size(); ++k)
        correction = std::max(correction, (Xs[k] - predicted[k]).cwiseAbs().maxCoeff());
      if (c < opt.closure_tol && correction <= opt.max_correction) {
        // A step of a rounding error (e.g. onto a target 1e-17 ahead) would make the
        // secant's base degenerate: it keeps the last one.
        if (e_next - e > 1e-9) {
          X_prev = X;
          e_prev = e;
        }
        X = Xs;
        e = e_next;
        p.closure = c;
        ++p.continuation_steps;
        monodromy_current = jac.at_solution;
        if (monodromy_current) monodromy = jac.monodromy();
        halvings = std::max(0, halvings - 1);
        step = std::min(opt.e_step, 1.5 * step);
        continue;
      }
      ++p.work.refused_steps;
      if (++halvings > opt.max_step_halvings) alive = false;
      step *= 0.5;
    }
    if (alive || solved)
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
