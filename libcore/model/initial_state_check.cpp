#include "model/initial_state_check.hpp"

#include <algorithm>
#include <cmath>

#include "model/appendage_kind.hpp"
#include "model/bryant.hpp"
#include "model/checks.hpp"
#include "model/limits.hpp"

namespace dsdsa::model {
namespace {

std::string rateKey(const CoordinateLayout& layout, int i) {
  return "initial." + layout.rateName(i);
}

/// The full length of the appendage that owns modal coordinate i.
double ownerLength_m(const Spacecraft& sc, int i) {
  const CoordinateLayout& layout = sc.layout();
  for (size_t a = 0; a < layout.appendages.size(); ++a) {
    const AppendageCoordinates& c = layout.appendages[a];
    if (i >= c.modal_offset && i < c.modal_offset + c.modal_count)
      return sc.appendages()[a].length_m;
  }
  return 0.0;
}

/// Finite values; angles within kMaxAngle_rad, modal amplitudes within the full length
/// (the deflection model is for small deflections), rates within kMaxInitialRate.
void checkMagnitudes(const Spacecraft& sc, const State& s) {
  const CoordinateLayout& layout = sc.layout();
  for (int i = 0; i < layout.size; ++i) {
    const std::string key = "initial." + layout.columnName(i);
    const double v = s.q[i];
    if (layout.isTwist(i)) {  // a torsion mode (docs/model.md section 2.5)
      if (!std::isfinite(v) || std::abs(v) > kMaxTwist_rad)
        fail(key, num(v) + " rad is not allowed (must be finite, within +-" + num(kMaxTwist_rad) +
                      " rad: the torsion model is for small twists)");
    } else if (layout.isAngle(i)) {
      if (!std::isfinite(v) || std::abs(v) > kMaxAngle_rad)
        fail(key, num(toDeg(v)) + " deg is not allowed (must be finite, within +-" +
                      num(toDeg(kMaxAngle_rad)) + " deg)");
    } else {
      const double l = ownerLength_m(sc, i);
      if (!std::isfinite(v) || std::abs(v) > l)
        fail(key,
             num(v) + " m is not allowed (must be finite, within +-length_m = " + num(l) + " m)");
    }
    if (!std::isfinite(s.qd[i]) || std::abs(s.qd[i]) > kMaxInitialRate)
      fail(rateKey(layout, i), num(s.qd[i]) + " is not allowed (must be finite, within +-" +
                                   num(kMaxInitialRate) + ")");
  }
}

/// The slew angle alpha_k of appendage a at the start: its coordinate if free, else its
/// profile at t = 0.
double slewAtStart(const Spacecraft& sc, const State& s, size_t a, int k) {
  const int index = sc.layout().appendages[a].slew_index[static_cast<size_t>(k)];
  if (index >= 0) return s.q[index];
  return sc.appendages()[a].slew[static_cast<size_t>(k)].profile.value(0.0);
}

/// True when a prescribed slew reaches alpha = 90 deg + k 180 deg: a rotation or spin-up profile
/// with a rate always does; a maneuver from value0 to value1 when the interval holds one.
bool prescribedThroughRightAngle(const SlewAxis& axis) {
  const Profile& pr = axis.profile;
  if (axis.mode != AxisMode::Prescribed || pr.isConstant()) return false;
  if (pr.kind == ProfileKind::Rotation || pr.kind == ProfileKind::SpinUp)
    return pr.rate_per_s != 0.0;
  const double lo = std::min(pr.value0, pr.value1), hi = std::max(pr.value0, pr.value1);
  const double first = std::ceil((lo - 0.5 * M_PI) / M_PI) * M_PI + 0.5 * M_PI;
  return first <= hi;
}

/// A free slew must carry inertia. A free slew about x_i turns about the axis Rz(-alpha_3)
/// Ry(-alpha_2) x_i of the appendage frame: along z_i when cos(alpha_2) = 0, where an appendage
/// without width (a beam) has no inertia about it (docs/model.md section 1, the x-y-z Bryant
/// slews).
void checkFreeSlewInertia(const Spacecraft& sc, const State& s) {
  for (size_t a = 0; a < sc.appendages().size(); ++a) {
    const Appendage& app = sc.appendages()[a];
    const std::string p = "appendage[" + std::to_string(a + 1) + "]";
    const AppendageKindModel& kind = kindModelOf(app, p);
    if (kind.hasWidth(app)) continue;
    // About z_i, the last rotation of the sequence, fixed in the appendage: the material lies
    // on the axis; its only inertia comes from the modal deflections, which pass through 0.
    if (app.slew[2].mode == AxisMode::Free)
      fail(p + ".slew_z", "a free slew about the " + std::string(kind.name()) +
                              "'s own axis z_i carries no inertia (its material lies on that "
                              "axis); hold it or prescribe it");
    if (app.slew[0].mode != AxisMode::Free) continue;
    const double alpha2 = slewAtStart(sc, s, a, 1);
    if (std::abs(std::cos(alpha2)) < kBryantSingularCos)
      fail(p + ".slew_x", "a free slew about x_i with alpha_2 = " + num(toDeg(alpha2)) +
                              " deg turns about the beam's own axis, which carries no inertia");
    if (prescribedThroughRightAngle(app.slew[1]))
      fail(p + ".slew_x",
           "a free slew about x_i while slew_y passes through +-90 deg turns, "
           "there, about the beam's own axis, which carries no inertia");
  }
}

}  // namespace

void validateInitialState(const Spacecraft& sc, const State& s) {
  if (!std::isfinite(s.theta) || std::abs(s.theta) > kMaxAngle_rad)
    fail("orbit.true_anomaly_deg", num(toDeg(s.theta)) + " deg is not allowed (must be finite)");
  checkMagnitudes(sc, s);
  const double roll = s.q[1];
  if (std::abs(std::cos(roll)) < kBryantSingularCos)
    fail("initial.roll_deg",
         num(toDeg(roll)) + " deg is at the Bryant-angle singularity (|cos roll| < " +
             num(kBryantSingularCos) +
             "); measure the angles from a reference orientation (central_body.reference) that "
             "keeps roll away from +-90 deg");
  checkFreeSlewInertia(sc, s);
}

}  // namespace dsdsa::model
