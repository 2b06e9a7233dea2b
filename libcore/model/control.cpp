#include "model/control.hpp"

#include <cmath>

#include "model/checks.hpp"

namespace dsdsa::model {

std::string controlLawName(ControlLaw law) {
  switch (law) {
    case ControlLaw::Pd:
      return "pd";
    case ControlLaw::Lqr:
      return "lqr";
    case ControlLaw::ComputedTorque:
      return "computed-torque";
  }
  return "?";
}

void validateControl(const ControlSpec& c, int dof) {
  if (c.law != ControlLaw::Lqr) {
    requirePositive("control.natural_frequency_cycles_per_orbit",
                    c.natural_frequency_cycles_per_orbit, "cycles per orbit");
    requireNonNegative("control.damping_ratio", c.damping_ratio, "");
  } else {
    requireNonNegative("control.q_angle", c.q_angle, "per rad^2");
    requireNonNegative("control.q_rate", c.q_rate, "per rad^2");
    requirePositive("control.r_torque", c.r_torque, "per (N m)^2");
    requireNonNegative("control.q_modal", c.q_modal, "per m^2");
    if (c.lqr_gain.size() != 0 &&
        (c.lqr_gain.rows() != 3 || c.lqr_gain.cols() != 2 * dof ||
         c.lqr_reference_state.size() != 2 * dof || !c.lqr_gain.allFinite()))
      fail("control.lqr_gain", "must be 3 x " + std::to_string(2 * dof) +
                                   " and finite, with a reference state of " +
                                   std::to_string(2 * dof) + " entries");
  }
  if (!(c.max_torque_nm > 0.0) || std::isnan(c.max_torque_nm))
    fail("control.max_torque_nm",
         num(c.max_torque_nm) + " N m is not allowed (must be > 0; absent: no saturation)");
  const char* keys[3] = {"control.yaw_deg", "control.roll_deg", "control.pitch_deg"};
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(c.reference_rad[i]) || std::abs(c.reference_rad[i]) > M_PI)
      fail(keys[i], num(c.reference_rad[i] * 180.0 / M_PI) +
                        " deg is not allowed (must be finite, within +-180 deg)");
  if (std::abs(std::cos(c.reference_rad[1])) < 1e-3)
    fail(keys[1], num(c.reference_rad[1] * 180.0 / M_PI) +
                      " deg is not allowed (must be away from +-90 deg, the Bryant singularity)");
}

}  // namespace dsdsa::model
