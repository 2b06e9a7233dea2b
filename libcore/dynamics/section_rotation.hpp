#pragma once
// The rotary inertia of a beam's cross-sections and its torsion (docs/model.md section 2.5).
// Each deployed section is a rigid thin disc of polar moment I_p dx about its normal t and
// I_p/2 dx about the two axes in its plane. t is the unit tangent of the deformed beam: the
// section is tilted with the bending slope by the smallest rotation taking z_i to t, then
// twisted by tau(xi) = sum_j phi_j(xi) t_j about t (section_tilt.hpp). Its angular velocity is
// W = Omega + w_tilt + tau' t (appendage components, rates per radian of theta), so that
//   2 T_rot / theta_dot^2 = I_p l int_0^1 (|W|^2 + (W . t)^2) / 2 dxi,
// with tau' = sum_j (phi_j t_j' + phi_j,xi (1 - xi) (l'/l) t_j) for the extruded material,
// and the section's inertia enters the gravity-gradient potential as
//   3 e^T J_s e - tr J_s = I_p l int_0^1 (3 (e . t)^2 - 1) / 2 dxi   (e = C^T e_R).
// Without bending modes t = z_i: (|W|^2 + (W . t)^2) / 2 = (Omega_z + tau')^2
// + (Omega_x^2 + Omega_y^2) / 2, and the assembled route takes its sums from the Gram moments of
// modes::TorsionTables. With them the tilt is not a polynomial in the coordinates: both routes
// sum over the deployed points. The point route (kinematics.hpp) represents each section's
// disc exactly as two pairs of points at +-b1, +-b2 (unit vectors across the section, tilted
// and twisted) of mass I_p dx / 4, moving with (omega + C W_rel) x b: they carry no first
// moment, so every sum over the material is exact. The assembled route (assembled.hpp) sums
// the disc's energy from its scalar invariants (tiltedSectionSums; on the tape one operation
// per appendage, section_tilt_tape.cpp).
#include <vector>

#include "dynamics/scalar.hpp"
#include "dynamics/section_tilt.hpp"
#include "dynamics/vec3.hpp"
#include "model/appendage_tables.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::dynamics {

/// The torsion strain energy of appendage i at deployed length l [J]:
/// V = 1/2 GJ / l sum_ij (int phi_i' phi_j' dxi) t_i t_j.
template <class S>
S torsionStrainEnergy(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                      const ThetaScalar<S>& length) {
  const model::AppendageCoordinates& c = sc.layout().appendages[i];
  if (c.torsion_count == 0) return S(0.0);
  const modes::TorsionTables& tt = sc.tables(i).torsion;
  const ThetaScalar<S> inv_l = 1.0 / length;
  S energy(0.0);
  for (int m = 0; m < c.torsion_count; ++m) {
    const S& t = q[static_cast<size_t>(c.torsion_offset + m)];
    energy += thetaTimes<S>(0.5 * tt.K_l1(m, m) * inv_l, t * t);  // K_l1 is diagonal
  }
  return energy;
}

/// The twist tau and its rate tau' at deployed point p (stretch = l'/l).
template <class S>
void twistAt(const modes::TorsionTables& tt, size_t p, const std::vector<S>& q,
             const std::vector<S>& qd, int off, const S& stretch, S& tau, S& tau_rate) {
  tau = S(0.0);
  tau_rate = S(0.0);
  const int row = static_cast<int>(p);
  for (int j = 0; j < tt.count; ++j) {
    const size_t k = static_cast<size_t>(off + j);
    tau += tt.shape(row, j) * q[k];
    tau_rate += tt.shape(row, j) * qd[k] + tt.stretch(row, j) * (stretch * q[k]);
  }
}

/// Point route: the sections of appendage i as pairs of points (see the top of this file),
/// given to `visit.point`. C: appendage -> body; omega_frame = omega + C w_rel (body).
template <class S, class Visitor>
void visitSectionRotation(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                          const std::vector<S>& qd, const M3<S>& C, const V3<S>& omega_frame,
                          const S& length, const S& length_rate, Visitor& visit) {
  const model::Appendage& a = sc.appendages()[i];
  if (a.polar_inertia_kgm == 0.0) return;
  using std::cos;
  using std::sin;
  const model::AppendageTables& tab = sc.tables(i);
  const modes::TorsionTables& tt = tab.torsion;
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const int off = coords.torsion_offset;
  const S quarter = (0.25 * a.polar_inertia_kgm) * length;
  const S stretch = length_rate / length;
  using Th = ThetaScalarOf<S>;
  const ThetaScalar<S> inv_l = 1.0 / Th::part(length);
  const ThetaScalar<S> stretch_th = Th::part(length_rate) * inv_l;
  const bool deploying = !a.length.isConstant();
  const bool tilts = coords.modal_count > 0;  // without bending modes t = z_i exactly
  for (size_t p = 0; p < tt.weight.size(); ++p) {
    S tau, tau_rate;
    twistAt(tt, p, q, qd, off, stretch, tau, tau_rate);
    const S ct = cos(tau), st = sin(tau);
    const S m = quarter * tt.weight[p];
    if (!tilts) {
      const V3<S> w = omega_frame + tau_rate * C.col(2);
      for (const V3<S>& b : {ct * C.col(0) + st * C.col(1), ct * C.col(1) - st * C.col(0)}) {
        const V3<S> v = cross(w, b);
        visit.point(m, b, v);
        visit.point(m, scale(-1.0, b), scale(-1.0, v));
      }
      continue;
    }
    // The section tilted with the slope, then twisted about its normal t (section_tilt.hpp).
    const SectionTilt<S> tilt =
        sectionTiltAt(tab, p, q, qd, coords.modal_offset, inv_l, stretch_th, deploying);
    const V3<S> w = omega_frame + C * (tilt.w_tilt + tau_rate * tilt.t);
    const S u[2][2] = {{ct, st}, {-st, ct}};
    for (const auto& uk : u) {
      const V3<S> b = C * tiltVector(tilt.t, uk[0], uk[1]);
      const V3<S> v = cross(w, b);
      visit.point(m, b, v);
      visit.point(m, scale(-1.0, b), scale(-1.0, v));
    }
  }
}

