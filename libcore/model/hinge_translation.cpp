// The checks of a specified translation of the hinge (docs/model.md section 1.9): a unit
// axis, a profile that moves once from one offset to another (constant rate or sinusoidal,
// as a deployment's; or constant, a failed translation), and a hinge that stays within the
// limits of hinge_m over the whole travel. Each error names the file key it comes from.
#include <cmath>
#include <utility>

#include "model/checks.hpp"
#include "model/limits.hpp"
#include "model/spacecraft.hpp"

namespace dsdsa::model {
namespace {

/// The hinge at offset s along e, within +-kMaxLength_m on every axis (as hinge_m).
void requireHingeWithinLimits(const Appendage& a, double s, const std::string& what) {
  const Eigen::Vector3d h = a.hinge_body_m + s * a.translation->axis_body;
  if (!h.allFinite() || h.cwiseAbs().maxCoeff() > kMaxLength_m)
    fail(what, num(s) + " m puts the hinge at (" + num(h.x()) + ", " + num(h.y()) + ", " +
                   num(h.z()) + ") m, beyond " + num(kMaxLength_m) +
                   " m on a body axis (the limit of hinge_m)");
}

}  // namespace

void validateTranslation(const Appendage& a, const std::string& path) {
  if (!a.translation) return;
  const std::string p = path + ".translation";
  const HingeTranslation& tr = *a.translation;
  const Profile& s = tr.offset;
  if (!tr.axis_body.allFinite() || std::abs(tr.axis_body.norm() - 1.0) > 1e-12)
    fail(p + ".axis", "must be a unit vector (|e| = " + num(tr.axis_body.norm()) + ")");
  if (s.kind != ProfileKind::Constant && s.kind != ProfileKind::ConstantRate &&
      s.kind != ProfileKind::Sinusoidal)
    fail(p + ".profile", "a translation moves from from_m to to_m: constant_rate or sinusoidal");
  for (const auto& [key, v] :
       {std::pair{"from_m", s.value0}, std::pair{"to_m", s.value1},
        std::pair{"start_min", s.start_s / kMin}, std::pair{"duration_min", s.duration_s / kMin}})
    if (!std::isfinite(v)) fail(p + "." + key, num(v) + " is not allowed (a finite number)");
  if (s.isConstant()) {  // held (a failed translation): the hinge stays at from_m
    requireHingeWithinLimits(a, s.value0, p + ".from_m");
    return;
  }
  if (s.start_s < 0)
    fail(p + ".start_min", num(s.start_s / kMin) + " min is before the run starts (allowed: >= 0)");
  if (!(s.duration_s > 0))
    fail(p + ".duration_min", num(s.duration_s / kMin) + " min is not allowed (must be > 0)");
  // The profile is monotonic between its ends: the hinge's extremes are at from_m and to_m.
  requireHingeWithinLimits(a, s.value0, p + ".from_m");
  requireHingeWithinLimits(a, s.value1, p + ".to_m");
  requirePeakRate(p, s, kMaxLengthRate_m_s, 1.0, "m/s");
}

}  // namespace dsdsa::model
