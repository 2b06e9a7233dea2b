#pragma once
// Kinematics of the whole spacecraft, written once over a templated scalar
// (docs/model.md sections 1 and 3; thesis Chapter 2). Everything is in central-body-frame
// components; velocities are inertial velocities relative to the body origin o0,
// divided by theta_dot (so they are rates with respect to the true anomaly).
#include <cmath>
#include <sstream>
#include <vector>

#include "dsdsa_error.hpp"
#include "dynamics/held_frame.hpp"
#include "dynamics/orbit_time.hpp"
#include "dynamics/section_rotation.hpp"
#include "dynamics/vec3.hpp"
#include "model/appendage_tables.hpp"
#include "model/bryant.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::dynamics {

using model::kBryantSingularCos;  // model/bryant.hpp: the one singular band

template <class S>
struct MassPoint {
  S mass;     ///< [kg]
  V3<S> pos;  ///< position from o0 [m], body frame
  V3<S> vel;  ///< inertial velocity relative to o0 / theta_dot [m/rad], body frame
};

/// The spacecraft at one (q, q', theta): what the energies are made of, but for the
/// material points, which go to a visitor as they are computed (no storage on the
/// right-hand-side path).
template <class S>
struct SystemSample {
  M3<S> A;               ///< orbital -> body components (A = A_s A_B, eq. 2.1)
  V3<S> omega;           ///< inertial angular velocity of the body / theta_dot, body frame
  S strain_energy{0.0};  ///< [J]
  S nu{1.0};             ///< theta_dot / n
  S time_s{0.0};         ///< time since the start of the run [s]
};

/// Value and theta-rate of one appendage's slew angles and deployed length.
template <class S>
struct AppendageMotion {
  S alpha[3], alpha_rate[3];
  S length, length_rate;
};

template <class S>
M3<S> toScalar(const Eigen::Matrix3d& C) {
  M3<S> R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = S(C(r, c));
  return R;
}

template <class S>
M3<S> toScalar(const M3<double>& C) {
  M3<S> R;
  for (int k = 0; k < 9; ++k) R.m[k] = S(C.m[k]);
  return R;
}

template <class S>
V3<S> toScalar(const Eigen::Vector3d& v) {
  return {S(v[0]), S(v[1]), S(v[2])};
}

/// Time since the start of the run [s] at true anomaly theta.
template <class S>
S runTime(const model::Spacecraft& sc, const S& theta) {
  const model::Orbit& o = sc.orbit();
  const double n = sc.meanMotion();
  // The run's start, kept per thread for the last orbit (the same value, bit for bit).
  thread_local double last[3] = {-1.0, 0.0, 0.0}, start = 0.0;
  if (last[0] != o.eccentricity || last[1] != n || last[2] != o.initial_true_anomaly_rad) {
    start = timeSincePerigee(o.eccentricity, n, o.initial_true_anomaly_rad);
    last[0] = o.eccentricity;
    last[1] = n;
    last[2] = o.initial_true_anomaly_rad;
  }
  return timeSincePerigee(o.eccentricity, n, theta) - start;
}

/// Slew angles and deployed length of appendage i: free (from q), prescribed (profile
/// at time t, rates converted with dt/dtheta) or held.
template <class S>
AppendageMotion<S> appendageMotion(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                                   const std::vector<S>& qd, const ThetaScalar<S>& t,
                                   const ThetaScalar<S>& dt_dtheta, model::Regime regime) {
  const model::Appendage& a = sc.appendages()[i];
  const model::AppendageCoordinates& c = sc.layout().appendages[i];
  using Th = ThetaScalarOf<S>;
  AppendageMotion<S> m;
  for (int k = 0; k < 3; ++k) {
    const model::SlewAxis& ax = a.slew[k];
    if (ax.mode == model::AxisMode::Free) {
      m.alpha[k] = q[c.slew_index[k]];
      m.alpha_rate[k] = qd[c.slew_index[k]];
    } else if (ax.mode == model::AxisMode::Prescribed) {
      m.alpha[k] = Th::lift(ax.profile.value(t, regime));
      m.alpha_rate[k] = Th::lift(ax.profile.rate(t, regime) * dt_dtheta);
    } else {
      m.alpha[k] = S(ax.profile.value0);
      m.alpha_rate[k] = S(0.0);
    }
  }
  m.length = Th::lift(a.length.value(t, regime));
  m.length_rate = Th::lift(a.length.rate(t, regime) * dt_dtheta);
  return m;
}

/// Throws EvaluationError at the Bryant-angle singularity (roll = +-90 deg) or on a
/// non-finite coordinate, so that no NaN leaves the equations.
void checkRegular(double roll_rad, const double* q, const double* qd, int n);