/// What the assembled mass matrix needs of one appendage's sections (assembled route;
/// mass_matrix.hpp's addSections).
struct SectionRotationMass {
  const modes::TorsionTables* tables = nullptr;
  double ip_l = 0.0;  ///< I_p l [kg m^2]; 0: no section inertia
  int offset = 0;     ///< the first twist coordinate
  /// With bending modes the sections tilt with the slope (section_tilt.hpp): the appendage's
  /// tables, its first bending coordinate and its deployed length [m].
  const model::AppendageTables* tilt_tables = nullptr;
  int modal_offset = 0;
  double length_m = 0.0;
};

/// The twist rate tau' at deployed point p (twistAt's, with the stretch l'/l a function of
/// theta alone).
template <class S>
S twistRateAt(const modes::TorsionTables& tt, size_t p, const std::vector<S>& q,
              const std::vector<S>& qd, int off, const ThetaScalar<S>& stretch) {
  S rate(0.0);
  const int row = static_cast<int>(p);
  for (int j = 0; j < tt.count; ++j) {
    const size_t k = static_cast<size_t>(off + j);
    rate += tt.shape(row, j) * qd[k] + tt.stretch(row, j) * thetaTimes<S>(stretch, q[k]);
  }
  return rate;
}

/// twistRateAt for the tape scalar: one recorded operation.
inline TapeScalar twistRateAt(const modes::TorsionTables& tt, size_t p,
                              const std::vector<TapeScalar>& q, const std::vector<TapeScalar>& qd,
                              int off, const Dual<double>& stretch) {
  TapeSum rate;
  const int row = static_cast<int>(p);
  for (int j = 0; j < tt.count; ++j) {
    const size_t k = static_cast<size_t>(off + j);
    rate.add(tt.shape(row, j), qd[k]);
    rate.addScaled(q[k], tt.stretch(row, j) * stretch);
  }
  return rate.result();
}

/// The tilted sections of appendage i by quadrature (the tilt is not a polynomial in the
/// coordinates, so it has no Gram moments), from the quantities of section_tilt.hpp at each
/// deployed point: with W = Omega + w_tilt + tau' t, |t| = 1, w_tilt . t = w_a and
/// |w_tilt|^2 = |t'|^2 + w_a^2 (t' normal to t),
///   (|W|^2 + (W . t)^2) / 2 = |Omega|^2 / 2 + [|t'|^2 + w_a^2 + tau'^2 + 2 Omega . w_tilt
///                             + 2 tau' (Omega . t + w_a) + (Omega . t + w_a + tau')^2] / 2,
///   |t'|^2 = (|s'|^2 - (t . s')^2) / n^2,  Omega . w_tilt = Omega . g / n^2 + w_a Omega . t,
/// and 3/2 (e . t)^2 - 1/2 (e in appendage components): their weighted sums over the points.
template <class S>
void tiltedSectionSums(const model::Spacecraft& sc, size_t i, const std::vector<S>& q,
                       const std::vector<S>& qd, const V3<S>& Omega, const V3<S>& ea,
                       const ThetaScalar<S>& length, const ThetaScalar<S>& stretch, S& kinetic,
                       S& gravity) {
  using std::sqrt;
  const model::AppendageTables& tab = sc.tables(i);
  const modes::TorsionTables& tt = tab.torsion;
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const ThetaScalar<S> inv_l = 1.0 / length;
  const bool deploying = !sc.appendages()[i].length.isConstant();
  S kin(0.0), grav(0.0);
  for (size_t p = 0; p < tt.weight.size(); ++p) {
    S s[2], sd[2];
    slopesAt(tab, p, q, qd, coords.modal_offset, inv_l, stretch, deploying, s, sd);
    const S tau_rate = twistRateAt(tt, p, q, qd, coords.torsion_offset, stretch);
    const S inv_n = 1.0 / sqrt(1.0 + s[0] * s[0] + s[1] * s[1]);
    const S inv_n2 = inv_n * inv_n;
    const S gz = s[0] * sd[1] - s[1] * sd[0];
    const S w_a = -(inv_n2 / (1.0 + inv_n)) * gz;
    const S Ot = inv_n * (Omega.x * s[0] + Omega.y * s[1] + Omega.z);
    const S ts = s[0] * sd[0] + s[1] * sd[1];  // n (t . s')
    const S t_rate2 = inv_n2 * (sd[0] * sd[0] + sd[1] * sd[1] - inv_n2 * (ts * ts));
    const S Og = Omega.y * sd[0] - Omega.x * sd[1] + Omega.z * gz;
    const S Ow = inv_n2 * Og + w_a * Ot;
    const S axial = Ot + w_a + tau_rate;
    const S et = inv_n * (ea.x * s[0] + ea.y * s[1] + ea.z);
    const double w = tt.weight[p];
    kin += (0.5 * w) * (t_rate2 + w_a * w_a + tau_rate * tau_rate + 2.0 * Ow +
                        2.0 * (tau_rate * (Ot + w_a)) + axial * axial);
    grav += w * (1.5 * (et * et) - 0.5);
  }
  kinetic = 0.5 * dot(Omega, Omega) + kin;
  gravity = grav;
}

