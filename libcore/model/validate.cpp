// Validation of a spacecraft description: every nonphysical or inconsistent input is
// rejected with the quantity named and the allowed range. Nothing is clamped.
#include <cmath>
#include <sstream>

#include "model/spacecraft.hpp"

namespace dsdsa::model {
namespace {

constexpr double kOrthonormalTol = 1e-9;  // rotation matrices typed with ~12 digits
constexpr int kMaxModeIndex = 30;         // beyond this the shapes are not tabulated

[[noreturn]] void fail(const std::string& what, const std::string& msg) {
  throw InputError(what + ": " + msg);
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void requirePositive(const std::string& what, double v, const std::string& unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    fail(what, num(v) + " " + unit + " is not allowed (must be > 0)");
}

void requireNonNegative(const std::string& what, double v, const std::string& unit) {
  if (!(v >= 0.0) || !std::isfinite(v))
    fail(what, num(v) + " " + unit + " is not allowed (must be >= 0)");
}

void requireRotation(const std::string& what, const Eigen::Matrix3d& C) {
  if (!C.allFinite()) fail(what, "has a non-finite entry");
  const double err = (C * C.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (err > kOrthonormalTol)
    fail(what, "is not orthonormal (|C C^T - I| = " + num(err) + ", allowed <= 1e-9)");
  if (C.determinant() < 0)
    fail(what, "is a reflection (det = -1); a rotation is required (det = +1)");
}

void validateBody(const CentralBody& b) {
  requirePositive("central_body.mass_kg", b.mass_kg, "kg");
  const char* names[3] = {"central_body.j1_kgm2", "central_body.j2_kgm2", "central_body.j3_kgm2"};
  for (int i = 0; i < 3; ++i) requirePositive(names[i], b.J_body_kgm2[i], "kg m^2");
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

void validateAppendage(const Appendage& a, const std::string& p) {
  const bool plate = a.kind == AppendageKind::Plate;
  requirePositive(p + ".mass_kg", a.mass_kg, "kg");
  requirePositive(p + ".length_m", a.length_m, "m");
  if (plate) requirePositive(p + ".width_m", a.width_m, "m");
  if (!a.hinge_body_m.allFinite()) fail(p + ".hinge_m", "has a non-finite component");
  requireRotation(p + ".orientation", a.nominal_orientation);

  if (plate) {
    if (a.modes_x != 0 || a.modes_y != 0)
      fail(p + ".modes_x", "a plate deflects only normal to its plane; give plate_modes instead");
    for (const PlateMode& m : a.plate_modes) {
      if (m.j < 1 || m.j > kMaxModeIndex)
        fail(p + ".plate_modes", "unknown mode: cantilever index " + std::to_string(m.j) +
                                     " (allowed 1.." + std::to_string(kMaxModeIndex) + ")");
      if (m.k < 0 || m.k > kMaxModeIndex)
        fail(p + ".plate_modes", "unknown mode: free-free index " + std::to_string(m.k) +
                                     " (allowed 0.." + std::to_string(kMaxModeIndex) + ")");
    }
    if (!a.plate_modes.empty()) requirePositive(p + ".d_nm", a.d_nm, "N m");
    if (!(a.poisson > -1.0 && a.poisson < 0.5))
      fail(p + ".poisson", num(a.poisson) + " is not allowed (must be in (-1, 0.5))");
  } else {
    if (!a.plate_modes.empty()) fail(p + ".plate_modes", "a beam takes modes_x and modes_y");
    if (a.planform != Planform::Rectangle) fail(p + ".planform", "only a plate has a planform");
    for (auto [n, key] : {std::pair{a.modes_x, ".modes_x"}, std::pair{a.modes_y, ".modes_y"}})
      if (n < 0 || n > kMaxModeIndex)
        fail(p + key, "unknown mode count " + std::to_string(n) + " (allowed 0.." +
                          std::to_string(kMaxModeIndex) + ")");
    if (a.modes_x > 0) requirePositive(p + ".ei_x_nm2", a.ei_x_nm2, "N m^2");
    if (a.modes_y > 0) requirePositive(p + ".ei_y_nm2", a.ei_y_nm2, "N m^2");
  }

  // Deployed length: positive, never beyond the full length.
  const Profile& L = a.length;
  L.validate(p + ".deployment");
  if (L.kind == ProfileKind::Rotation)
    fail(p + ".deployment", "a length cannot follow a rotation profile");
  if (!(L.minValue(0) > 0.0))
    fail(p + ".deployment",
         "deployed length " + num(L.minValue(0)) + " m is not allowed (must be > 0)");
  if (L.maxValue(0) > a.length_m * (1.0 + 1e-12))
    fail(p + ".deployment",
         "deployed length " + num(L.maxValue(0)) +
             " m is beyond the full length (allowed <= length_m = " + num(a.length_m) + " m)");
  if (plate && a.planform == Planform::Diamond && !L.isConstant())
    fail(p + ".deployment",
         "deployment of a diamond planform is not modelled (use a constant length)");

  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const SlewAxis& s = a.slew[k];
    const std::string what = p + ".slew_" + axis[k];
    s.profile.validate(what);
    if (s.mode != AxisMode::Prescribed && !s.profile.isConstant())
      fail(what, "only a prescribed axis may have a maneuver profile (this one is held or free)");
  }
}

}  // namespace

void validate(const SpacecraftDescription& d) {
  validateBody(d.body);
  for (size_t i = 0; i < d.appendages.size(); ++i)
    validateAppendage(d.appendages[i], "appendage[" + std::to_string(i + 1) + "]");
  const double e = d.orbit.eccentricity;
  if (!(e >= 0.0 && e < 1.0))
    fail("orbit.eccentricity", num(e) + " is not allowed (must be in [0, 1))");
  requirePositive("orbit.period_min", d.orbit.period_s / 60.0, "min");
  if (!std::isfinite(d.orbit.initial_true_anomaly_rad))
    fail("orbit.true_anomaly_deg", "must be finite");
}

}  // namespace dsdsa::model
