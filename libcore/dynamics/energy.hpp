#pragma once
// Energies and the Lagrangian with the true anomaly as independent variable
// (docs/model.md section 3). With T = 1/2 theta_dot^2 Ttilde and L_theta = (T - V) / theta_dot,
// the normalised Lagrangian L = L_theta / n = 1/2 nu Ttilde - V / (n^2 nu) [kg m^2],
// where Ttilde = omega^T J0 omega + sum m |w|^2 - M |w_cm|^2 (rates per radian of theta).
#include "dynamics/hinge_forces.hpp"
#include "dynamics/kinematics.hpp"

namespace dsdsa::dynamics {

/// Mass-weighted sums over the material points, accumulated as the kinematics visits
/// them: sum m |w|^2, sum m (|r|^2 - 3 (e_R . r)^2), sum m r, sum m w (body frame).
template <class S>
struct EnergySums {
  V3<S> e_R;  ///< local vertical in the body frame
  S kinetic{0.0}, gravity{0.0};
  V3<S> m_pos, m_vel;
  void frame(const SystemSample<S>& s) { e_R = s.A.col(0); }
  void point(const S& m, const V3<S>& pos, const V3<S>& vel) {
    const S ep = dot(e_R, pos);
    kinetic += m * dot(vel, vel);
    gravity += m * (dot(pos, pos) - 3.0 * (ep * ep));
    m_pos += m * pos;
    m_vel += m * vel;
  }
};

/// Ttilde = 2 T / theta_dot^2 about the system centre of mass (Koenig):
/// omega^T J0 omega + sum m |w|^2 - M |w_cm|^2.
template <class S>
S kineticTilde(const model::Spacecraft& sc, const SystemSample<S>& s, const EnergySums<S>& sums) {
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  const S t = J0[0] * (s.omega.x * s.omega.x) + J0[1] * (s.omega.y * s.omega.y) +
              J0[2] * (s.omega.z * s.omega.z);
  return t + sums.kinetic - dot(sums.m_vel, sums.m_vel) / sc.totalMass_kg();
}

/// 3 e_R^T J e_R - tr J for the inertia tensor J of the deformed system about its
/// instantaneous centre of mass, e_R the local vertical (MacCullagh, docs/model.md section 3).
template <class S>
S gravityShape(const model::Spacecraft& sc, const EnergySums<S>& sums) {
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  const V3<S>& e = sums.e_R;
  const S g = 3.0 * (J0[0] * (e.x * e.x) + J0[1] * (e.y * e.y) + J0[2] * (e.z * e.z)) -
              (J0[0] + J0[1] + J0[2]);
  const S ec = dot(e, sums.m_pos);
  return g + sums.gravity - (dot(sums.m_pos, sums.m_pos) - 3.0 * (ec * ec)) / sc.totalMass_kg();
}

/// V_g / (n^2 nu) = 1/2 (1 + e cos theta) / (1 - e^2)^(3/2) (3 J_RR - tr J), using
/// K_e / R^3 = n^2 (1 + e cos theta)^3 / (1 - e^2)^3.
template <class S>
S gravityTerm(const model::Spacecraft& sc, const S& theta, const S& shape) {
  using std::cos;
  const double e = sc.orbit().eccentricity;
  return 0.5 * (1.0 + e * cos(theta)) / std::pow(1.0 - e * e, 1.5) * shape;
}

/// Potential of the hinge springs [J]: sum over the free slews of k/2 (alpha - rest)^2
/// (joint flexibility, docs/model.md section 4).
template <class S>
S hingeSpringEnergy(const model::Spacecraft& sc, const std::vector<S>& q) {
  S V(0.0);
  for (size_t i = 0; i < sc.appendages().size(); ++i)
    for (size_t k = 0; k < 3; ++k) {
      const model::SlewAxis& ax = sc.appendages()[i].slew[k];
      const int index = sc.layout().appendages[i].slew_index[k];
      if (index < 0 || ax.stiffness_nm_per_rad == 0.0) continue;
      const S d = q[static_cast<size_t>(index)] - ax.rest_rad;
      V += (0.5 * ax.stiffness_nm_per_rad) * (d * d);
    }
  return V;
}

/// The normalised Lagrangian (see the top of this file) from a sample and its sums; q for the
/// hinge springs.
template <class S>
S lagrangian(const model::Spacecraft& sc, const std::vector<S>& q, const SystemSample<S>& s,
             const EnergySums<S>& sums, const S& theta) {
  const double n = sc.meanMotion();
  S L = 0.5 * s.nu * kineticTilde(sc, s, sums) - s.strain_energy / (n * n * s.nu);
  if (hasHingeSprings(sc)) L -= hingeSpringEnergy(sc, q) / (n * n * s.nu);
  if (sc.description().gravity_gradient) L -= gravityTerm(sc, theta, gravityShape(sc, sums));
  return L;
}

/// The normalised Lagrangian at (q, q', theta).
template <class S>
S lagrangian(const model::Spacecraft& sc, const std::vector<S>& q, const std::vector<S>& qd,
             const S& theta, model::Regime regime = {}) {
  EnergySums<S> sums;
  const SystemSample<S> s = sampleSystem(sc, q, qd, theta, regime, sums);
  return lagrangian(sc, q, s, sums, theta);
}

}  // namespace dsdsa::dynamics
