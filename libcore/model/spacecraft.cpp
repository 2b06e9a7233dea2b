#include "model/spacecraft.hpp"

#include <algorithm>

#include "model/appendage_tables.hpp"
#include "model/units.hpp"

namespace dsdsa::model {

Spacecraft::Spacecraft(SpacecraftDescription description) : d_(std::move(description)) {
  validate(d_);
  layout_.names = {"yaw", "roll", "pitch"};
  layout_.kinds.assign(3, CoordinateKind::Angle);
  int next = 3;
  const char* axis_name[3] = {"x", "y", "z"};
  for (size_t i = 0; i < d_.appendages.size(); ++i) {
    AppendageCoordinates c;
    for (int k = 0; k < 3; ++k)
      if (d_.appendages[i].slew[k].mode == AxisMode::Free) {
        c.slew_index[k] = next++;
        layout_.names.push_back("alpha" + std::to_string(i + 1) + "_" + axis_name[k]);
        layout_.kinds.push_back(CoordinateKind::Angle);
      }
    layout_.appendages.push_back(c);
  }
  for (size_t i = 0; i < d_.appendages.size(); ++i) {
    tables_.push_back(buildAppendageTables(d_.appendages[i]));
    AppendageCoordinates& c = layout_.appendages[i];
    c.modal_offset = next;
    c.modal_count = static_cast<int>(tables_.back().mode_names.size());
    next += c.modal_count;
    for (const std::string& m : tables_.back().mode_names) {
      layout_.names.push_back("u" + std::to_string(i + 1) + "_" + m);
      layout_.kinds.push_back(CoordinateKind::Length);
    }
    c.torsion_offset = next;
    c.torsion_count = d_.appendages[i].torsion_modes;
    next += c.torsion_count;
    for (int j = 1; j <= c.torsion_count; ++j) {
      layout_.names.push_back("u" + std::to_string(i + 1) + "_t" + std::to_string(j));
      layout_.kinds.push_back(CoordinateKind::Twist);
    }
  }
  layout_.size = next;
}

std::string CoordinateLayout::columnName(int i) const {
  return names[static_cast<size_t>(i)] + (isAngle(i) ? "_deg" : isTwist(i) ? "_rad" : "_m");
}

std::string CoordinateLayout::rateName(int i) const {
  return names[static_cast<size_t>(i)] + (isAngle(i)   ? "_rate_deg_per_deg"
                                          : isTwist(i) ? "_rate_rad_per_rad"
                                                       : "_rate_m_per_rad");
}

double CoordinateLayout::toColumnUnit(int i, double value_si) const {
  return isAngle(i) ? value_si / kDeg : value_si;
}

int CoordinateLayout::indexOf(const std::string& name) const {
  const auto it = std::ranges::find(names, name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

Spacecraft::~Spacecraft() = default;
Spacecraft::Spacecraft(const Spacecraft&) = default;
Spacecraft& Spacecraft::operator=(const Spacecraft&) = default;
Spacecraft::Spacecraft(Spacecraft&&) noexcept = default;
Spacecraft& Spacecraft::operator=(Spacecraft&&) noexcept = default;

const AppendageTables& Spacecraft::tables(size_t i) const { return tables_.at(i); }

double Spacecraft::totalMass_kg() const {
  double m = d_.body.mass_kg;
  for (const Appendage& a : d_.appendages) m += a.mass_kg;
  return m;
}

double Spacecraft::meanMotion() const { return 2.0 * M_PI / d_.orbit.period_s; }

std::vector<double> Spacecraft::breakPoints() const {
  std::vector<double> t;
  for (const Appendage& a : d_.appendages) {
    for (double b : a.length.breakPoints()) t.push_back(b);
    if (a.translation)
      for (double b : a.translation->offset.breakPoints()) t.push_back(b);
    for (const SlewAxis& s : a.slew)
      if (s.mode == AxisMode::Prescribed)
        for (double b : s.profile.breakPoints()) t.push_back(b);
  }
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

bool Spacecraft::hasPrescribedMotion() const {
  for (const Appendage& a : d_.appendages) {
    if (!a.length.isConstant()) return true;
    if (a.translation && !a.translation->offset.isConstant()) return true;
    for (const SlewAxis& s : a.slew)
      if (s.mode == AxisMode::Prescribed && !s.profile.isConstant()) return true;
  }
  return false;
}

}  // namespace dsdsa::model
