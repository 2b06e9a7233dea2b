// Validation of a spacecraft description: every nonphysical or inconsistent input is
// rejected with the quantity named and the allowed range. Nothing is clamped. The checks
// of each appendage kind's own keys are in its file (model/kinds/); every key a kind
// declares is range-checked here whether or not the model uses it.
#include <cmath>

#include "model/appendage_kind.hpp"
#include "model/checks.hpp"
#include "model/limits.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::model {
namespace {

constexpr double kOrthonormalTol = 1e-9;  // rotation matrices typed with ~12 digits
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The limits (model/limits.hpp) beyond which the mass matrix could overflow.
constexpr KeyRange kMassLimit{-kInf, kMaxMass_kg, false, true};
constexpr KeyRange kInertiaLimit{-kInf, kMaxInertia_kgm2, false, true};

void requireRotation(const std::string& what, const Eigen::Matrix3d& C) {
  if (!C.allFinite()) fail(what, "has a non-finite entry");
  const double err = (C * C.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > kOrthonormalTol)
    fail(what, "is not orthonormal (|C C^T - I| = " + num(err) + ", allowed <= 1e-9)");
  if (C.determinant() < 0)
    fail(what, "is a reflection (det = -1); a rotation is required (det = +1)");
}

void requireAngle(const std::string& what, double v_rad) {
  if (!std::isfinite(v_rad) || std::abs(v_rad) > kMaxAngle_rad)
    fail(what, num(toDeg(v_rad)) + " deg is not allowed (must be finite, within +-" +
                   num(toDeg(kMaxAngle_rad)) + " deg)");
}

void validateBody(const CentralBody& b) {
  requirePositive("central_body.mass_kg", b.mass_kg, "kg");
  requireInRange("central_body.mass_kg", b.mass_kg, "kg", kMassLimit);
  const char* names[3] = {"central_body.j1_kgm2", "central_body.j2_kgm2", "central_body.j3_kgm2"};
  for (int i = 0; i < 3; ++i) {
    requirePositive(names[i], b.J_body_kgm2[i], "kg m^2");
    requireInRange(names[i], b.J_body_kgm2[i], "kg m^2", kInertiaLimit);
  }
  const Eigen::Vector3d& J = b.J_body_kgm2;
  for (int i = 0; i < 3; ++i) {
    const double others = J[(i + 1) % 3] + J[(i + 2) % 3];
    if (J[i] > others * (1.0 + 1e-12))
      fail(names[i],
           num(J[i]) +
               " kg m^2 violates the triangle inequality of principal moments (must be <= " +
               num(others) + ", the sum of the other two)");
  }
  requireNonNegative("central_body.length_m", b.length_m, "m");
  requireRotation("central_body.reference_orientation", b.reference_orientation);
}

/// Every number key the kind declares, within its range (ParameterKey::range).
void validateKindKeys(const AppendageKindModel& kind, const Appendage& a, const std::string& p) {
  for (const ParameterKey& k : kind.keys())
    if (const auto* field = std::get_if<double Appendage::*>(&k.field))
      requireInRange(p + "." + k.name, a.*(*field), k.unit, k.range);
}

/// Deployed length: at least kMinDeployedFraction of the full length, never beyond it.
void validateDeployment(const Appendage& a, const std::string& p) {
  const Profile& L = a.length;
  L.validate(p + ".deployment");
  if (L.kind == ProfileKind::Rotation || L.kind == ProfileKind::SpinUp)
    fail(p + ".deployment", "a length cannot follow a rotation or spin-up profile");
  if (!(L.minValue(0) > 0.0))
    fail(p + ".deployment",
         "deployed length " + num(L.minValue(0)) + " m is not allowed (must be > 0)");
  if (L.minValue(0) < kMinDeployedFraction * a.length_m)
    fail(p + ".deployment", "deployed length " + num(L.minValue(0)) +
                                " m is too short (must be >= " + num(100 * kMinDeployedFraction) +
                                "% of length_m, " + num(kMinDeployedFraction * a.length_m) + " m)");
  requirePeakRate(p + ".deployment", L, kMaxLengthRate_m_s, 1.0, "m/s");
  if (L.maxValue(0) > a.length_m * (1.0 + 1e-12))
    fail(p + ".deployment",
         "deployed length " + num(L.maxValue(0)) +
             " m is beyond the full length (allowed <= length_m = " + num(a.length_m) + " m)");
}

/// A hinge spring and damper (docs/model.md section 4): non-negative, on a free slew only.
void validateHingeSpring(const SlewAxis& s, const std::string& what) {
  requireNonNegative(what + ".stiffness_nm_per_rad", s.stiffness_nm_per_rad, "N m/rad");
  requireNonNegative(what + ".damping_nms_per_rad", s.damping_nms_per_rad, "N m s/rad");
  requireAngle(what + ".rest_deg", s.rest_rad);
  const bool has =
      s.stiffness_nm_per_rad != 0.0 || s.damping_nms_per_rad != 0.0 || s.rest_rad != 0.0;
  if (has && s.mode != AxisMode::Free)
    fail(what, "only a free slew may carry a hinge spring or damper (this one is " +
                   std::string(s.mode == AxisMode::Held ? "held" : "prescribed") + ")");
}

/// Slew profiles: constant unless prescribed, angles of plausible size.
void validateSlews(const Appendage& a, const std::string& p) {
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const SlewAxis& s = a.slew[k];
    const std::string what = p + ".slew_" + axis[k];
    s.profile.validate(what);
    if (s.mode != AxisMode::Prescribed && !s.profile.isConstant())
      fail(what, "only a prescribed axis may have a maneuver profile (this one is held or free)");
    for (double v : {s.profile.value0, s.profile.value1}) requireAngle(what, v);
    requirePeakRate(what, s.profile, kMaxAngleRate_rad_s, kDeg, "deg/s");
    validateHingeSpring(s, what);
  }
}