/// tiltedSectionSums for the tape scalar of the equations of motion (section_tilt_tape.cpp):
/// the same sums, each one recorded operation with the partials written out.
void tiltedSectionSums(const model::Spacecraft& sc, size_t i, const std::vector<TapeScalar>& q,
                       const std::vector<TapeScalar>& qd, const V3<TapeScalar>& Omega,
                       const V3<TapeScalar>& ea, const Dual<double>& length,
                       const Dual<double>& stretch, TapeScalar& kinetic, TapeScalar& gravity);

/// Assembled route: adds the sections of appendage i to the energy sums (`kinetic`, `gravity`,
/// with `e_R`) from the moments; C: appendage -> body, Omega in appendage components. Returns
/// what the mass matrix needs.
template <class S, class Sums>
SectionRotationMass addSectionRotation(const model::Spacecraft& sc, size_t i,
                                       const std::vector<S>& q, const std::vector<S>& qd,
                                       const M3<S>& C, const V3<S>& Omega, const S& length_s,
                                       const S& length_rate_s, Sums& sums) {
  const model::Appendage& a = sc.appendages()[i];
  SectionRotationMass out;
  if (a.polar_inertia_kgm == 0.0) return out;
  const modes::TorsionTables& tt = sc.tables(i).torsion;
  const model::AppendageCoordinates& coords = sc.layout().appendages[i];
  const int off = coords.torsion_offset;
  const int n = tt.count;
  using Th = ThetaScalarOf<S>;
  const ThetaScalar<S> length = Th::part(length_s);
  const ThetaScalar<S> ip_l = a.polar_inertia_kgm * length;
  const ThetaScalar<S> stretch = Th::part(length_rate_s) / length;
  const V3<S> ea = transpose(C) * sums.e_R;
  out.tables = &tt;
  out.ip_l = scalarValue(ip_l);
  out.offset = off;
  if (coords.modal_count > 0) {  // the sections tilt with the slope (section_tilt.hpp)
    S kin, grav;
    tiltedSectionSums(sc, i, q, qd, Omega, ea, length, stretch, kin, grav);
    sums.kinetic += thetaTimes<S>(ip_l, kin);
    sums.gravity += thetaTimes<S>(ip_l, grav);
    out.tilt_tables = &sc.tables(i);
    out.modal_offset = coords.modal_offset;
    out.length_m = scalarValue(length);
    return out;
  }
  // Without bending modes t = z_i: the Gram moments of the twist rate's coefficients on the
  // basis [phi_j, phi_j,xi (1 - xi)].
  thread_local std::vector<S> c;
  c.resize(static_cast<size_t>(2 * n));
  for (int j = 0; j < n; ++j) {
    c[static_cast<size_t>(j)] = qd[static_cast<size_t>(off + j)];
    c[static_cast<size_t>(n + j)] = thetaTimes<S>(stretch, q[static_cast<size_t>(off + j)]);
  }
  S mean_rate(0.0), mean_sq(0.0);
  for (int r = 0; r < 2 * n; ++r) {
    mean_rate += tt.mean(r) * c[static_cast<size_t>(r)];
    S row(0.0);
    for (int k = 0; k < 2 * n; ++k) row += tt.gram(r, k) * c[static_cast<size_t>(k)];
    mean_sq += c[static_cast<size_t>(r)] * row;
  }
  const S kin = 0.5 * (Omega.x * Omega.x + Omega.y * Omega.y) + Omega.z * Omega.z +
                2.0 * (Omega.z * mean_rate) + mean_sq;
  sums.kinetic += thetaTimes<S>(ip_l, kin);
  sums.gravity += thetaTimes<S>(ip_l, 1.0 - 1.5 * (ea.x * ea.x + ea.y * ea.y));
  return out;
}

}  // namespace dsdsa::dynamics