/// The central body's attitude: A = A_s A_B(yaw, roll, pitch) and omega = omega_rel + the
/// orbital rate along Z, A_s the reference orientation (overloaded for the tape scalar in
/// tape_ops.hpp, which takes the sines and cosines once).
template <class S>
void bodyAttitude(const Eigen::Matrix3d& As, const std::vector<S>& q, const std::vector<S>& qd,
                  M3<S>& A, V3<S>& omega) {
  A = constTimes(As, bryantMatrix(q[0], q[1], q[2]));
  omega = constTimes(As, bryantRate(q[1], q[2], qd[0], qd[1], qd[2])) + A.col(2);
}

/// Whether any appendage's prescribed motion (a slew, its length, its hinge's travel) changes
/// with time: only then does the sample need the time since the start.
inline bool motionDependsOnTime(const model::Spacecraft& sc) {
  for (const model::Appendage& a : sc.appendages()) {
    if (!a.length.isConstant() || a.translation) return true;
    for (const model::SlewAxis& ax : a.slew)
      if (ax.mode == model::AxisMode::Prescribed && !ax.profile.isConstant()) return true;
  }
  return false;
}

/// The central body at (q, q', theta): A, omega, nu and the time (strain energy 0; the time
/// 0 when no prescribed motion depends on it).
template <class S>
SystemSample<S> sampleFrame(const model::Spacecraft& sc, const std::vector<S>& q,
                            const std::vector<S>& qd, const S& theta) {
  const model::Orbit& o = sc.orbit();
  SystemSample<S> out;
  using Th = ThetaScalarOf<S>;
  const ThetaScalar<S> th = Th::part(theta);
  out.nu = Th::lift(orbitalRateRatio(o.eccentricity, th));
  if (motionDependsOnTime(sc)) out.time_s = Th::lift(runTime(sc, th));  // else unused: 0
  // Central body: A = A_s A_B(yaw, roll, pitch); omega = omega_rel + orbital rate along Z.
  bodyAttitude(sc.body().reference_orientation, q, qd, out.A, out.omega);
  return out;
}

/// One appendage's frame at (q, q', theta): its motion (slew angles, length), the
/// rotation C from appendage to body components (r_B = hinge + C r_i, C = C_i0 S(alpha)^T)
/// and its angular velocity relative to the body, in appendage components.
template <class S>
struct AppendageFrame {
  AppendageMotion<S> motion;
  M3<S> C;
  V3<S> w_rel;
  V3<S> hinge;
  /// A translating hinge (docs/model.md section 1.9): its rate per radian of true anomaly,
  /// body frame, added to every point's velocity. Otherwise the hinge is hinge_body_m.
  bool moving_hinge = false;
  V3<S> hinge_rate;
  /// Every slew axis held: C is constant, C_const its value (products by C then need no
  /// AD multiplications).
  bool constant_C = false;
  Eigen::Matrix3d C_const;
};

/// The hinge of a translating appendage (docs/model.md section 1.9): L_i(t) = L_i + s(t) e and
/// L_i' = s'(t) dt/dtheta e, on the profile's segment `regime` as the other prescribed motions.
template <class S>
void translateHinge(const model::Appendage& a, const ThetaScalar<S>& t,
                    const ThetaScalar<S>& dt_dtheta, model::Regime regime, AppendageFrame<S>& f) {
  using Th = ThetaScalarOf<S>;
  const model::HingeTranslation& tr = *a.translation;
  const ThetaScalar<S> s = tr.offset.value(t, regime);
  const ThetaScalar<S> s_rate = tr.offset.rate(t, regime) * dt_dtheta;
  for (int k = 0; k < 3; ++k) {
    f.hinge[k] = Th::lift(a.hinge_body_m[k] + tr.axis_body[k] * s);
    f.hinge_rate[k] = Th::lift(tr.axis_body[k] * s_rate);
  }
  f.moving_hinge = true;
}

