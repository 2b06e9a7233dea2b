#include "io/maneuver_reader.hpp"

#include "dsdsa_error.hpp"
#include "model/units.hpp"

namespace dsdsa::io {
namespace {

/// Runs `read`; an InputError about one of t's `keys` ("file: appendage[1].translation.to_m:
/// ...", from the Section or from the model's checks) gets the line of that key's value, or of
/// the table for a missing key: "file:31: appendage[1].translation.to_m: ...".
template <class F>
auto withLines(const Section& t, const std::vector<std::string>& keys, F&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    const std::string file = t.source() + ": ";
    std::string msg = e.what();
    if (msg.rfind(file, 0) == 0) msg = msg.substr(file.size());
    for (const std::string& k : keys) {
      if (msg.rfind(t.key(k) + ":", 0) != 0) continue;
      const toml::node* n = t.node(k);
      const auto line = (n ? n->source() : t.raw().source()).begin.line;  // 0 with overrides
      throw InputError(t.source() + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                       msg);
    }
    throw InputError(file + msg);
  }
}

}  // namespace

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
                                                   s.seconds("start_min", 0.0));
    return ax;
  }
  if (profile == "spin_up") {
    // docs/model.md section 4: the rate ramps from 0 to rate_deg_per_min over duration_min.
    s.allow(
        {"mode", "profile", "from_deg", "rate_deg_per_min", "start_min", "duration_min", "failed"});
    const double v0 = s.number("from_deg", 0.0) * kDeg;
    const double rate = s.number("rate_deg_per_min") * kDeg / kMin;
    const double t0 = s.seconds("start_min", 0.0), T = s.seconds("duration_min");
    ax.profile = failed ? model::Profile::constant(0.0) : model::Profile::spinUp(v0, rate, t0, T);
    return ax;
  }
  s.allow({"mode", "profile", "from_deg", "to_deg", "start_min", "duration_min", "failed"});
  const double v0 = s.number("from_deg") * kDeg, v1 = s.number("to_deg") * kDeg;
  const double t0 = s.seconds("start_min", 0.0), T = s.seconds("duration_min");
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
  return model::Profile::constantRate(l0, d.number("to_m"), d.seconds("start_min", 0.0),
                                      d.seconds("duration_min"));
}

model::HingeTranslation readTranslation(const Section& t, const model::Appendage& a,
                                        const std::string& path) {
  const std::vector<std::string> keys = {"axis",         "from_m",  "to_m",  "start_min",
                                         "duration_min", "profile", "failed"};
  t.allow(keys);
  return withLines(t, keys, [&] {
    // docs/model.md section 1.9: hinge(t) = hinge_m + s(t) e, s from from_m to to_m.
    model::HingeTranslation tr;
    tr.axis_body = axisVector(t, "axis", t.string("axis"), "0");
    const std::string profile =
        t.choice("profile", {"constant_rate", "sinusoidal"}, "constant_rate");
    const double s0 = t.number("from_m"), s1 = t.number("to_m");
    const double t0 = t.seconds("start_min", 0.0), T = t.seconds("duration_min");
    tr.offset = profile == "sinusoidal" ? model::Profile::sinusoidal(s0, s1, t0, T)
                                        : model::Profile::constantRate(s0, s1, t0, T);
    model::Appendage nominal = a;  // the keys are checked whether or not the translation fails
    nominal.translation = tr;
    model::validateTranslation(nominal, path);
    // docs/model.md section 4 [choice], as a failed deployment: the hinge stays at from_m.
    if (t.boolean("failed", false)) tr.offset = model::Profile::constant(s0);
    return tr;
  });
}

}  // namespace dsdsa::io
