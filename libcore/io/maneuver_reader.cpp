#include "io/maneuver_reader.hpp"

#include "model/units.hpp"

namespace dsdsa::io {

using model::kDeg;
using model::kMin;

model::SlewAxis readSlew(const Section& s) {
  const std::string mode = s.choice("mode", {"held", "free", "prescribed"});
  model::SlewAxis ax;
  if (mode == "held") {
    s.allow({"mode", "angle_deg"});
    ax.mode = model::AxisMode::Held;
    ax.profile = model::Profile::constant(s.number("angle_deg", 0.0) * kDeg);
    return ax;
  }
  if (mode == "free") {
    // docs/model.md section 4: an optional torsional spring and damper at the hinge.
    s.allow({"mode", "stiffness_nm_per_rad", "damping_nms_per_rad", "rest_deg"});
    ax.mode = model::AxisMode::Free;
    ax.stiffness_nm_per_rad = s.number("stiffness_nm_per_rad", 0.0);
    ax.damping_nms_per_rad = s.number("damping_nms_per_rad", 0.0);
    ax.rest_rad = s.number("rest_deg", 0.0) * kDeg;
    return ax;
  }
  ax.mode = model::AxisMode::Prescribed;
  const std::string profile =
      s.choice("profile", {"sinusoidal", "constant_rate", "rotation", "spin_up"});
  const bool failed = s.boolean("failed", false);
  if (profile == "rotation") {
    s.allow({"mode", "profile", "from_deg", "rate_deg_per_min", "start_min", "failed"});
    const double v0 = s.number("from_deg", 0.0) * kDeg;
    ax.profile = failed ? model::Profile::constant(0.0)
                        : model::Profile::rotation(v0, s.number("rate_deg_per_min") * kDeg / kMin,
                                                   s.number("start_min", 0.0) * kMin);
    return ax;
  }
  if (profile == "spin_up") {
    // docs/model.md section 4: the rate ramps from 0 to rate_deg_per_min over duration_min.
    s.allow(
        {"mode", "profile", "from_deg", "rate_deg_per_min", "start_min", "duration_min", "failed"});
    const double v0 = s.number("from_deg", 0.0) * kDeg;
    const double rate = s.number("rate_deg_per_min") * kDeg / kMin;
    const double t0 = s.number("start_min", 0.0) * kMin, T = s.number("duration_min") * kMin;
    ax.profile = failed ? model::Profile::constant(0.0) : model::Profile::spinUp(v0, rate, t0, T);
    return ax;
  }
  s.allow({"mode", "profile", "from_deg", "to_deg", "start_min", "duration_min", "failed"});
  const double v0 = s.number("from_deg") * kDeg, v1 = s.number("to_deg") * kDeg;
  const double t0 = s.number("start_min", 0.0) * kMin, T = s.number("duration_min") * kMin;
  if (failed) {
    // docs/model.md section 4 [choice]: a failed slew keeps the nominal orientation (angle 0).
    ax.profile = model::Profile::constant(0.0);
  } else if (profile == "sinusoidal") {
    ax.profile = model::Profile::sinusoidal(v0, v1, t0, T);
  } else {
    ax.profile = model::Profile::constantRate(v0, v1, t0, T);
  }
  return ax;
}

model::Profile readDeployment(const Section& d) {
  d.allow({"from_m", "to_m", "start_min", "duration_min", "failed"});
  const double l0 = d.number("from_m");
  if (d.boolean("failed", false)) {
    // docs/model.md section 4 [choice]: a failed deployment keeps its initial length.
    for (const char* k : {"to_m", "duration_min"}) (void)d.number(k);
    return model::Profile::constant(l0);
  }
  return model::Profile::constantRate(l0, d.number("to_m"), d.number("start_min", 0.0) * kMin,
                                      d.number("duration_min") * kMin);
}

}  // namespace dsdsa::io