/// Fills `f` (every field: the assembled route reuses one frame from call to call).
template <class S>
void appendageFrame(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                    const std::vector<S>& qd, const SystemSample<S>& frame, model::Regime regime,
                    AppendageFrame<S>& f) {
  const model::Appendage& a = sc.appendages()[i];
  using Th = ThetaScalarOf<S>;
  const ThetaScalar<S> dt_dtheta = 1.0 / (sc.meanMotion() * Th::part(frame.nu));
  f.motion = appendageMotion(sc, i, q, qd, Th::part(frame.time_s), dt_dtheta, regime);
  const AppendageMotion<S>& mo = f.motion;
  bool held = true;
  for (const model::SlewAxis& ax : a.slew) held = held && ax.mode == model::AxisMode::Held;
  f.constant_C = held;
  if (held) {  // a constant frame: the same products in double precision
    const M3<double> C = heldFrameRotation(a);  // C_i0 S(alpha_0)^T (held_frame.hpp)
    f.C = toScalar<S>(C);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.C_const(r, c) = C(r, c);
    f.w_rel = V3<S>{};  // a held frame does not turn relative to the body
  } else {
    f.C = constTimes(a.nominal_orientation,
                     transpose(bryantMatrix(mo.alpha[0], mo.alpha[1], mo.alpha[2])));
    f.w_rel =
        bryantRate(mo.alpha[1], mo.alpha[2], mo.alpha_rate[0], mo.alpha_rate[1], mo.alpha_rate[2]);
  }
  f.hinge = toScalar<S>(a.hinge_body_m);
  f.moving_hinge = false;
  f.hinge_rate = V3<S>{};
  if (a.translation) translateHinge(a, Th::part(frame.time_s), dt_dtheta, regime, f);
}

template <class S>
AppendageFrame<S> appendageFrame(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                                 const std::vector<S>& qd, const SystemSample<S>& frame,
                                 model::Regime regime) {
  AppendageFrame<S> f;
  appendageFrame(sc, i, q, qd, frame, regime, f);
  return f;
}

/// Strain energy of appendage i at deployed length l:
/// V = 1/2 u^T (K_l3 / l^3 + K_l1 / l + K_lm1 l) u (docs/model.md section 2).
template <class S>
S strainEnergy(const model::Spacecraft& sc, size_t i, const std::vector<S>& q, const S& length) {
  const model::AppendageTables& tab = sc.tables(i);
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const int nm = coords.modal_count;
  const int off = coords.modal_offset;
  using T = ThetaScalar<S>;
  const T l = ThetaScalarOf<S>::part(length);
  const T inv_l = 1.0 / l;
  const T c3 = inv_l * inv_l * inv_l;
  S energy(0.0);
  for (int m = 0; m < nm; ++m)
    for (int k = 0; k < nm; ++k) {
      const double k3 = tab.K_l3(m, k), k1 = tab.K_l1(m, k), km1 = tab.K_lm1(m, k);
      if (k3 == 0.0 && k1 == 0.0 && km1 == 0.0) continue;
      const T stiff = k3 * c3 + k1 * inv_l + km1 * l;
      energy += thetaTimes<S>(0.5 * stiff, q[off + m] * q[off + k]);
    }
  return energy + torsionStrainEnergy(sc, i, q, l);  // docs/model.md section 2.5
}

/// The geometric stiffening at deployed point p (docs/model.md section 2.3): the point
/// moves toward the root by 1/(2 l) sum_ab u_a u_b H_ab(xi), and its rate is the exact
/// derivative, with xi' = (1 - xi) l'/l for extruded material:
///   axial  -= c / (2 l) u_a u_b H_ab,
///   axial' += c [l'/(2 l^2) u_a u_b (H_ab - H_ab,xi (1 - xi)) - (u_a' u_b + u_a u_b') H_ab / (2
///   l)]
/// over the pairs a <= b (c = 1 for a = b, 2 otherwise).
template <class S>
void addShortening(const model::AppendageTables& tab, size_t p, const std::vector<S>& q,
                   const std::vector<S>& qd, int off, const S& length, const S& stretch, S& axial,
                   S& axial_rate) {
  const S inv_2l = 0.5 / length;
  const S g = stretch * inv_2l;
  const double one_minus_xi = 1.0 - tab.xi[p];
  for (size_t k = 0; k < tab.shortening_pairs.size(); ++k) {
    const auto [a, b] = tab.shortening_pairs[k];
    const double c = a == b ? 1.0 : 2.0;
    const double H = tab.shortening(p, k), H_xi = tab.shortening_xi(p, k) * one_minus_xi;
    const S uu = q[off + a] * q[off + b];
    const S uu_rate = qd[off + a] * q[off + b] + q[off + a] * qd[off + b];
    axial -= (c * H) * inv_2l * uu;
    axial_rate += c * ((H - H_xi) * g * uu - H * inv_2l * uu_rate);
  }
}

