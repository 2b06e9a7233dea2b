// Planar single-beam slew problem of thesis Chapter 5; derivation in docs/butenin.md.
#include "analysis/planar_slew.hpp"

#include <cmath>
#include <sstream>

#include "dsdsa_error.hpp"
#include "model/appendage_tables.hpp"
#include "model/units.hpp"
#include "modes/mode_shapes.hpp"
#include "number_text.hpp"

namespace dsdsa::analysis {

namespace {

using model::kDeg;
/// Tolerance on "this entry is exactly the planar configuration" (orientation matrix
/// entries, hinge components): round-off of a file's degrees-to-radians conversions.
constexpr double kGeometryTol = 1e-9;

[[noreturn]] void refuse(const std::string& what) {
  throw InputError(
      "dsdsa-butenin applies to the planar single-beam slew of thesis Chapter 5 only: " + what);
}

}  // namespace

PlanarSlewParameters chapter5Case(int k) {
  PlanarSlewParameters p;  // Case 1: eps_m .02, Dth 10, eps_l 3, Da 30, r_s 60, a0 0
  // u(0) = 0.1 of Cases 2, 4-8 is the thesis' U(0) = 2 u1_x1 / l (PlanarSlewParameters::u0).
  const double psi57 = 5.7 * kDeg;
  switch (k) {
    case 1:
      break;
    case 2:
      p.psi0_rad = psi57, p.u0 = 0.1;
      break;
    case 3:
      p.dtheta_rad = 5 * kDeg, p.eps_l = 2, p.r_s = 120;
      break;
    case 4:
      p.dtheta_rad = 5 * kDeg, p.eps_l = 2, p.r_s = 120, p.psi0_rad = psi57, p.u0 = 0.1;
      break;
    case 5:
      p.psi0_rad = psi57, p.u0 = 0.1, p.eps_l = 5;
      break;
    case 6:
      p.u0 = 0.1, p.alpha0_rad = 60 * kDeg;
      break;
    case 7:
      p.psi0_rad = psi57, p.u0 = 0.1, p.dalpha_rad = 45 * kDeg;
      break;
    case 8:
      p.dtheta_rad = 5 * kDeg, p.psi0_rad = psi57, p.u0 = 0.1;
      break;
    default:
      throw InputError("Chapter 5 case " + std::to_string(k) + ": expected 1 to 8");
  }
  return p;
}

model::SpacecraftDescription planarSlewDescription(const PlanarSlewParameters& p) {
  if (!(p.eps_m > 0) || !(p.eps_l > 0) || !(p.r_s > 0) || !(p.dtheta_rad > 0))
    throw InputError("planar slew parameters: eps_m, eps_l, r_s and dtheta must be > 0");
  const double L = 1.0, m0 = 1.0, period = 5400.0;
  const double n = 2 * M_PI / period;
  model::SpacecraftDescription d;
  d.body.mass_kg = m0;
  d.body.J_body_kgm2 = p.J_ratio * m0 * L * L;
  d.body.length_m = L;
  d.orbit.eccentricity = 0.0;
  d.orbit.period_s = period;
  model::Appendage a;
  a.name = "beam";
  a.kind = model::AppendageKind::Beam;
  a.mass_kg = p.eps_m * m0;
  a.length_m = p.eps_l * L;
  const double k1 = modes::cantileverRoot(1);
  // r_s = sqrt(EI k1^4 / (m1 l^3)) / n  (docs/model.md section 5, Ch. 5).
  a.ei_x_nm2 = p.r_s * p.r_s * n * n * a.mass_kg * std::pow(a.length_m, 3) / std::pow(k1, 4);
  a.ei_y_nm2 = a.ei_x_nm2;
  a.hinge_body_m = {L, 0, 0};
  Eigen::Matrix3d C;  // columns: x_i = +y0, y_i = +z0, z_i = +x0
  C << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  a.nominal_orientation = C;
  a.modes_x = 1;
  a.modes_y = 0;
  a.slew[1].mode = model::AxisMode::Prescribed;
  a.slew[1].profile =
      model::Profile::sinusoidal(p.alpha0_rad, p.alpha0_rad + p.dalpha_rad, 0.0, p.dtheta_rad / n);
  a.length = model::Profile::constant(a.length_m);
  a.geometric_stiffening = false;  // the thesis' model (docs/model.md section 2.3)
  d.appendages.push_back(a);
  return d;
}

model::State planarSlewInitialState(const model::Spacecraft& sc, const PlanarSlewParameters& p) {
  const PlanarSlew ps(sc);
  model::State s;
  s.theta = sc.orbit().initial_true_anomaly_rad;
  s.q = Eigen::VectorXd::Zero(sc.dof());
  s.qd = Eigen::VectorXd::Zero(sc.dof());
  s.q[ps.pitch_index] = p.psi0_rad;
  s.qd[ps.pitch_index] = p.psi_rate0;
  s.q[ps.u_index] = 0.5 * p.u0 * ps.l;  // U = 2 u1_x1 / l (thesis' printed U)
  s.qd[ps.u_index] = 0.5 * p.u_rate0 * ps.l;
  return s;
}

PlanarSlewParameters planarSlewParameters(const PlanarSlew& p, const model::State& s) {
  PlanarSlewParameters r;
  r.eps_m = p.m1 / p.m0;
  r.eps_l = p.l / p.L;
  r.J_ratio = Eigen::Vector3d(p.J01, p.J02, p.J03) / (p.m0 * p.L * p.L);
  r.r_s = std::sqrt(p.kappa / (p.m1 * p.a3));  // kappa = r_s^2 m1 int phi^2
  r.dalpha_rad = p.alpha1 - p.alpha0;
  r.dtheta_rad = p.slew_duration;
  r.alpha0_rad = p.alpha0;
  r.psi0_rad = s.q[p.pitch_index];
  r.psi_rate0 = s.qd[p.pitch_index];
  r.u0 = 2 * s.q[p.u_index] / p.l;  // U = 2 u1_x1 / l
  r.u_rate0 = 2 * s.qd[p.u_index] / p.l;
  return r;
}

PlanarSlew::PlanarSlew(const model::Spacecraft& sc) {
  const model::SpacecraftDescription& d = sc.description();
  if (d.appendages.size() != 1)
    refuse("it has " + std::to_string(d.appendages.size()) +
           " appendages, expected exactly one beam");
  const model::Appendage& a = d.appendages[0];
  if (a.kind != model::AppendageKind::Beam)
    refuse("appendage '" + a.name + "' is a plate, expected a beam");
  if (d.orbit.eccentricity != 0.0) {
    refuse("orbit eccentricity " + numberText(d.orbit.eccentricity) +
           ", expected a circular orbit (0)");
  }
  if (!d.gravity_gradient) refuse("gravity gradient is off; the method assumes it");
  if (d.generalized_force) refuse("a generalized force is given; the method assumes none");
  if (d.control) refuse("a [control] table is given; the method assumes no torque");
  if (!a.damping_ratio.empty()) refuse("the beam has a damping_ratio; the method assumes none");
  if (!d.body.reference_orientation.isIdentity(kGeometryTol))
    refuse("the central body has a reference orientation; expected the nominal (identity)");
  const Eigen::Vector3d& h = a.hinge_body_m;
  if (!(h.x() > 0) || std::abs(h.y()) > kGeometryTol || std::abs(h.z()) > kGeometryTol)
    refuse("the hinge must lie on +x0 (L, 0, 0) with L > 0");
  if (a.translation) refuse("the hinge is translated ([appendage.translation]); it must be fixed");
  Eigen::Matrix3d C;
  C << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  if (!a.nominal_orientation.isApprox(C, kGeometryTol) &&
      (a.nominal_orientation - C).cwiseAbs().maxCoeff() > kGeometryTol)
    refuse(
        "the beam frame must be z_i = +x0, x_i = +y0, y_i = +z0 (in-plane deflection, slew about "
        "the orbit normal)");
  if (a.modes_x != 1 || a.modes_y != 0)
    refuse("the beam must have exactly one in-plane mode (modes_x = 1, modes_y = 0)");
  if (a.geometric_stiffening)
    refuse(
        "the beam has geometric_stiffening = true; the Chapter 5 equations are the thesis' "
        "model without it (set geometric_stiffening = false, docs/model.md section 2.3)");
  if (!a.length.isConstant() || std::abs(a.length.value0 - a.length_m) > kGeometryTol * a.length_m)
    refuse("the beam must be fully deployed with a constant length (no deployment)");
  for (int k : {0, 2}) {
    const model::SlewAxis& ax = a.slew[k];
    if (ax.mode != model::AxisMode::Held || ax.profile.value0 != 0.0)
      refuse(std::string("slew about ") + (k == 0 ? "x_i" : "z_i") +
             " is out of the orbit plane; only the slew about y_i (parallel to z0) is allowed");
  }
  const model::SlewAxis& ax = a.slew[1];
  if (ax.mode == model::AxisMode::Free)
    refuse("the slew about y_i is free; it must be prescribed or held");
  const double n = sc.meanMotion();
  theta_initial = d.orbit.initial_true_anomaly_rad;
  period_s = d.orbit.period_s;
  if (ax.mode == model::AxisMode::Held || ax.profile.isConstant()) {
    alpha0 = alpha1 = ax.profile.value0;
  } else if (ax.profile.kind == model::ProfileKind::Sinusoidal) {
    alpha0 = ax.profile.value0;
    alpha1 = ax.profile.value1;
    slew_begin = theta_initial + n * ax.profile.start_s;
    slew_duration = n * ax.profile.duration_s;
  } else {
    refuse("the slew about y_i must be sinusoidal (docs/model.md section 4)");
  }

  J01 = d.body.J_body_kgm2[0];
  J02 = d.body.J_body_kgm2[1];
  J03 = d.body.J_body_kgm2[2];
  m0 = d.body.mass_kg;
  m1 = a.mass_kg;
  L = h.x();
  l = a.length_m;
  mu = m0 / (m0 + m1);
  eps = m1 / (m0 + m1);
  const model::AppendageTables& t = sc.tables(0);
  c1 = c2 = a1 = a2 = a3 = 0;
  for (size_t p = 0; p < t.xi.size(); ++p) {
    const double w = t.mass_frac[p], xi = t.xi[p], phi = t.shape(p, 0);
    c1 += w * xi;
    c2 += w * xi * xi;
    a1 += w * phi;
    a2 += w * xi * phi;
    a3 += w * phi * phi;
  }
  B2 = c2 - eps * c1 * c1;
  Bx = a2 - eps * c1 * a1;
  Bu = a3 - eps * a1 * a1;
  kappa = (t.K_l3(0, 0) / (l * l * l) + t.K_l1(0, 0) / l + t.K_lm1(0, 0) * l) / (n * n);
  const model::AppendageCoordinates& co = sc.layout().appendages[0];
  u_index = co.modal_offset;
  pitch_index = 2;
}

Eigen::Vector3d PlanarSlew::alpha(double theta) const {
  if (slew_duration <= 0 || theta <= slew_begin) return {alpha0, 0, 0};
  if (theta >= slew_begin + slew_duration) return {alpha1, 0, 0};
  const double tau = (theta - slew_begin) / slew_duration, w = 2 * M_PI / slew_duration;
  const double s = (alpha1 - alpha0) / slew_duration;
  return {alpha0 + (alpha1 - alpha0) * (tau - std::sin(2 * M_PI * tau) / (2 * M_PI)),
          s * (1 - std::cos(2 * M_PI * tau)), s * w * std::sin(2 * M_PI * tau)};
}

Eigen::Matrix2d PlanarSlew::massMatrix(double al, double u) const {
  const double Sa = std::sin(al), Ca = std::cos(al);
  const double trS =
      mu * L * L + B2 * l * l + Bu * u * u + 2 * mu * L * l * c1 * Ca - 2 * mu * L * a1 * u * Sa;
  Eigen::Matrix2d M;
  M(0, 0) = J03 + m1 * trS;
  M(0, 1) = M(1, 0) = m1 * (mu * L * a1 * Ca + Bx * l);
  M(1, 1) = m1 * Bu;
  return M;
}

Eigen::Vector2d PlanarSlew::residual(const Eigen::Vector3d& a, const Eigen::Vector2d& q,
                                     const Eigen::Vector2d& qd, const Eigen::Vector2d& qdd) const {
  const double al = a[0], ad = a[1], add = a[2];
  const double psi = q[0], u = q[1], psid = qd[0], ud = qd[1];
  const double Sa = std::sin(al), Ca = std::cos(al);
  const double beta = al + psi, Om = 1 + psid;
  const double LL = mu * L * l * c1, La = mu * L * a1;
  const Eigen::Matrix2d M = massMatrix(al, u);
  const double Ib = B2 * l * l + Bu * u * u + LL * Ca - La * u * Sa;
  const double dtrS = 2 * Bu * u * ud - 2 * LL * Sa * ad - 2 * La * (ud * Sa + u * Ca * ad);
  const double dIb = 2 * Bu * u * ud - LL * Sa * ad - La * (ud * Sa + u * Ca * ad);
  const double dM12 = -m1 * La * Sa * ad;
  // Gravity-gradient pitch moment Q_psi = -dV_g/dpsi (MacCullagh; docs/butenin.md).
  const double Qpsi =
      -1.5 * (J02 - J01) * std::sin(2 * psi) +
      1.5 * m1 *
          (-mu * L * L * std::sin(2 * psi) - (B2 * l * l - Bu * u * u) * std::sin(2 * beta) -
           2 * LL * std::sin(psi + beta) - 2 * La * u * std::cos(psi + beta) -
           2 * Bx * l * u * std::cos(2 * beta));
  Eigen::Vector2d E;
  E[0] = M(0, 0) * qdd[0] + M(0, 1) * qdd[1] + Om * m1 * dtrS + m1 * (add * Ib + ad * dIb) +
         ud * dM12 - Qpsi;
  const double sb = std::sin(beta);
  E[1] = M(1, 0) * qdd[0] + M(1, 1) * qdd[1] + m1 * l * Bx * add + kappa * u -
         m1 * Bu * u * ((Om + ad) * (Om + ad) - 1) + m1 * La * Sa * (Om * Om - 1) -
         3 * m1 * Bu * u * sb * sb + 3 * m1 * La * std::cos(psi) * sb +
         1.5 * m1 * Bx * l * std::sin(2 * beta);
  return E;
}

double PlanarSlew::averagedPitchMoment(double psi, double s1, double c1a, double s2,
                                       double c2a) const {
  // <sin(k alpha + 2 psi)> = <sin k alpha> cos 2psi + <cos k alpha> sin 2psi.
  const double sin2a2p = s2 * std::cos(2 * psi) + c2a * std::sin(2 * psi);
  const double sina2p = s1 * std::cos(2 * psi) + c1a * std::sin(2 * psi);
  return -1.5 * (J02 - J01 + m1 * mu * L * L) * std::sin(2 * psi) -
         1.5 * m1 * B2 * l * l * sin2a2p - 3 * m1 * mu * L * l * c1 * sina2p;
}

}  // namespace dsdsa::analysis
