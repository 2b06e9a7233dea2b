// The beam: a cantilever along z_i with modes_x bending modes along x_i and modes_y along
// y_i (docs/model.md section 2); its material lies on the z_i axis, the stowed mass is a
// point at the hinge. Strain energy V = 1/2 sum EI int (u'')^2 dz, collected as K_l3 / l^3.
#include <cmath>

#include "model/appendage_kind.hpp"
#include "model/appendage_tables.hpp"
#include "model/checks.hpp"

namespace dsdsa::model {
namespace {

class BeamKind final : public AppendageKindModel {
 public:
  std::string_view name() const override { return "beam"; }
  std::string_view fileType() const override { return "beam"; }
  AppendageKind kind() const override { return AppendageKind::Beam; }
  bool describes(const Appendage& a) const override { return a.kind == AppendageKind::Beam; }

  const std::vector<ParameterKey>& keys() const override {
    static const std::vector<ParameterKey> k = {
        {"ei_x_nm2", KeyType::Number, "N m^2", false, 0.0, kNonNegative, &Appendage::ei_x_nm2, {}},
        {"ei_y_nm2", KeyType::Number, "N m^2", false, 0.0, kNonNegative, &Appendage::ei_y_nm2, {}},
        {"modes_x", KeyType::Integer, "", false, 0.0, {}, &Appendage::modes_x, {}},
        {"modes_y", KeyType::Integer, "", false, 0.0, {}, &Appendage::modes_y, {}},
        {"torsion_modes", KeyType::Integer, "", false, 0.0, {}, &Appendage::torsion_modes, {}},
        {"gj_nm2", KeyType::Number, "N m^2", false, 0.0, kNonNegative, &Appendage::gj_nm2, {}},
        {"polar_inertia_kgm",
         KeyType::Number,
         "kg m",
         false,
         0.0,
         kNonNegative,
         &Appendage::polar_inertia_kgm,
         {}},
    };
    return k;
  }

  void validate(const Appendage& a, const std::string& p) const override {
    if (!a.plate_modes.empty()) fail(p + ".plate_modes", "a beam takes modes_x and modes_y");
    if (a.planform != Planform::Rectangle) fail(p + ".planform", "only a plate has a planform");
    for (auto [n, key] : {std::pair{a.modes_x, ".modes_x"}, std::pair{a.modes_y, ".modes_y"},
                          std::pair{a.torsion_modes, ".torsion_modes"}})
      if (n < 0 || n > kMaxModeIndex)
        fail(p + key, "unknown mode count " + std::to_string(n) + " (allowed 0.." +
                          std::to_string(kMaxModeIndex) + ")");
    if (a.modes_x > 0) requirePositive(p + ".ei_x_nm2", a.ei_x_nm2, "N m^2");
    if (a.modes_y > 0) requirePositive(p + ".ei_y_nm2", a.ei_y_nm2, "N m^2");
    if (a.torsion_modes > 0) {  // docs/model.md section 2.5
      requirePositive(p + ".gj_nm2", a.gj_nm2, "N m^2");
      requirePositive(p + ".polar_inertia_kgm", a.polar_inertia_kgm, "kg m");
    }
  }

  std::vector<ModeSpec> modes(const Appendage& a) const override {
    std::vector<ModeSpec> specs;
    for (int j = 1; j <= a.modes_x; ++j) specs.push_back({0, j, -1});
    for (int j = 1; j <= a.modes_y; ++j) specs.push_back({1, j, -1});
    return specs;
  }

  /// Gauss points along the length, on the axis (y = 0).
  DeployedMaterial deployed(const Appendage& a, const std::vector<ModeSpec>& specs) const override {
    const modes::QuadratureRule along = alongRule(a, specs);
    DeployedMaterial d;
    for (size_t i = 0; i < along.nodes.size(); ++i) {
      MaterialPoint p;
      p.xi = along.nodes[i];
      p.w_xi = along.weights[i];
      p.mass_frac = along.weights[i];
      d.points.push_back(p);
    }
    return d;
  }

  StowedMaterial stowed(const Appendage&, const std::vector<ModeSpec>&) const override {
    return StowedMaterial{{0.0}, {1.0}, 0.0};
  }

  modes::PlateShapeValue shape(const ModeSpec& m, double xi, double) const override {
    const modes::ShapeValue c = modes::cantilever(m.j, xi);
    return {c.f, c.d1, 0.0, c.d2, 0.0, 0.0};
  }

  /// EI_x or EI_y times int phi_m'' phi_n'' dxi for two modes along the same axis.
  void addStrainEnergy(const Appendage& a, const std::vector<ModeSpec>& specs,
                       const MaterialPoint& p, const std::vector<modes::PlateShapeValue>& sv,
                       AppendageTables& t) const override {
    const int n_modes = static_cast<int>(specs.size());
    for (int m = 0; m < n_modes; ++m)
      for (int n = 0; n < n_modes; ++n) {
        if (specs[m].axis != specs[n].axis) continue;
        const double ei = specs[m].axis == 0 ? a.ei_x_nm2 : a.ei_y_nm2;
        t.K_l3(m, n) += ei * p.w_xi * sv[m].w_xixi * sv[n].w_xixi;
      }
  }

  bool hasWidth(const Appendage&) const override { return false; }
};

}  // namespace

const AppendageKindModel& beamKind() {
  static const BeamKind k;
  return k;
}

}  // namespace dsdsa::model