/// The kinematics of every material point at (q, q', theta) (docs/model.md section 3).
/// `visit.frame(sample)` is called once A and omega are known, then
/// `visit.point(mass, pos, vel)` for every material point (stowed and deployed).
/// This is the reference route; the equations of motion use the assembled moments of
/// assembled.hpp, which must agree with it to round-off.
template <class S, class Visitor>
SystemSample<S> sampleSystem(const model::Spacecraft& sc, const std::vector<S>& q,
                             const std::vector<S>& qd, const S& theta, model::Regime regime,
                             Visitor& visit) {
  SystemSample<S> out = sampleFrame(sc, q, qd, theta);
  visit.frame(out);

  for (size_t i = 0; i < sc.appendages().size(); ++i) {
    const model::Appendage& a = sc.appendages()[i];
    const model::AppendageTables& tab = sc.tables(i);
    const model::AppendageCoordinates& coords = sc.layout().appendages[i];
    const AppendageFrame<S> af = appendageFrame(sc, i, q, qd, out, regime);
    const AppendageMotion<S>& mo = af.motion;
    const M3<S>& C = af.C;

    auto addPoint = [&](const S& mass, const V3<S>& r, const V3<S>& r_rate) {
      const V3<S> pos = af.hinge + C * r;
      V3<S> vel = cross(out.omega, pos) + C * (cross(af.w_rel, r) + r_rate);
      if (af.moving_hinge) vel += af.hinge_rate;  // docs/model.md section 1.9
      visit.point(mass, pos, vel);
    };

    const S linear_density = S(a.mass_kg / a.length_m);
    const S deployed_mass = linear_density * mo.length;
    const S stowed_mass = a.mass_kg - deployed_mass;
    for (size_t s = 0; s < tab.stowed_frac.size(); ++s)
      addPoint(stowed_mass * tab.stowed_frac[s], V3<S>{S(0.0), S(tab.stowed_y_m[s]), S(0.0)},
               V3<S>{S(0.0), S(0.0), S(0.0)});

    // Deployed material: extruded at the root, each particle keeps its distance from the
    // tip, so at xi its rate includes the stretch of the mode shape, (l'/l)(1 - xi).
    const int nm = coords.modal_count;
    const int off = coords.modal_offset;
    const S stretch = mo.length_rate / mo.length;
    for (size_t p = 0; p < tab.xi.size(); ++p) {
      const double xi = tab.xi[p];
      S defl[2] = {S(0.0), S(0.0)}, defl_rate[2] = {S(0.0), S(0.0)};
      for (int m = 0; m < nm; ++m) {
        const int ax = tab.mode_axis[m];
        const double f = tab.shape(p, m), f_xi = tab.shape_xi(p, m);
        defl[ax] += f * q[off + m];
        defl_rate[ax] += f * qd[off + m] + (f_xi * (1.0 - xi)) * (stretch * q[off + m]);
      }
      S axial = mo.length * xi, axial_rate = mo.length_rate;
      if (!tab.shortening_pairs.empty())
        addShortening(tab, p, q, qd, off, mo.length, stretch, axial, axial_rate);
      const V3<S> r{defl[0], tab.y_m[p] + defl[1], axial};
      const V3<S> r_rate{defl_rate[0], defl_rate[1], axial_rate};
      addPoint(deployed_mass * tab.mass_frac[p], r, r_rate);
    }

    // A plate rigid across its width: the spread along y_i as its second moment I_y, as
    // a pair of points at +-1 m along b = C e_y moving with (omega + C w_rel) x b, mass
    // I_y / 2 each. They carry no first moment, so every sum over the material (kinetic,
    // gravity gradient, mass matrix, inertia, angular momentum) is exact.
    const double Iy_dep = tab.width_moment_deployed_m2, Iy_st = tab.width_moment_stowed_m2;
    if (Iy_dep > 0.0 || Iy_st > 0.0) {
      const S half_moment = 0.5 * (deployed_mass * Iy_dep + stowed_mass * Iy_st);
      const V3<S> b = C.col(1);
      const V3<S> a_rate = cross(out.omega + C * af.w_rel, b);
      const V3<S> nb{-b.x, -b.y, -b.z}, na{-a_rate.x, -a_rate.y, -a_rate.z};
      visit.point(half_moment, b, a_rate);
      visit.point(half_moment, nb, na);
    }

    // The sections' rotary inertia and torsion (dynamics/section_rotation.hpp).
    visitSectionRotation(sc, i, q, qd, C, out.omega + C * af.w_rel, mo.length, mo.length_rate,
                         visit);

    out.strain_energy += strainEnergy(sc, i, q, mo.length);
  }
  return out;
}

/// A visitor that keeps the points (for the double-precision properties).
template <class S>
struct PointCollector {
  std::vector<MassPoint<S>> points;
  void frame(const SystemSample<S>&) {}
  void point(const S& m, const V3<S>& pos, const V3<S>& vel) { points.push_back({m, pos, vel}); }
};

}  // namespace dsdsa::dynamics
