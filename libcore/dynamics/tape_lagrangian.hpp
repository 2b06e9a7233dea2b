#pragma once
// energy.hpp's Lagrangian from a sample and its sums, for the tape scalar (tape.hpp), as one
// recorded operation of the sums instead of some thirty: the same terms (docs/model.md
// section 3), with their partial derivatives written out. Found by overload resolution from
// equations.cpp, which includes it after energy.hpp.
#include <cmath>
#include <vector>

#include "dynamics/energy.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/tape.hpp"
#include "dynamics/tape_ops.hpp"

namespace dsdsa::dynamics {

/// 1/2 / (1 - e^2)^(3/2), the constant factor of energy.hpp's gravityTerm (the power kept
/// per thread, orbit_time.hpp).
inline double gravityTermFactor(double e) { return 0.5 / oneMinusE2Pow15(e); }

/// L = 1/2 nu Ttilde - V / (n^2 nu) - g(theta) shape, energy.hpp's lagrangian, with
///   Ttilde = sum_k J0_k omega_k^2 + kinetic - |m_vel|^2 / M,
///   shape = 3 sum_k J0_k e_k^2 - tr J0 + gravity - (|m_pos|^2 - 3 (e . m_pos)^2) / M,
///   g = 1/2 (1 + e cos theta) / (1 - e^2)^(3/2)  (nu and theta depend on theta alone),
/// and its partials
///   dL/domega_k = nu J0_k omega_k, dL/dkinetic = nu / 2, dL/dm_vel = -nu m_vel / M,
///   dL/dV = -1 / (n^2 nu), dL/de_k = -g (6 J0_k e_k + 6 (e . m_pos) m_pos_k / M),
///   dL/dgravity = -g, dL/dm_pos = g (2 m_pos - 6 (e . m_pos) e) / M.
/// The hinge springs, when there are any, are subtracted as in energy.hpp.
inline TapeScalar lagrangian(const model::Spacecraft& sc, const std::vector<TapeScalar>& q,
                             const SystemSample<TapeScalar>& s, const EnergySums<TapeScalar>& sums,
                             const TapeScalar& theta) {
  using D1 = Dual<double>;
  const auto val = [](const V3<TapeScalar>& x) { return V3<D1>(x.x.v, x.y.v, x.z.v); };
  const Eigen::Vector3d& J0 = sc.body().J_body_kgm2;
  const double n = sc.meanMotion();
  const double inv_mass = 1.0 / sc.totalMass_kg();
  const D1 nu = s.nu.v;
  const V3<D1> w = val(s.omega), mv = val(sums.m_vel);
  const D1 t = J0[0] * (w.x * w.x) + J0[1] * (w.y * w.y) + J0[2] * (w.z * w.z);
  const D1 T_tilde = t + sums.kinetic.v - dot(mv, mv) / sc.totalMass_kg();
  const D1 half_nu = 0.5 * nu;
  const D1 n2_nu = n * n * nu;
  D1 value = half_nu * T_tilde - s.strain_energy.v / n2_nu;
  TapeSum sum;
  for (int k = 0; k < 3; ++k) {
    sum.addPartial(s.omega[k], nu * (J0[k] * w[k]));
    sum.addPartial(sums.m_vel[k], -nu * (mv[k] * inv_mass));
  }
  sum.addPartial(sums.kinetic, half_nu);
  sum.addPartial(s.strain_energy, -1.0 / n2_nu);
  if (sc.description().gravity_gradient) {
    const V3<D1> e = val(sums.e_R), mp = val(sums.m_pos);
    const double ecc = sc.orbit().eccentricity;
    const D1 g = (1.0 + ecc * cos(theta.v)) * gravityTermFactor(ecc);
    const D1 ec = dot(e, mp);
    const D1 shape = 3.0 * (J0[0] * (e.x * e.x) + J0[1] * (e.y * e.y) + J0[2] * (e.z * e.z)) -
                     (J0[0] + J0[1] + J0[2]) + sums.gravity.v -
                     (dot(mp, mp) - 3.0 * (ec * ec)) / sc.totalMass_kg();
    value -= g * shape;
    for (int k = 0; k < 3; ++k) {
      sum.addPartial(sums.e_R[k], -g * (6.0 * (J0[k] * e[k]) + 6.0 * (ec * mp[k]) * inv_mass));
      sum.addPartial(sums.m_pos[k], g * ((2.0 * mp[k] - 6.0 * (ec * e[k])) * inv_mass));
    }
    sum.addPartial(sums.gravity, -g);
  }
  TapeScalar L = sum.resultWithValue(value);
  if (hasHingeSprings(sc)) L -= hingeSpringEnergy(sc, q) / (n * n * s.nu);
  return L;
}

}  // namespace dsdsa::dynamics
