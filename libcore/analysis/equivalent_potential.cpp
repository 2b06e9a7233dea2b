#include "analysis/equivalent_potential.hpp"

#include <string>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/scalar.hpp"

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
  }
  f.generalized_force = nullptr;
  return f;
}

model::SpacecraftDescription withChart(const model::SpacecraftDescription& d, const Eigen::Matrix3d& chart) {
  model::SpacecraftDescription c = d;
  c.body.reference_orientation = chart;
  return c;
}

void requireEquilibriumProblem(const model::Spacecraft& sc) {
  if (sc.orbit().eccentricity > 0.0)
    throw InputError("relative equilibria need a circular orbit: orbit eccentricity is " +
                     std::to_string(sc.orbit().eccentricity) + ", expected 0");
  if (sc.hasPrescribedMotion())
    throw InputError("relative equilibria need every prescribed quantity frozen (frozenDescription)");
}

namespace {

template <int N>
GradientAndCurvature evaluate(const model::Spacecraft& sc, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  using J = dynamics::Jet<N>;
  using D = dynamics::Dual<J>;
  const int n = sc.dof();
  std::vector<D> qq(n), qd(n, D(0.0));
  for (int i = 0; i < n; ++i) qq[i] = D(J(q[i], N, i), J(v[i]));
  const D theta(J(sc.orbit().initial_true_anomaly_rad), J(0.0));
  const D L = dynamics::lagrangian(sc, qq, qd, theta);
  GradientAndCurvature out;
  out.value = -L.a.value();  // V_e / n^2 = -L(q, 0, theta)
  out.gradient = -L.a.derivatives().head(n);
  out.hessian_times_v = -L.b.derivatives().head(n);
  return out;
}

}  // namespace

GradientAndCurvature gradientAndCurvature(const model::Spacecraft& sc, const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& v) {
  const int n = sc.dof();
  if (q.size() != n || v.size() != n)
    throw EvaluationError("equivalent potential: q has " + std::to_string(q.size()) + " entries, the spacecraft " +
                          std::to_string(n) + " coordinates");
  if (!q.allFinite()) throw EvaluationError("equivalent potential: non-finite coordinate");
  if (n <= 4) return evaluate<4>(sc, q, v);
  if (n <= 8) return evaluate<8>(sc, q, v);
  if (n <= 16) return evaluate<16>(sc, q, v);
  if (n <= 32) return evaluate<32>(sc, q, v);
  throw InputError("the spacecraft has " + std::to_string(n) +
                   " degrees of freedom; the equilibrium analysis supports at most 32");
}

double equivalentPotential(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  const std::vector<double> qq(q.data(), q.data() + q.size()), qd(q.size(), 0.0);
  return -dynamics::lagrangian(sc, qq, qd, sc.orbit().initial_true_anomaly_rad);
}

PotentialDerivatives potentialDerivatives(const model::Spacecraft& sc, const Eigen::VectorXd& q) {
  const int n = sc.dof();
  PotentialDerivatives out;
  out.hessian.resize(n, n);
  for (int j = 0; j < n; ++j) {
    const GradientAndCurvature g = gradientAndCurvature(sc, q, Eigen::VectorXd::Unit(n, j));
    if (j == 0) {
      out.value = g.value;
      out.gradient = g.gradient;
    }
    out.hessian.col(j) = g.hessian_times_v;
  }
  out.hessian = 0.5 * (out.hessian + out.hessian.transpose()).eval();
  return out;
}

}  // namespace dsdsa::analysis
