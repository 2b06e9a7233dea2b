#include "io/control_reader.hpp"

#include <cmath>
#include <limits>

#include "model/units.hpp"

namespace dsdsa::io {
namespace {

const std::vector<std::string> kLaws = {"pd", "lqr", "computed-torque"};
const std::vector<std::string> kShapingKeys = {"natural_frequency_cycles_per_orbit",
                                               "damping_ratio"};
const std::vector<std::string> kLqrKeys = {"q_angle", "q_rate", "r_torque", "q_modal"};

}  // namespace

model::ControlSpec readControl(const Section& s) {
  std::vector<std::string> allowed = {"law", "max_torque_nm", "yaw_deg", "roll_deg", "pitch_deg"};
  allowed.insert(allowed.end(), kShapingKeys.begin(), kShapingKeys.end());
  allowed.insert(allowed.end(), kLqrKeys.begin(), kLqrKeys.end());
  s.allow(allowed);
  model::ControlSpec c;
  const std::string law = s.choice("law", kLaws);
  c.law = law == "pd"    ? model::ControlLaw::Pd
          : law == "lqr" ? model::ControlLaw::Lqr
                         : model::ControlLaw::ComputedTorque;
  // Each law's own keys; another law's key is an error that says which law uses it.
  const bool lqr = c.law == model::ControlLaw::Lqr;
  for (const std::string& k : lqr ? kShapingKeys : kLqrKeys)
    if (s.has(k))
      s.fail(k, std::string("is a key of ") +
                    (lqr ? "law = \"pd\" and \"computed-torque\"" : "law = \"lqr\"") +
                    " (this table has law = \"" + law + "\")");
  if (lqr) {
    c.q_angle = s.number("q_angle");
    c.q_rate = s.number("q_rate");
    c.r_torque = s.number("r_torque");
    c.q_modal = s.number("q_modal", 0.0);
  } else {
    c.natural_frequency_cycles_per_orbit = s.number("natural_frequency_cycles_per_orbit");
    c.damping_ratio = s.number("damping_ratio");
  }
  c.max_torque_nm = s.number("max_torque_nm", std::numeric_limits<double>::infinity());
  c.reference_rad = {s.number("yaw_deg", 0.0) * model::kDeg,
                     s.number("roll_deg", 0.0) * model::kDeg,
                     s.number("pitch_deg", 0.0) * model::kDeg};
  return c;
}

}  // namespace dsdsa::io
