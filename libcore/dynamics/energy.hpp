#pragma once
// Energies and the Lagrangian with the true anomaly as independent variable
// (MODEL.md section 3). With T = 1/2 theta_dot^2 Ttilde and L_theta = (T - V) / theta_dot,
// the normalised Lagrangian L = L_theta / n = 1/2 nu Ttilde - V / (n^2 nu) [kg m^2],
// where Ttilde = omega^T J0 omega + sum m |w|^2 - M |w_cm|^2 (rates per radian of theta).
#include "dynamics/kinematics.hpp"

namespace dsdsa::dynamics {

/// Mass-weighted sums of the material points: the system centre of mass from o0 and
/// its velocity (both body frame), and the total mass.
template <class S>
struct MassSums {
  double total_mass = 0.0;
  V3<S> cm_pos, cm_vel;
};

template <class S>
MassSums<S> massSums(const model::Spacecraft& sc, const SystemSample<S>& s) {
  MassSums<S> m;
  m.total_mass = sc.totalMass_kg();
  for (const MassPoint<S>& p : s.points) {
    m.cm_pos += p.mass * p.pos;
    m.cm_vel += p.mass * p.vel;
  }
  m.cm_pos = scale(1.0 / m.total_mass, m.cm_pos);
  m.cm_vel = scale(1.0 / m.total_mass, m.cm_vel);
  return m;
}

/// Ttilde = 2 T / theta_dot^2 about the system centre of mass (Koenig).
template <class S>
S kineticTilde(const model::Spacecraft& sc, const SystemSample<S>& s, const MassSums<S>& ms) {
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  S t = J0[0] * (s.omega.x * s.omega.x) + J0[1] * (s.omega.y * s.omega.y) + J0[2] * (s.omega.z * s.omega.z);
  for (const MassPoint<S>& p : s.points) t += p.mass * dot(p.vel, p.vel);
  return t - ms.total_mass * dot(ms.cm_vel, ms.cm_vel);
}

/// 3 e_R^T J e_R - tr J for the inertia tensor J of the deformed system about its
/// instantaneous centre of mass, e_R the local vertical (MacCullagh, MODEL.md section 3).
template <class S>
S gravityShape(const model::Spacecraft& sc, const SystemSample<S>& s, const MassSums<S>& ms) {
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  const V3<S> e = s.A.col(0);
  S g = 3.0 * (J0[0] * (e.x * e.x) + J0[1] * (e.y * e.y) + J0[2] * (e.z * e.z)) - (J0[0] + J0[1] + J0[2]);
  for (const MassPoint<S>& p : s.points) {
    const S ep = dot(e, p.pos);
    g += p.mass * (dot(p.pos, p.pos) - 3.0 * (ep * ep));
  }
  const S ec = dot(e, ms.cm_pos);
  return g - ms.total_mass * (dot(ms.cm_pos, ms.cm_pos) - 3.0 * (ec * ec));
}

/// V_g / (n^2 nu) = 1/2 (1 + e cos theta) / (1 - e^2)^(3/2) (3 J_RR - tr J), using
/// K_e / R^3 = n^2 (1 + e cos theta)^3 / (1 - e^2)^3.
template <class S>
S gravityTerm(const model::Spacecraft& sc, const S& theta, const S& shape) {
  using std::cos;
  const double e = sc.orbit().eccentricity;
  return 0.5 * (1.0 + e * cos(theta)) / std::pow(1.0 - e * e, 1.5) * shape;
}

/// The normalised Lagrangian (see the top of this file) at (q, q', theta).
template <class S>
S lagrangian(const model::Spacecraft& sc, const SystemSample<S>& s, const S& theta) {
  const MassSums<S> ms = massSums(sc, s);
  const double n = sc.meanMotion();
  S L = 0.5 * s.nu * kineticTilde(sc, s, ms) - s.strain_energy / (n * n * s.nu);
  if (sc.description().gravity_gradient) L -= gravityTerm(sc, theta, gravityShape(sc, s, ms));
  return L;
}

template <class S>
S lagrangian(const model::Spacecraft& sc, const std::vector<S>& q, const std::vector<S>& qd,
             const S& theta, model::Side side = model::Side::After) {
  return lagrangian(sc, sampleSystem(sc, q, qd, theta, side), theta);
}

}  // namespace dsdsa::dynamics
