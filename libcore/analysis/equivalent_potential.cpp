#include "analysis/equivalent_potential.hpp"

#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/dual.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/scalar.hpp"
#include "number_text.hpp"

namespace dsdsa::analysis {

model::SpacecraftDescription frozenDescription(const model::SpacecraftDescription& d, double t_s) {
  model::SpacecraftDescription f = d;
  for (model::Appendage& a : f.appendages) {
    for (model::SlewAxis& ax : a.slew) {
      if (ax.mode == model::AxisMode::Prescribed) {
        ax.mode = model::AxisMode::Held;
        ax.profile = model::Profile::constant(ax.profile.value(t_s));
      } else {
        ax.profile = model::Profile::constant(ax.profile.value0);
      }
    }
    a.length = model::Profile::constant(a.length.value(t_s));
    if (a.translation)  // the hinge where its translation has it at t_s
      a.translation->offset = model::Profile::constant(a.translation->offset.value(t_s));
  }
  f.generalized_force = nullptr;
  return f;
}

model::SpacecraftDescription withChart(const model::SpacecraftDescription& d,
                                       const Eigen::Matrix3d& chart) {
  model::SpacecraftDescription c = d;
  c.body.reference_orientation = chart;
  return c;
}

void requireEquilibriumProblem(const model::Spacecraft& sc) {
  if (sc.orbit().eccentricity > 0.0)
    throw InputError("relative equilibria need a circular orbit: orbit eccentricity is " +
                     numberText(sc.orbit().eccentricity) + ", expected 0");
  if (sc.hasPrescribedMotion())
    throw InputError(
        "relative equilibria need every prescribed quantity frozen (frozenDescription)");
}

namespace {

// Forward-mode hyper-dual numbers: Dual<Dual<double>> carries a value, two directional
// derivatives (inner direction u, outer direction w) and the mixed second derivative
// u^T (d2L) w, exactly (no truncation). One pass costs about ten double evaluations of
// the Lagrangian, far less than a Jet over every coordinate.
using HD = dynamics::Dual<dynamics::Dual<double>>;
using D1 = dynamics::Dual<double>;

/// L at (q, q' = 0) with q and q' seeded by the directions u = (u_q, u_qd), w = (w_q, w_qd).
HD pass(const model::Spacecraft& sc, const Eigen::VectorXd& q, const Eigen::VectorXd& u_q,
        const Eigen::VectorXd& u_qd, const Eigen::VectorXd& w_q, const Eigen::VectorXd& w_qd) {
  const int n = sc.dof();
  std::vector<HD> qq(n), qd(n);
  for (int i = 0; i < n; ++i) {
    qq[i] = HD(D1(q[i], u_q[i]), D1(w_q[i], 0.0));
    qd[i] = HD(D1(0.0, u_qd[i]), D1(w_qd[i], 0.0));
  }
  const HD theta(sc.orbit().initial_true_anomaly_rad);
  return dynamics::lagrangian(sc, qq, qd, theta);
}

void checkSize(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  if (q.size() != sc.dof())
    throw EvaluationError("equivalent potential: q has " + std::to_string(q.size()) +
                          " entries, the spacecraft " + std::to_string(sc.dof()) + " coordinates");
  if (!q.allFinite()) throw EvaluationError("equivalent potential: non-finite coordinate");
}

}  // namespace

GradientAndCurvature gradientAndCurvature(const model::Spacecraft& sc, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v) {
  checkSize(sc, q);
  const int n = sc.dof();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  GradientAndCurvature out;
  out.gradient.resize(n);
  out.hessian_times_v.resize(n);
  for (int j = 0; j < n; ++j) {
    const HD L = pass(sc, q, v, z, Eigen::VectorXd::Unit(n, j), z);
    out.value = -L.a.a;  // V_e / n^2 = -L(q, 0, theta)
    out.gradient[j] = -L.b.a;
    out.hessian_times_v[j] = -L.b.b;
  }
  return out;
}

Eigen::VectorXd potentialGradient(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  checkSize(sc, q);
  const int n = sc.dof();
  Eigen::VectorXd g(n);
  std::vector<D1> qq(n), qd(n, D1(0.0));
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) qq[i] = D1(q[i], i == j ? 1.0 : 0.0);
    g[j] = -dynamics::lagrangian(sc, qq, qd, D1(sc.orbit().initial_true_anomaly_rad)).b;
  }
  return g;
}

double equivalentPotential(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  checkSize(sc, q);
  const std::vector<double> qq(q.data(), q.data() + q.size()), qd(q.size(), 0.0);
  return -dynamics::lagrangian(sc, qq, qd, sc.orbit().initial_true_anomaly_rad);
}

PotentialDerivatives potentialDerivatives(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  checkSize(sc, q);
  const int n = sc.dof();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  PotentialDerivatives out;
  out.gradient.resize(n);
  out.hessian.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const HD L = pass(sc, q, Eigen::VectorXd::Unit(n, i), z, Eigen::VectorXd::Unit(n, j), z);
      out.value = -L.a.a;
      out.gradient[j] = -L.b.a;
      out.hessian(i, j) = out.hessian(j, i) = -L.b.b;
    }
  return out;
}

Linearization linearizeAtRest(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  checkSize(sc, q);
  const int n = sc.dof();
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  Linearization lin;
  lin.K = potentialDerivatives(sc, q).hessian;
  lin.M.resize(n, n);
  Eigen::MatrixXd C(n, n);  // C_ij = d2L / dq'_i dq_j
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd ei = Eigen::VectorXd::Unit(n, i);
    for (int j = 0; j < n; ++j) {
      const Eigen::VectorXd ej = Eigen::VectorXd::Unit(n, j);
      if (j >= i) lin.M(i, j) = lin.M(j, i) = pass(sc, q, z, ei, z, ej).b.b;
      C(i, j) = pass(sc, q, z, ei, ej, z).b.b;
    }
  }
  // f = dL/dq - d/dtheta(dL/dq') at q'' = 0; at q' = 0 in a circular orbit with nothing
  // prescribed, -df/dq' = C - C^T (the gyroscopic matrix; no damping without Q).
  lin.G = C - C.transpose();
  return lin;
}

}  // namespace dsdsa::analysis
