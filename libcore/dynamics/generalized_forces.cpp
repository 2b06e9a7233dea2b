#include "dynamics/generalized_forces.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/control_law.hpp"
#include "dsdsa_error.hpp"
#include "dynamics/hinge_forces.hpp"
#include "dynamics/kinematics.hpp"
#include "model/appendage_tables.hpp"

namespace dsdsa::dynamics {
namespace {

/// Adds the modal damping force of appendage i, times `scale`, to out (no allocation).
/// docs/model.md section 3.7: m_j = m_d(l) gram(b, b), omega_j = sqrt(K_jj(l) / m_j), the
/// diagonal of the clamped appendage's mass and stiffness (exact for a beam's cantilever modes).
void addAppendageDamping(const model::Spacecraft& sc, size_t i, const model::State& s, double scale,
                         Eigen::VectorXd& out) {
  const model::Appendage& a = sc.appendages()[i];
  if (a.damping_ratio.empty()) return;
  const model::AppendageTables& t = sc.tables(i);
  const model::AppendageCoordinates& c = sc.layout().appendages[i];
  const double l = a.length.value(runTime(sc, s.theta));
  const double deployed_mass = a.mass_kg / a.length_m * l;
  const double rate = sc.meanMotion() * orbitalRateRatio(sc.orbit().eccentricity, s.theta);
  for (int m = 0; m < c.modal_count; ++m) {
    const double zeta = a.damping_ratio[static_cast<size_t>(m)];
    if (zeta == 0.0) continue;
    const double k = t.K_l3(m, m) / std::pow(l, 3) + t.K_l1(m, m) / l + t.K_lm1(m, m) * l;
    const int b = model::basisShape(m);
    const double modal_mass = deployed_mass * t.gram(b, b);
    const double omega = std::sqrt(k / modal_mass);  // [rad/s]
    const int j = c.modal_offset + m;
    out[j] += scale * (-2.0 * zeta * omega * modal_mass * rate * s.qd[j]);
  }
}

}  // namespace

bool hasModalDamping(const model::Spacecraft& sc) {
  return std::ranges::any_of(sc.appendages(), [](const model::Appendage& a) {
    return std::ranges::any_of(a.damping_ratio, [](double z) { return z > 0.0; });
  });
}

bool hasGeneralizedForces(const model::Spacecraft& sc) {
  return static_cast<bool>(sc.description().generalized_force) || hasModalDamping(sc) ||
         sc.description().control.has_value() || hasHingeDampers(sc);
}

Eigen::VectorXd modalDampingForce(const model::Spacecraft& sc, const model::State& s) {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(sc.dof());
  for (size_t i = 0; i < sc.appendages().size(); ++i) addAppendageDamping(sc, i, s, 1.0, Q);
  return Q;
}

Eigen::Vector3d addGeneralizedForces(const model::Spacecraft& sc, const model::State& s,
                                     const Eigen::MatrixXd& M, double nu, Eigen::VectorXd& f) {
  const int n = sc.dof();
  const double mm = sc.meanMotion();
  const double to_theta = 1.0 / (mm * mm * nu);  // Q -> its term in the theta equations
  if (sc.description().generalized_force) {
    const Eigen::VectorXd Q = sc.description().generalized_force(s.theta, s.q, s.qd);
    if (Q.size() != n)
      throw EvaluationError("generalized force hook returned " + std::to_string(Q.size()) +
                            " components, expected " + std::to_string(n));
    f += Q / (mm * mm * nu);  // as to_theta, to the last bit of the former hook
  }
  for (size_t i = 0; i < sc.appendages().size(); ++i) addAppendageDamping(sc, i, s, to_theta, f);
  addHingeDamping(sc, s, f);  // the hinge dampers of free slews (hinge_forces.hpp)
  if (!sc.description().control) return Eigen::Vector3d::Zero();
  // The control law sees M and f with every other force: computed-torque cancels them.
  const Eigen::Vector3d tau =
      analysis::controlTorque_body(sc, *sc.description().control, s, M, f, nu);
  // Q = W^T tau on the libration angles (the torque's power tau . omega = Q . q_dot).
  f.head<3>() += analysis::bryantRateMatrix_body(sc, s.q).transpose() * tau * to_theta;
  return tau;
}

}  // namespace dsdsa::dynamics