/// Modal damping ratios: none, or one per mode, each finite and >= 0.
void validateDamping(const Appendage& a, const AppendageKindModel& kind, const std::string& p) {
  if (a.damping_ratio.empty()) return;
  const size_t modes = kind.modes(a).size();
  if (a.damping_ratio.size() != modes)
    fail(p + ".damping_ratio", "has " + std::to_string(a.damping_ratio.size()) +
                                   " entries; the appendage has " + std::to_string(modes) +
                                   " modes (give one number, or one per mode)");
  for (double z : a.damping_ratio) requireNonNegative(p + ".damping_ratio", z, "");
}

void validateAppendage(const Appendage& a, const std::string& p) {
  requirePositive(p + ".mass_kg", a.mass_kg, "kg");
  requireInRange(p + ".mass_kg", a.mass_kg, "kg", kMassLimit);
  requirePositive(p + ".length_m", a.length_m, "m");
  requireInRange(p + ".length_m", a.length_m, "m",
                 KeyRange{kMinAppendageLength_m, kMaxLength_m, true, true});
  if (!a.hinge_body_m.allFinite() || a.hinge_body_m.cwiseAbs().maxCoeff() > kMaxLength_m)
    fail(p + ".hinge_m", "has a non-finite component or one beyond " + num(kMaxLength_m) + " m");
  requireRotation(p + ".orientation", a.nominal_orientation);
  const AppendageKindModel& kind = kindModelOf(a, p);
  validateKindKeys(kind, a, p);
  kind.validate(a, p);
  validateDeployment(a, p);
  validateSlews(a, p);
  validateTranslation(a, p);
  validateDamping(a, kind, p);
}

}  // namespace

void validate(const SpacecraftDescription& d) {
  validateBody(d.body);
  for (size_t i = 0; i < d.appendages.size(); ++i)
    validateAppendage(d.appendages[i], "appendage[" + std::to_string(i + 1) + "]");
  const double e = d.orbit.eccentricity;
  if (!(e >= 0.0 && e <= kMaxEccentricity))
    fail("orbit.eccentricity",
         num(e) + " is not allowed (must be in [0, " + num(kMaxEccentricity) +
             "]: closer to a parabola, Kepler's equation no longer gives the true anomaly of a "
             "time to 1e-10 rad)");
  requirePositive("orbit.period_min", d.orbit.period_s / 60.0, "min");
  requireAngle("orbit.true_anomaly_deg", d.orbit.initial_true_anomaly_rad);
  if (d.control) {
    int dof = 3;
    for (const Appendage& a : d.appendages) {
      for (const SlewAxis& s : a.slew) dof += s.mode == AxisMode::Free ? 1 : 0;
      dof += static_cast<int>(kindModelOf(a, "appendage").modes(a).size());
    }
    validateControl(*d.control, dof);
    const double hz = d.control->natural_frequency_cycles_per_orbit / d.orbit.period_s;
    if (d.control->law != ControlLaw::Lqr && hz > kMaxControlFrequency_hz)
      fail("control.natural_frequency_cycles_per_orbit",
           num(d.control->natural_frequency_cycles_per_orbit) + " cycles per orbit (" + num(hz) +
               " Hz) is not allowed (must be <= " + num(kMaxControlFrequency_hz) +
               " Hz, " + num(kMaxControlFrequency_hz * d.orbit.period_s) +
               " cycles per orbit: beyond any attitude actuator and any run time)");
  }
}

}  // namespace dsdsa::model
