#include "dynamics/hinge_forces.hpp"

namespace dsdsa::dynamics {
namespace {

/// Whether some free slew's `field` is nonzero.
bool anyFreeSlew(const model::Spacecraft& sc, double model::SlewAxis::*field) {
  for (size_t i = 0; i < sc.appendages().size(); ++i)
    for (size_t k = 0; k < 3; ++k)
      if (sc.layout().appendages[i].slew_index[k] >= 0 && sc.appendages()[i].slew[k].*field != 0.0)
        return true;
  return false;
}

}  // namespace

bool hasHingeSprings(const model::Spacecraft& sc) {
  return anyFreeSlew(sc, &model::SlewAxis::stiffness_nm_per_rad);
}

bool hasHingeDampers(const model::Spacecraft& sc) {
  return anyFreeSlew(sc, &model::SlewAxis::damping_nms_per_rad);
}

void addHingeDamping(const model::Spacecraft& sc, const model::State& s, Eigen::VectorXd& f) {
  const double n = sc.meanMotion();
  for (size_t i = 0; i < sc.appendages().size(); ++i)
    for (size_t k = 0; k < 3; ++k) {
      const int index = sc.layout().appendages[i].slew_index[k];
      const double c = sc.appendages()[i].slew[k].damping_nms_per_rad;
      if (index >= 0 && c != 0.0) f[index] -= (c / n) * s.qd[index];
    }
}

}  // namespace dsdsa::dynamics
